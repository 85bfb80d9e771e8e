// A single-node Slurm on localhost for the tests: slurm.conf generated in a
// scratch folder (this machine's CPUs and memory from `slurmd -C`, ports
// chosen free, auth/none, proctrack/linuxproc, task/none, select/cons_tres),
// slurmctld -D and slurmd -D started as child processes with their own
// state and spool folders, stopped by the destructor. start() returns why
// it could not start ("" when the node is idle), never waiting more than
// its timeout.
#pragma once

#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../../tests/test_util.h"

namespace navion::test {

class LocalSlurm {
 public:
  explicit LocalSlurm(std::filesystem::path dir) : dir_(std::move(dir)) {}
  ~LocalSlurm() { stop(); }
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;

  std::string start(std::chrono::seconds timeout) {
    for (const char* p : {"slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel"})
      if (find_program(p).empty())
        return std::string(p) + " is not installed (Debian package slurm-wlm, scripts/setup.sh)";
    const CommandResult hw = run_command(find_program("slurmd") + " -C");
    const std::smatch m = match(hw.output);
    if (hw.status != 0 || m.empty()) return "slurmd -C gave no node line: " + hw.output;
    std::filesystem::create_directories(dir_ / "state");
    std::filesystem::create_directories(dir_ / "spool");
    const passwd* pw = getpwuid(getuid());
    const std::string user = pw ? pw->pw_name : "root";
    const std::string d = dir_.string();
    std::ostringstream c;
    c << "ClusterName=navion-test\nSlurmctldHost=localhost\n"
      << "SlurmctldPort=" << free_port() << "\nSlurmdPort=" << free_port() << "\n"
      << "SlurmUser=" << user << "\nSlurmdUser=" << user << "\n"
      << "AuthType=auth/none\nCredType=cred/none\n"
      << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
      << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
      << "SlurmctldLogFile=" << d << "/slurmctld.log\nSlurmdLogFile=" << d << "/slurmd.log\n"
      << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
      << "SelectType=select/cons_tres\nSelectTypeParameters=CR_Core_Memory\n"
      << "SchedulerType=sched/backfill\nMpiDefault=none\nReturnToService=2\n"
      << "JobAcctGatherType=jobacct_gather/none\nAccountingStorageType=accounting_storage/none\n"
      << "MinJobAge=2\nSlurmctldTimeout=30\nSlurmdTimeout=30\n"
      << "NodeName=localhost CPUs=" << m[1] << " Boards=" << m[2] << " SocketsPerBoard=" << m[3]
      << " CoresPerSocket=" << m[4] << " ThreadsPerCore=" << m[5]
      << " RealMemory=" << std::stoll(m[6]) / 2 << " State=UNKNOWN\n"
      << "PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
    conf_ = (dir_ / "slurm.conf").string();
    std::ofstream(conf_) << c.str();
    setenv("SLURM_CONF", conf_.c_str(), 1);
    ctld_ = spawn_daemon({find_program("slurmctld"), "-D", "-i", "-f", conf_}, "slurmctld.out");
    slurmd_ =
        spawn_daemon({find_program("slurmd"), "-D", "-N", "localhost", "-f", conf_}, "slurmd.out");
    if (ctld_ <= 0 || slurmd_ <= 0) return "cannot start slurmctld / slurmd";
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::string state;
    while (std::chrono::steady_clock::now() < deadline) {
      int ws = 0;
      if (waitpid(ctld_, &ws, WNOHANG) == ctld_) {
        ctld_ = 0;
        return "slurmctld exited: " + tail("slurmctld.out") + tail("slurmctld.log");
      }
      if (waitpid(slurmd_, &ws, WNOHANG) == slurmd_) {
        slurmd_ = 0;
        return "slurmd exited: " + tail("slurmd.out") + tail("slurmd.log");
      }
      const CommandResult s =
          run_command("timeout 10 " + find_program("sinfo") + " -h -N -o %T -n localhost");
      state = s.output;
      while (!state.empty() && (state.back() == '\n' || state.back() == ' ')) state.pop_back();
      if (s.status == 0 && state == "idle") return "";
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
    return "the node did not become idle within " + std::to_string(timeout.count()) +
           " s (state '" + state + "'): " + tail("slurmd.log") + tail("slurmctld.log");
  }

  void stop() {
    for (pid_t* p : {&slurmd_, &ctld_}) {
      if (*p <= 0) continue;
      kill(*p, SIGTERM);
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      int ws = 0;
      while (waitpid(*p, &ws, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
          kill(*p, SIGKILL);
          waitpid(*p, &ws, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      *p = 0;
    }
  }

  std::string tail(const std::string& file) const {
    const std::string s = read_file(dir_ / file);
    return "\n--- " + file + ":\n" + (s.size() > 1500 ? s.substr(s.size() - 1500) : s);
  }

 private:
  static std::smatch match(const std::string& s) {
    static const std::regex re(
        "CPUs=(\\d+) Boards=(\\d+) SocketsPerBoard=(\\d+) CoresPerSocket=(\\d+) "
        "ThreadsPerCore=(\\d+) RealMemory=(\\d+)");
    static std::string keep;
    keep = s;
    std::smatch m;
    std::regex_search(keep, m, re);
    return m;
  }

  static std::string find_program(const std::string& name) {
    std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    path += ":/usr/sbin:/sbin:/usr/local/sbin";
    std::stringstream ss(path);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty() && access((dir + "/" + name).c_str(), X_OK) == 0) return dir + "/" + name;
    return "";
  }

  static int free_port() {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t len = sizeof a;
    int port = 0;
    if (bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
        getsockname(s, reinterpret_cast<sockaddr*>(&a), &len) == 0)
      port = ntohs(a.sin_port);
    close(s);
    return port;
  }

  pid_t spawn_daemon(const std::vector<std::string>& argv, const std::string& log) const {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    const std::string out = (dir_ / log).string();
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> a;
    for (const std::string& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, a[0], &fa, nullptr, a.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0 ? pid : -1;
  }

  std::filesystem::path dir_;
  std::string conf_;
  pid_t ctld_ = 0, slurmd_ = 0;
};

}  // namespace navion::test
