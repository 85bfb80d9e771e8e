// write_file_atomic: the target is the whole new content or untouched; a
// write failure (file size limit, as a full disk fails a write) throws
// naming the file and leaves no temporary file.
#include "navion/common/atomic_file.h"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "navion/test/temp_file.h"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Files in `dir` other than `keep`.
int others(const fs::path& dir, const fs::path& keep) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path() != keep;
  return n;
}

TEST(AtomicFile, WritesAndReplacesWithoutLeftovers) {
  const fs::path dir = navion::test::temp_path("atomic_dir", "");
  fs::create_directories(dir);
  const fs::path f = dir / "metrics.json";
  navion::write_file_atomic(f, "old\n");
  EXPECT_EQ(slurp(f), "old\n");
  const std::string big(1 << 20, 'x');
  navion::write_file_atomic(f, big);
  EXPECT_EQ(slurp(f), big);
  EXPECT_EQ(others(dir, f), 0) << "a temporary file was left in " << dir;
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFolderNamesTheFile) {
  const fs::path f = "/nonexistent-navion-dir/metrics.json";
  try {
    navion::write_file_atomic(f, "x");
    ADD_FAILURE() << "no error writing " << f;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
}

// A child process with a 4 KiB file size limit (SIGXFSZ ignored, so write()
// fails with EFBIG, as ENOSPC on a full disk) writes 64 KiB over a file.
TEST(AtomicFile, FailedWriteKeepsTheOldFileAndThrows) {
  const fs::path dir = navion::test::temp_path("atomic_full", "");
  fs::create_directories(dir);
  const fs::path f = dir / "metrics.json";
  navion::write_file_atomic(f, "old\n");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try {
      navion::write_file_atomic(f, std::string(65536, 'y'));
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      ::_exit(what.find(f.string()) != std::string::npos ? 0 : 2);
    }
    ::_exit(3);  // no error: the failure went unnoticed
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "child died, status " << status;
  EXPECT_EQ(WEXITSTATUS(status), 0) << "3: no exception; 2: message does not name the file";
  EXPECT_EQ(slurp(f), "old\n") << "the old content must stay";
  EXPECT_EQ(others(dir, f), 0) << "a temporary file was left in " << dir;
  fs::remove_all(dir);
}

}  // namespace
