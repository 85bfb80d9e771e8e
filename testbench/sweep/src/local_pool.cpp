#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <map>
#include <thread>

#include "navion/run/interrupt.h"
#include "navion/sweep/executor.h"
#include "navion/sweep/process.h"

namespace navion::sweep {

bool run_local(const std::vector<RunSpec>& todo, int jobs, const Tick& tick) {
  if (jobs < 1) jobs = 1;
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool stopping = false;
  while (next < todo.size() || !running.empty()) {
    if (!stopping && run::interrupt_signal() != 0) {
      // The runs mark their folders interrupted on SIGTERM.
      stopping = true;
      for (const auto& [pid, i] : running) kill(pid, SIGTERM);
    }
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < jobs) {
      running[spawn({"bash", todo[next].script().string()})] = next;
      ++next;
      tick(running.size());
    }
    int ws = 0;
    const pid_t pid = waitpid(-1, &ws, WNOHANG);
    if (pid > 0 && running.erase(pid)) {
      tick(running.size());
      continue;
    }
    if (stopping && running.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return !stopping;
}

}  // namespace navion::sweep
