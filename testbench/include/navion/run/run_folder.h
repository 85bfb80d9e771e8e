// The output folder of one `navion run`, marked by <dir>/run.json:
//   {"status": "in_progress" | "complete" | "failed" | "interrupted",
//    "command": [argv...],
//    "version": "0.1", "started": "2026-12-24T05:14:16Z", "ended": ..., "pid": 1234,
//    "files": [...] (complete), "error": "..." (failed)}
// run.json says "in_progress" before any other file is touched and
// "complete" only after every output was written (each atomically), so a run
// killed at any point leaves a folder that does not look complete; one
// stopped by SIGINT or SIGTERM says "interrupted" (with the error naming the
// signal and the frames done) and holds no partial outputs.
//
// An earlier run's folder (it holds a run.json) is cleaned: the files a run
// writes (output_files()) are removed after run.json says "in_progress", so
// old and new results never mix; other files stay. A folder that is not
// empty and holds no run.json is refused unless `force`, which cleans it the
// same way.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace navion::run {

class RunFolder {
 public:
  RunFolder(std::filesystem::path dir, std::vector<std::string> command, bool force);

  const std::filesystem::path& dir() const { return dir_; }
  // Marks the run complete, listing the files written.
  void complete(const std::vector<std::string>& files);
  // Marks the run failed with the error (best effort: a failure to write
  // run.json here is not reported over the original error).
  void failed(const std::string& error) noexcept;
  // Marks the run interrupted (best effort, as failed).
  void interrupted(const std::string& why) noexcept;

  // The files a run writes (trajectories, map, metrics, plots), run.json aside.
  static const std::vector<std::string>& output_files();

 private:
  void write(const std::string& status, const std::vector<std::string>& files,
             const std::string& error);
  std::filesystem::path dir_;
  std::vector<std::string> command_;
  std::string started_;
};

}  // namespace navion::run
