// The `navion` program end to end: synth writes a sequence, info reads it, eval of the
// ground truth against itself gives zero error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "navion/eval/trajectory.h"
#include "test_util.h"

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(NAVION_CLI) + " " + args;
  std::printf("$ %s\n", cmd.c_str());
  std::fflush(stdout);
  return std::system(cmd.c_str());
}

TEST(NavionCli, SynthInfoEvalOfGroundTruthIsZero) {
  navion::test::ScratchDir dir("cli");
  const std::string seq = (dir.path() / "seq").string();
  ASSERT_EQ(run("synth --duration 2 --seed 5 --out " + seq), 0);
  ASSERT_EQ(run("info --check-images " + seq), 0);
  const std::string gt = seq + "/mav0/state_groundtruth_estimate0/data.csv";
  const std::string out = (dir.path() / "eval").string();
  ASSERT_EQ(run("eval --est " + gt + " --gt " + gt + " --out " + out), 0);
  const nlohmann::json m = nlohmann::json::parse(std::ifstream(out + "/metrics.json"));
  EXPECT_EQ(m.at("ate_rmse_m").get<double>(), 0.0);
  EXPECT_EQ(m.at("normalized_error_pct").get<double>(), 0.0);
  EXPECT_GT(m.at("path_length_m").get<double>(), 0.5);
  EXPECT_EQ(m.at("matched_poses").get<int>(), 401);
  EXPECT_EQ(navion::eval::read_trajectory(out + "/aligned_est.tum").size(), 401u);
  EXPECT_FALSE(cv::imread(out + "/plot.png").empty());
  // The aligned TUM output evaluates against the EuRoC ground truth, with sim3 too.
  ASSERT_EQ(
      run("eval --align sim3 --est " + out + "/aligned_est.tum --gt " + gt + " --out " + out + "2"),
      0);
  const nlohmann::json m2 = nlohmann::json::parse(std::ifstream(out + "2/metrics.json"));
  EXPECT_LT(m2.at("ate_rmse_m").get<double>(), 1e-9);
}

TEST(NavionCli, RejectsBadArguments) {
  navion::test::ScratchDir dir("cli_bad");
  EXPECT_NE(run("synth --preset hard --out " + (dir.path() / "x").string()), 0);
  EXPECT_NE(run("synth --duration -1 --out " + (dir.path() / "x").string()), 0);
  EXPECT_NE(run("synth"), 0);
  EXPECT_NE(run("info " + (dir.path() / "nothing").string()), 0);
  navion::test::write_file(dir.path() / "e.tum", "1 0 0 0 0 0 0 1\n2 0 0 nan 0 0 0 1\n");
  EXPECT_NE(run("eval --est " + (dir.path() / "e.tum").string() + " --gt " +
                (dir.path() / "e.tum").string()),
            0);
}

}  // namespace
