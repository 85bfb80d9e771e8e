// SIGINT and SIGTERM during a long run: the handler only records the signal
// (async-signal-safe); the frame loop (run_vio) checks it after every frame
// and stops with Interrupted, so the caller marks the output folder
// "interrupted" and exits 128 + signal instead of dying mid-write. A second
// signal while the first is being handled ends the process at once (the
// handlers are reset to the default after the first).
#pragma once

#include <stdexcept>
#include <string>

namespace navion::run {

class Interrupted : public std::runtime_error {
 public:
  // what(): "interrupted by SIGINT" and `where` if given ("after 12 of 200
  // frames").
  explicit Interrupted(int signal, const std::string& where = "");
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Installs the handlers for SIGINT and SIGTERM (once per process).
void install_interrupt_handlers();
// The signal received since the handlers were installed, 0 if none.
int interrupt_signal();
// Throws Interrupted(signal, where) if a signal was received.
void throw_if_interrupted(const std::string& where = "");
// "SIGINT", "SIGTERM" or "signal N".
std::string signal_name(int signal);

}  // namespace navion::run
