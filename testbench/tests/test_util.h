// Helpers shared by the testbench tests: scratch folders, file edits, and
// running a command line.
#pragma once

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace navion::test {

// A fresh folder under the system temp dir, removed when the object dies.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("navion_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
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

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_file(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

// Replaces the n-th (0-based) data line (not starting with '#') of a text file.
inline void replace_data_line(const std::filesystem::path& p, int n, const std::string& line) {
  std::istringstream in(read_file(p));
  std::string out, l;
  int k = 0;
  while (std::getline(in, l)) {
    if (!l.empty() && l[0] != '#' && k++ == n) l = line;
    out += l + "\n";
  }
  write_file(p, out);
}

// Text of the n-th data line.
inline std::string data_line(const std::filesystem::path& p, int n) {
  std::istringstream in(read_file(p));
  std::string l;
  int k = 0;
  while (std::getline(in, l))
    if (!l.empty() && l[0] != '#' && k++ == n) return l;
  return {};
}

// Runs `command` through the shell: its exit status (-1 when it did not
// exit) and its standard output and error together.
struct CommandResult {
  int status = 0;
  std::string output;
};
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) r.output += buf.data();
  const int s = ::pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

}  // namespace navion::test
