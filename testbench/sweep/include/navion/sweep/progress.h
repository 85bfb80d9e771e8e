// The sweep's progress line on stderr: "sweep: 3/8 runs done (1 failed),
// 2 running, 41 s elapsed, ETA 1 min 10 s"; the ETA from the mean wall time
// of the runs finished so far in this invocation.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace navion::sweep {

class ProgressLine {
 public:
  // `total` runs of which `already` were finished before this invocation.
  ProgressLine(std::size_t total, std::size_t already);
  // `done` counts finished runs (complete or failed) including `already`.
  void update(std::size_t done, std::size_t failed, std::size_t running);
  std::string text(std::size_t done, std::size_t failed, std::size_t running) const;

 private:
  std::size_t total_, already_;
  std::chrono::steady_clock::time_point start_;
  std::string last_;
};

std::string duration_text(double seconds);

}  // namespace navion::sweep
