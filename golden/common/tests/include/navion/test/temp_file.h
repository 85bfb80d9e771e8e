// Scratch files for the tests. ctest runs every test of a binary in its own
// process, two at a time, so a file name carries the test's name and the
// process id: two tests never write the same file. The files a process named
// are removed when it exits.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace navion::test {

namespace detail {
// The paths handed out by this process; they are removed at exit.
struct TempFiles {
  std::vector<std::filesystem::path> paths;
  ~TempFiles() {
    std::error_code ec;
    for (const auto& p : paths) std::filesystem::remove(p, ec);
  }
};
inline TempFiles& temp_files() {
  static TempFiles files;
  return files;
}
}  // namespace detail

// <temp>/<stem>_<test>_<pid><ext>
inline std::filesystem::path temp_path(const std::string& stem, const std::string& ext = ".yaml") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto path =
      std::filesystem::temp_directory_path() /
      (stem + "_" + (info ? info->name() : "none") + "_" + std::to_string(::getpid()) + ext);
  detail::temp_files().paths.push_back(path);
  return path;
}

// Writes text to temp_path(stem) and returns its path.
inline std::string write_temp(const std::string& stem, const std::string& text) {
  const auto path = temp_path(stem);
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace navion::test
