#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "probe.h"

namespace navion::probe {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::kOk:
      return "ok";
    case Outcome::kCrash:
      return "crash";
    case Outcome::kHang:
      return "hang";
    case Outcome::kSanitizer:
      return "sanitizer report";
    case Outcome::kWrongExit:
      return "wrong exit code";
    case Outcome::kWrongMessage:
      return "wrong message";
    case Outcome::kLongOutput:
      return "unbounded output";
    case Outcome::kWroteLie:
      return "wrote lie / bad file";
  }
  return "?";
}

Result run(const std::string& program, const Case& c, double timeout_s) {
  constexpr std::size_t kKeep = 64 * 1024;
  Result r;
  int pipe_fd[2];
  if (::pipe(pipe_fd) != 0) return {Outcome::kCrash, -1, 0, "", "pipe failed"};
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_RDONLY);
    ::dup2(null, 0);
    ::dup2(pipe_fd[1], 1);
    ::dup2(pipe_fd[1], 2);
    ::close(pipe_fd[0]);
    std::vector<std::string> copy = c.args;
    std::vector<char*> argv;
    std::string prog = program;
    argv.push_back(prog.data());
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(prog.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(pipe_fd[1]);
  std::size_t total = 0;
  bool timed_out = false;
  char buf[4096];
  for (;;) {
    const double left =
        timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      timed_out = true;
      ::kill(pid, SIGKILL);
      break;
    }
    pollfd p{pipe_fd[0], POLLIN, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::min(left, 0.5) * 1000) + 1);
    if (n < 0 && errno != EINTR) break;
    if (n <= 0) continue;
    const ssize_t got = ::read(pipe_fd[0], buf, sizeof buf);
    if (got <= 0) break;  // EOF: the child closed its output
    total += static_cast<std::size_t>(got);
    if (r.output.size() < kKeep)
      r.output.append(
          buf, std::min<std::size_t>(static_cast<std::size_t>(got), kKeep - r.output.size()));
  }
  ::close(pipe_fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const auto has = [&](const char* s) { return r.output.find(s) != std::string::npos; };
  if (timed_out) {
    r.outcome = Outcome::kHang;
    r.detail = "killed after " + std::to_string(timeout_s) + " s";
  } else if (has("AddressSanitizer") || has("runtime error:") || has("LeakSanitizer")) {
    r.outcome = Outcome::kSanitizer;
  } else if (WIFSIGNALED(status)) {
    r.outcome = Outcome::kCrash;
    r.detail = std::string("signal ") + strsignal(WTERMSIG(status));
  } else if (r.exit_code != c.exit_code) {
    r.outcome = Outcome::kWrongExit;
    r.detail = "exit " + std::to_string(r.exit_code) + ", expected " + std::to_string(c.exit_code);
  } else if (!c.expect.empty() && !has(c.expect.c_str())) {
    r.outcome = Outcome::kWrongMessage;
    r.detail = "expected '" + c.expect + "'";
  } else if (total > c.max_output) {
    r.outcome = Outcome::kLongOutput;
    r.detail = std::to_string(total) + " bytes, at most " + std::to_string(c.max_output);
  } else if (c.check) {
    r.detail = c.check();
    if (!r.detail.empty()) r.outcome = Outcome::kWroteLie;
  }
  return r;
}

}  // namespace navion::probe
