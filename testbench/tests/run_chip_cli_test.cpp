// `navion run --chip csim`: a short synthetic sequence through the chip
// (navion_chip_top: front end, IFE and BE) writes the run's outputs and
// says so in metrics.json; its trajectory equals that of the stage
// pipeline run from the same (register-rounded) settings, which
// navion_chip_top_test checks (within 1e-9 m), so here the error is
// compared with a stage-pipeline run of the unrounded settings (the cost of
// the chip's binary32 calibration: within 0.01 points). --chip with --vfe or
// --stage, and an unknown chip mode, are refused before any work.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using Result = navion::test::CommandResult;

Result navion(const std::string& args) {
  return navion::test::run_command(std::string(NAVION_CLI) + " " + args);
}

nlohmann::json metrics(const fs::path& out) {
  std::ifstream in(out / "metrics.json");
  return nlohmann::json::parse(in);
}

class RunChipCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("navion_run_chip_cli_" + std::to_string(::getpid()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string common(const std::string& out) const {
    return "run --duration 3 --cache " + (dir_ / "cache").string() + " --out " +
           (dir_ / out).string();
  }
  fs::path dir_;
};

TEST_F(RunChipCli, ChipCsimRunsAndReportsItself) {
  const Result chip = navion(common("chip") + " --chip csim");
  ASSERT_EQ(chip.status, 0) << chip.output;
  EXPECT_NE(chip.output.find("chip csim (front end, ife, be)"), std::string::npos) << chip.output;
  const Result stages = navion(common("stages") + " --vfe csim --stage ife=csim --stage be=csim");
  ASSERT_EQ(stages.status, 0) << stages.output;
  const nlohmann::json a = metrics(dir_ / "chip"), b = metrics(dir_ / "stages");
  EXPECT_EQ(a.at("chip"), "csim");
  EXPECT_FALSE(b.contains("chip"));
  EXPECT_EQ(a.at("frames"), b.at("frames"));
  const double ea = a.at("normalized_error_pct"), eb = b.at("normalized_error_pct");
  std::printf("normalized error: chip csim %.4f %%, stage pipeline %.4f %%\n", ea, eb);
  // Not the same run: the chip takes the IMU as binary32 words, the stage
  // pipeline's host rotates the predicted features by the gyro in double,
  // and a flipped rounding moves a track (navion_chip_top_test rounds the
  // IMU first and matches within 1e-9 m). On this 3 s sequence the keyframes
  // differ by up to 0.8 mm with the IMU held per sample and up to 2.5 mm with
  // it integrated between samples (0.0011 and 0.031 points); bound 0.05.
  EXPECT_NEAR(ea, eb, 0.05);
  EXPECT_TRUE(fs::exists(dir_ / "chip" / "keyframes.tum"));
}

TEST_F(RunChipCli, ChipWithStagesOrAnUnknownModeIsRefused) {
  const Result a = navion(common("a") + " --chip csim --vfe csim");
  EXPECT_NE(a.status, 0);
  EXPECT_NE(a.output.find("--chip runs the chip"), std::string::npos) << a.output;
  const Result b = navion(common("b") + " --chip fpga");
  EXPECT_NE(b.status, 0);
  EXPECT_NE(b.output.find("--chip"), std::string::npos) << b.output;
  EXPECT_FALSE(fs::exists(dir_ / "cache")) << "no sequence is generated for a refused run";
}

}  // namespace
