// `navion run` end to end: without --dataset it generates the synthetic
// sequence once (cached), runs the golden VIO and writes trajectories, map,
// metrics and plots; the error is measured against the generator's ground
// truth.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "navion/eval/trajectory.h"
#include "navion/synth/generator.h"
#include "test_util.h"

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(NAVION_CLI) + " " + args;
  std::printf("$ %s\n", cmd.c_str());
  std::fflush(stdout);
  return std::system(cmd.c_str());
}

TEST(NavionRun, DefaultSyntheticSequenceIsCachedAndAccurate) {
  navion::test::ScratchDir dir("run");
  const std::string cache = (dir.path() / "cache").string();
  const std::string out = (dir.path() / "out").string();
  ASSERT_EQ(run("run --duration 6 --cache " + cache + " --out " + out), 0);
  const std::filesystem::path seq =
      std::filesystem::path(cache) /
      ("synth" + std::to_string(navion::synth::kGeneratorVersion) + "-easy-6s-seed1");
  ASSERT_TRUE(std::filesystem::exists(seq / ".complete"));
  const auto stamp = std::filesystem::last_write_time(seq / ".complete");

  const nlohmann::json m = nlohmann::json::parse(std::ifstream(out + "/metrics.json"));
  for (const char* key : {"frames", "keyframes", "ate_rmse_m", "path_length_m",
                          "normalized_error_pct", "fps_tracking", "ms_per_keyframe"}) {
    EXPECT_TRUE(m.contains(key)) << "metrics.json lacks " << key;
  }
  EXPECT_EQ(m.at("frames").get<int>(), 120);
  EXPECT_GE(m.at("keyframes").get<int>(), 20);  // a keyframe every 0.2 s after initialization
  // Stereo, easy preset, 6 s: the bound for the full-length presets is 0.5 %.
  EXPECT_LT(m.at("normalized_error_pct").get<double>(), 1.0)
      << "ATE " << m.at("ate_rmse_m").get<double>() << " m over "
      << m.at("path_length_m").get<double>() << " m";
  EXPECT_GT(navion::eval::read_trajectory(out + "/keyframes.tum").size(), 20u);
  EXPECT_GT(navion::eval::read_trajectory(out + "/tracking.tum").size(), 100u);
  EXPECT_TRUE(std::filesystem::file_size(out + "/map.ply") > 100);
  EXPECT_FALSE(cv::imread(out + "/plot.png").empty());

  // Second run: the cached sequence is reused, not regenerated.
  ASSERT_EQ(run("run --duration 6 --mono --cache " + cache + " --out " + out + "-mono"), 0);
  EXPECT_EQ(std::filesystem::last_write_time(seq / ".complete"), stamp);
  const nlohmann::json mm = nlohmann::json::parse(std::ifstream(out + "-mono/metrics.json"));
  EXPECT_EQ(mm.at("mode").get<std::string>(), "mono");
  EXPECT_EQ(mm.at("alignment").get<std::string>(), "sim3");
}

TEST(NavionRun, RejectsMissingDatasetAndBadConfig) {
  EXPECT_NE(run("run --dataset /nonexistent/folder --out /tmp/navion-run-bad"), 0);
  navion::test::ScratchDir dir("run-bad");
  const std::string cfg = (dir.path() / "bad.yaml").string();
  std::ofstream(cfg) << "vio:\n  no_such_field: 3\n";
  EXPECT_NE(run("run --config " + cfg + " --duration 1 --cache " + (dir.path() / "c").string() +
                " --out " + (dir.path() / "o").string()),
            0);
}

}  // namespace
