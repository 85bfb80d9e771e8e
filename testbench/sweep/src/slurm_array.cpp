#include <chrono>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "navion/common/atomic_file.h"
#include "navion/run/interrupt.h"
#include "navion/sweep/executor.h"
#include "navion/sweep/process.h"

namespace navion::sweep {

namespace fs = std::filesystem;

namespace {

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

Captured slurm_command(const std::vector<std::string>& argv, const SlurmOptions& o) {
  Captured c = run_captured(argv, std::chrono::duration<double>(o.command_timeout_s));
  if (c.status == -1)
    throw std::runtime_error(argv[0] + " did not answer within " +
                             std::to_string(static_cast<int>(o.command_timeout_s)) + " s");
  return c;
}

void cancel(const std::string& job, const SlurmOptions& o) {
  try {
    slurm_command({"scancel", job}, o);
  } catch (const std::exception&) {
    // The job may be gone already; the caller reports the original reason.
  }
}

}  // namespace

bool run_slurm(const std::vector<RunSpec>& todo, const fs::path& out, const SlurmOptions& o,
               const Tick& tick) {
  if (todo.empty()) return true;
  const fs::path dir = fs::absolute(out / "slurm");
  fs::create_directories(dir);
  std::string tasks;
  for (const RunSpec& r : todo) tasks += fs::absolute(r.dir).string() + "\n";
  write_file_atomic(dir / "tasks.txt", tasks);
  // Task i runs the command.sh of line i + 1 of tasks.txt.
  const std::string script =
      "#!/usr/bin/env bash\n"
      "# navion sweep: one run per array task (tasks.txt, one run folder a line)\n"
      "set -eu\n"
      "dir=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " +
      shell_quote((dir / "tasks.txt").string()) +
      ")\n"
      "exec bash \"$dir/command.sh\"\n";
  write_file_atomic(dir / "array.sh", script);
  std::vector<std::string> argv = {"sbatch", "--parsable", "--job-name=navion-sweep",
                                   "--output=" + (dir / "task-%a.out").string(),
                                   "--chdir=" + dir.string()};
  std::string array = "--array=0-" + std::to_string(todo.size() - 1);
  if (o.max_parallel > 0) array += "%" + std::to_string(o.max_parallel);
  argv.push_back(array);
  if (!o.partition.empty()) argv.push_back("--partition=" + o.partition);
  if (!o.time_limit.empty()) argv.push_back("--time=" + o.time_limit);
  argv.push_back("--cpus-per-task=" + std::to_string(o.cpus_per_task));
  if (!o.mem.empty()) argv.push_back("--mem=" + o.mem);
  argv.insert(argv.end(), o.sbatch_args.begin(), o.sbatch_args.end());
  argv.push_back((dir / "array.sh").string());
  const Captured sub = slurm_command(argv, o);
  if (sub.status != 0)
    throw std::runtime_error("sbatch failed (exit " + std::to_string(sub.status) +
                             "): " + trim(sub.output));
  // --parsable: "jobid" or "jobid;cluster".
  std::string job = trim(sub.output);
  if (const auto nl = job.rfind('\n'); nl != std::string::npos) job = job.substr(nl + 1);
  job = job.substr(0, job.find(';'));
  if (job.empty() || job.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch printed no job id: '" + trim(sub.output) + "'");
  write_file_atomic(dir / "job_id", job + "\n");
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    if (run::interrupt_signal() != 0) {
      cancel(job, o);
      return false;
    }
    // The array's tasks still queued or running, one a line.
    const Captured q =
        slurm_command({"squeue", "--noheader", "--jobs=" + job, "--format=%i %t"}, o);
    std::size_t running = 0, queued = 0;
    if (q.status == 0) {
      std::istringstream in(q.output);
      std::string id, state;
      while (in >> id >> state) (state == "R" || state == "CG") ? ++running : ++queued;
    } else if (q.output.find("Invalid job id") == std::string::npos) {
      throw std::runtime_error("squeue failed (exit " + std::to_string(q.status) +
                               "): " + trim(q.output));
    }
    tick(running);
    if (q.status != 0 || running + queued == 0) return true;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        o.timeout_s) {
      cancel(job, o);
      throw std::runtime_error("the job array " + job + " did not finish within " +
                               std::to_string(static_cast<int>(o.timeout_s)) +
                               " s (--slurm-timeout); cancelled");
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_s));
  }
}

}  // namespace navion::sweep
