// A sweep end to end: the sequences generated (synthetic ones, once), the
// runs planned, the finished ones kept, the others executed locally or on
// Slurm, and the results table written (also after every run locally, so a
// killed sweep leaves a current table).
#pragma once

#include <vector>

#include "navion/sweep/executor.h"
#include "navion/sweep/results.h"

namespace navion::sweep {

struct Backend {
  int jobs = 1;
  bool slurm = false;
  SlurmOptions slurm_options;
};

struct SweepReport {
  std::vector<RunRow> rows;  // in plan order
  std::size_t kept = 0;      // finished before this invocation
  std::size_t complete = 0, failed = 0;
  bool interrupted = false;
};

SweepReport run_sweep(const Grid& grid, std::vector<DatasetSpec>& datasets, const SweepOptions& o,
                      const Backend& backend);

}  // namespace navion::sweep
