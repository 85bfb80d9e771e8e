// End to end: a short synthetic sequence (navion_synth, easy preset) written
// in EuRoC format, read back, run through the golden VIO in stereo mode, and
// its trajectory compared with the generator's ground truth after SE(3)
// alignment. The bounds are stated per output below.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include <opencv2/core.hpp>

#include "navion/dataset/reader.h"
#include "navion/eval/metrics.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/outputs.h"
#include "navion/run/run_vio.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;

// 12 s of the easy preset: 0.5 s at rest, take-off, hover, then flight.
constexpr double kDuration = 12.0;
// Normalized error bounds (ATE RMSE / path length).
constexpr double kKeyframeBoundPct = 0.5;
constexpr double kTrackingBoundPct = 0.75;
// Mono, after Sim(3) alignment (scale from the IMU only).
constexpr double kMonoBoundPct = 1.0;

class VioE2e : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ =
        std::filesystem::temp_directory_path() / ("navion_vio_e2e_" + std::to_string(::getpid()));
    synth::GeneratorOptions o;
    o.preset = "easy";
    o.duration_s = kDuration;
    o.seed = 3;
    synth::Generator g(o);
    g.write(dir_);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::filesystem::path dir_;
};
std::filesystem::path VioE2e::dir_;

TEST_F(VioE2e, StereoErrorIsBounded) {
  const dataset::Sequence seq = dataset::read_sequence(dir_);
  ASSERT_FALSE(seq.ground_truth.empty());
  std::size_t callbacks = 0;
  const golden::vio::VioResult r =
      run::run_vio(seq, golden::vio::VioConfig{}, [&](const run::Progress&) { ++callbacks; });
  for (const auto& m : r.messages) std::printf("  %s\n", m.c_str());
  EXPECT_EQ(r.frames, seq.frames.size());
  EXPECT_GT(callbacks, 0u);
  EXPECT_EQ(r.init_mode, "rest") << "the sequence starts at rest";
  EXPECT_EQ(r.resets, 0u);
  EXPECT_GE(r.tracking.size(), seq.frames.size() * 9 / 10)
      << "tracking-rate poses after initialization";
  EXPECT_GT(r.map.size(), 100u);

  const Trajectory gt = eval::from_ground_truth(seq.ground_truth);
  const eval::Metrics kf = eval::evaluate(r.keyframes, gt);
  const eval::Metrics tr = eval::evaluate(r.tracking, gt);
  const eval::Metrics sm = eval::evaluate(r.smoothed_keyframes, gt);
  std::printf("keyframes: %zu poses, ATE %.4f m over %.2f m, normalized %.3f %%\n", kf.matched,
              kf.ate_rmse_m, kf.path_length_m, kf.normalized_error_pct);
  std::printf("smoothed:  %zu poses, ATE %.4f m, normalized %.3f %%\n", sm.matched, sm.ate_rmse_m,
              sm.normalized_error_pct);
  std::printf("tracking:  %zu poses, ATE %.4f m, normalized %.3f %%\n", tr.matched, tr.ate_rmse_m,
              tr.normalized_error_pct);
  std::printf("%.1f frames/s, %.1f ms per keyframe\n", r.fps_tracking, r.ms_per_keyframe);
  EXPECT_GT(kf.path_length_m, 2.0);
  EXPECT_LT(kf.normalized_error_pct, kKeyframeBoundPct);
  EXPECT_LT(sm.normalized_error_pct, kKeyframeBoundPct);
  EXPECT_LT(tr.normalized_error_pct, kTrackingBoundPct);

  // The output files are written and read back.
  const auto out = dir_ / "out";
  run::write_outputs(out, r);
  EXPECT_EQ(eval::read_trajectory(out / "keyframes.tum").size(), r.keyframes.size());
  EXPECT_TRUE(std::filesystem::file_size(out / "map.ply") > 100);
}

TEST_F(VioE2e, MonoErrorIsBounded) {
  const dataset::Sequence seq = dataset::read_sequence(dir_);
  golden::vio::VioConfig cfg;
  cfg.vfe.keyframe.stereo = false;
  const golden::vio::VioResult r = run::run_vio(seq, cfg);
  for (const auto& m : r.messages) std::printf("  %s\n", m.c_str());
  EXPECT_EQ(r.resets, 0u);
  const Trajectory gt = eval::from_ground_truth(seq.ground_truth);
  eval::EvalOptions eo;
  eo.alignment = eval::Alignment::kSim3;
  const eval::Metrics kf = eval::evaluate(r.keyframes, gt, eo);
  std::printf("mono keyframes: %zu poses, ATE %.4f m (Sim(3), scale %.4f), normalized %.3f %%\n",
              kf.matched, kf.ate_rmse_m, kf.transform.s, kf.normalized_error_pct);
  EXPECT_LT(kf.normalized_error_pct, kMonoBoundPct);
  EXPECT_NEAR(kf.transform.s, 1.0, 0.05) << "metric scale from the IMU";
}

TEST_F(VioE2e, InitializationFromMotion) {
  const dataset::Sequence seq = dataset::read_sequence(dir_);
  golden::vio::VioConfig cfg;
  cfg.vio.init = "motion";
  const golden::vio::VioResult r = run::run_vio(seq, cfg);
  for (const auto& m : r.messages) std::printf("  %s\n", m.c_str());
  EXPECT_EQ(r.init_mode, "motion");
  EXPECT_EQ(r.resets, 0u);
  const eval::Metrics kf = eval::evaluate(r.keyframes, eval::from_ground_truth(seq.ground_truth));
  std::printf("from motion: %zu poses, normalized %.3f %%\n", kf.matched, kf.normalized_error_pct);
  EXPECT_LT(kf.normalized_error_pct, kKeyframeBoundPct);
}

// Two seconds of textureless frames in flight: the front end loses every
// feature, the back end propagates with the IMU alone and says so, and the
// tracks come back afterwards.
TEST_F(VioE2e, VisionLossIsBridgedByTheImu) {
  const dataset::Sequence seq = dataset::read_sequence(dir_);
  golden::vio::VioConfig cfg;
  golden::vio::VioPipeline vio(cfg, seq.calibration);
  const std::int64_t t0 = seq.frames.front().timestamp_ns;
  const cv::Mat flat(seq.calibration.cameras[0].height, seq.calibration.cameras[0].width, CV_8UC1,
                     cv::Scalar(128));
  for (std::size_t i = 0; i < seq.frames.size(); ++i) {
    const double t = (seq.frames[i].timestamp_ns - t0) * 1e-9;
    const bool blind = t >= 6.0 && t < 8.0;
    vio.process(seq.frames[i].timestamp_ns, blind ? flat : seq.left(i), blind ? flat : seq.right(i),
                seq.imu);
  }
  const golden::vio::VioResult r = vio.finish();
  std::size_t imu_only = 0;
  for (const auto& m : r.messages) imu_only += m.find("IMU-only") != std::string::npos;
  EXPECT_GE(imu_only, 5u) << "keyframes without vision are reported";
  EXPECT_EQ(r.resets, 0u);
  const eval::Metrics kf = eval::evaluate(r.keyframes, eval::from_ground_truth(seq.ground_truth));
  std::printf(
      "with 2 s of vision loss: normalized %.3f %%, max error %.4f m, %zu IMU-only keyframes\n",
      kf.normalized_error_pct, kf.ate_max_m, imu_only);
  // The IMU alone drifts over 2 s; the bound is twice the stereo bound.
  EXPECT_LT(kf.normalized_error_pct, 2 * kKeyframeBoundPct);
}

}  // namespace
