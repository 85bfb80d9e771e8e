// Where a sweep's runs execute: a local pool of processes (--jobs N), or a
// Slurm job array (sbatch --array), waited for. Both run each run's
// command.sh and return when every run has ended (or on SIGINT / SIGTERM,
// which stops the runs: their run.json then says interrupted).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "navion/sweep/plan.h"

namespace navion::sweep {

// Called when a run ends and, with Slurm, at every poll.
using Tick = std::function<void(std::size_t running)>;

// At most `jobs` runs at a time. Returns false when interrupted.
bool run_local(const std::vector<RunSpec>& todo, int jobs, const Tick& tick);

struct SlurmOptions {
  std::string partition;                 // -p ("" for the cluster's default)
  std::string time_limit = "1:00:00";    // -t per run
  int cpus_per_task = 1;                 // -c
  std::string mem = "2G";                // --mem per run
  int max_parallel = 0;                  // --array=...%N (0: no limit)
  double poll_s = 2;                     // squeue interval
  double timeout_s = 86400;              // the whole array, then scancel
  double command_timeout_s = 60;         // each sbatch / squeue / scancel call
  std::vector<std::string> sbatch_args;  // more sbatch options
};

// Writes OUT/slurm/tasks.txt (one run folder a line) and array.sh, submits
// `sbatch --array=0-(n-1)`, polls squeue until the array has left the queue,
// and returns. std::runtime_error with sbatch's message when the submission
// fails, or on the timeout (after scancel). Returns false when interrupted
// (the array is cancelled).
bool run_slurm(const std::vector<RunSpec>& todo, const std::filesystem::path& out,
               const SlurmOptions& o, const Tick& tick);

}  // namespace navion::sweep
