#include "navion/run/run_folder.h"

#include <chrono>
#include <ctime>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include "navion/common/atomic_file.h"

namespace navion::run {
namespace {

namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

const std::vector<std::string>& RunFolder::output_files() {
  static const std::vector<std::string> files = {
      "keyframes.tum", "smoothed_keyframes.tum", "tracking.tum", "map.ply",      "metrics.json",
      "plot.png",      "plot_tracking.png",      "workload.csv", "keyframes.csv"};
  return files;
}

RunFolder::RunFolder(fs::path dir, std::vector<std::string> command, bool force)
    : dir_(std::move(dir)), command_(std::move(command)), started_(utc_now()) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw std::runtime_error(dir_.string() + ": --out exists and is not a folder");
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_.string() + ": cannot create the folder: " + ec.message());
  const bool earlier_run = fs::exists(dir_ / "run.json");
  if (!earlier_run && !force && !fs::is_empty(dir_))
    throw std::runtime_error(dir_.string() +
                             ": --out is not empty and holds no run.json (not a navion run "
                             "folder); use --force to write there (the files a run writes are "
                             "removed first)");
  write("in_progress", {}, "");
  for (const std::string& f : output_files()) {
    fs::remove(dir_ / f, ec);
    if (ec)
      throw std::runtime_error((dir_ / f).string() +
                               ": cannot remove the earlier run's file: " + ec.message());
  }
}

void RunFolder::write(const std::string& status, const std::vector<std::string>& files,
                      const std::string& error) {
  nlohmann::json j;
  j["status"] = status;
  j["command"] = command_;
  j["version"] = NAVION_VERSION;
  j["started"] = started_;
  j["pid"] = static_cast<long long>(::getpid());
  if (status != "in_progress") j["ended"] = utc_now();
  if (status == "complete") j["files"] = files;
  if (!error.empty()) j["error"] = error;
  write_file_atomic(dir_ / "run.json", j.dump(2) + "\n");
}

void RunFolder::complete(const std::vector<std::string>& files) { write("complete", files, ""); }

void RunFolder::failed(const std::string& error) noexcept {
  try {
    write("failed", {}, error);
  } catch (...) {  // NOLINT(bugprone-empty-catch): the original error is reported instead
  }
}

void RunFolder::interrupted(const std::string& why) noexcept {
  try {
    write("interrupted", {}, why);
  } catch (...) {  // NOLINT(bugprone-empty-catch): the interruption is reported instead
  }
}

}  // namespace navion::run
