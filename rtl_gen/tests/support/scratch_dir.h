// Scratch directories of the rtl_gen tests: each is fresh (a name no other
// process or test uses: stem, process id, a counter) and is removed with
// everything in it when the object goes, at the latest when the process exits.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace rtlgen::testing {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& stem) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            (stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A fresh directory that lives until the process exits (for helpers that
// hand out paths).
inline const std::filesystem::path& processScratchDir(const std::string& stem) {
  static std::vector<std::unique_ptr<ScratchDir>> dirs;
  dirs.push_back(std::make_unique<ScratchDir>(stem));
  return dirs.back()->path();
}

}  // namespace rtlgen::testing
