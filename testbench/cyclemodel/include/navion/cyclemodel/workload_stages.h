// Stage decorators that record the workload of every call of the VFE's C-sim
// or RTL stages (workload.h) and pass the call through unchanged: the stage's
// results, calls and cycles are the wrapped stage's.
#pragma once

#include <memory>

#include "navion/cyclemodel/workload.h"
#include "navion/golden/vfe/stages.h"

namespace navion::cyclemodel {

// Wraps every stage `inner` makes (ft, fd, ur, sm, gv; fc is recorded from
// its stats at the end, cycles_from_fc). A stage left null (golden) is not
// wrapped: the model is for the kernels' workload, golden's differs.
golden::vfe::StageFactory recording_factory(golden::vfe::StageFactory inner,
                                            std::shared_ptr<WorkloadLog> log);

}  // namespace navion::cyclemodel
