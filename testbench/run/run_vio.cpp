#include "navion/run/run_vio.h"

#include <chrono>
#include <string>

#include <opencv2/core.hpp>

#include "navion/dataset/error.h"
#include "navion/golden/be/cpu_timer.h"
#include "navion/run/interrupt.h"

namespace navion::run {

golden::vio::VioResult run_vio(const dataset::Sequence& seq, const golden::vio::VioConfig& config,
                               const ProgressCallback& progress,
                               const golden::vio::PipelineStages& stages) {
  golden::vio::VioPipeline vio(config, seq.calibration, stages);
  return drive(vio, seq, config, progress);
}

}  // namespace navion::run
