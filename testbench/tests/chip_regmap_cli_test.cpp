// `navion regmap`: a configuration file as register writes on stdout or in
// a file (written through a temporary file and a rename: nothing else is
// left in the folder), and a value that does not fit refused with the
// field's name and a non-zero exit status.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Result {
  int status = 0;
  std::string output;
};

Result navion(const std::string& args) {
  const std::string cmd = std::string(NAVION_CLI) + " " + args + " 2>&1";
  Result r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return {-1, "popen failed"};
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), p)) r.output += buf.data();
  const int s = ::pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

class RegmapCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("navion_regmap_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(RegmapCli, WritesToStdoutAndToAFile) {
  const auto cfg = dir_ / "vio.yaml";
  std::ofstream(cfg) << "be:\n  horizon: 10\nft:\n  max_iterations: 12\n";
  const Result a = navion("regmap --config " + cfg.string());
  ASSERT_EQ(a.status, 0) << a.output;
  EXPECT_EQ(a.output.rfind("address,register,data,value,chip_value,field\n", 0), 0u);
  EXPECT_NE(a.output.find("\n0x080,BE_HORIZON,0x0000000A,10,10,be.horizon\n"), std::string::npos);
  EXPECT_NE(a.output.find("\n0x012,FT_MAX_ITERATIONS,0x0000000C,12,12,"), std::string::npos);

  const auto out = dir_ / "writes.csv";
  const Result b = navion("regmap --config " + cfg.string() + " --out " + out.string());
  ASSERT_EQ(b.status, 0) << b.output;
  std::ifstream in(out);
  std::stringstream csv;
  csv << in.rdbuf();
  EXPECT_EQ(csv.str(), a.output);
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 2) << "only vio.yaml and writes.csv";
}

TEST_F(RegmapCli, ValueOutOfRangeIsRefused) {
  const auto cfg = dir_ / "vio.yaml";
  std::ofstream(cfg) << "keyframe:\n  max_features: 250\n";
  const auto out = dir_ / "writes.csv";
  const Result r = navion("regmap --config " + cfg.string() + " --out " + out.string());
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("vfe.keyframe.max_features = 250 is outside the range of register "
                          "KF_MAX_FEATURES"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
