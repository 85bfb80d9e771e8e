#include "navion/sweep/progress.h"

#include <cmath>
#include <cstdio>

namespace navion::sweep {

std::string duration_text(double s) {
  char buf[64];
  if (!std::isfinite(s)) return "?";
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60),
                  static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  return buf;
}

ProgressLine::ProgressLine(std::size_t total, std::size_t already)
    : total_(total), already_(already), start_(std::chrono::steady_clock::now()) {}

std::string ProgressLine::text(std::size_t done, std::size_t failed, std::size_t running) const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::size_t here = done > already_ ? done - already_ : 0;
  std::string eta = "ETA ?";
  if (done >= total_)
    eta = "finished";
  else if (here > 0)
    eta = "ETA " +
          duration_text(elapsed / static_cast<double>(here) * static_cast<double>(total_ - done));
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "sweep: %zu/%zu runs done (%zu failed), %zu running, %s elapsed, %s", done, total_,
                failed, running, duration_text(elapsed).c_str(), eta.c_str());
  return buf;
}

void ProgressLine::update(std::size_t done, std::size_t failed, std::size_t running) {
  const std::string t = text(done, failed, running);
  // One line per change (a log file stays readable); the time alone is no change.
  const std::string key =
      std::to_string(done) + "/" + std::to_string(failed) + "/" + std::to_string(running);
  if (key == last_) return;
  last_ = key;
  std::fprintf(stderr, "%s\n", t.c_str());
}

}  // namespace navion::sweep
