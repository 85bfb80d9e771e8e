// `navion regmap`: a configuration file as register writes on stdout or in
// a file (written through a temporary file and a rename: nothing else is
// left in the folder), and a value that does not fit refused with the
// field's name and a non-zero exit status.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_util.h"

namespace {

using Result = navion::test::CommandResult;

Result navion(const std::string& args) {
  return navion::test::run_command(std::string(NAVION_CLI) + " " + args);
}

class RegmapCli : public ::testing::Test {
 protected:
  navion::test::ScratchDir scratch_{"regmap_cli"};
  const std::filesystem::path& dir_ = scratch_.path();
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
