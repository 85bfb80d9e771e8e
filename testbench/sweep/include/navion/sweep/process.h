// Child processes of a sweep: a run's command.sh, and the Slurm commands
// (sbatch, squeue, scancel) with their output captured and a time limit.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace navion::sweep {

// Starts `argv` (searched in PATH) with stdin from /dev/null; the child stays
// in the sweep's process group. std::runtime_error naming argv[0] when it
// cannot start.
pid_t spawn(const std::vector<std::string>& argv);

struct Captured {
  int status = -1;     // exit status, 128 + signal, or -1 when it timed out (then killed)
  std::string output;  // stdout and stderr
};
// Runs `argv` to its end or `timeout`, whichever comes first.
Captured run_captured(const std::vector<std::string>& argv, std::chrono::duration<double> timeout);

// The exit status of a waitpid status word (128 + signal for a signal).
int exit_status(int wait_status);

}  // namespace navion::sweep
