// End to end from a static start: 4.5 s of the easy preset with 2 s at rest
// on the ground before the take-off and the IMU vibrating (0.1 m/s^2 and
// 0.01 rad/s RMS per axis, 25-90 Hz), run through the golden VIO in stereo
// and mono. Against the generator's ground truth: initialized from rest,
// zero-velocity updates and at most one back-end keyframe per
// rest.keyframe_interval (1 s here) while still, the state held at rest, mono vision
// deferred until the take-off's parallax, no reset, the error bounds below;
// the frames found at rest at least half of those on the ground and at most
// those until 0.3 s after the take-off.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "navion/dataset/reader.h"
#include "navion/eval/metrics.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/run_vio.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;

constexpr double kRest = 2.0;      // s on the ground
constexpr double kDuration = 4.5;  // s: 2.5 s of the take-off's climb
// Stereo: ATE (SE(3)) over the path; mono: after Sim(3), and its scale.
constexpr double kStereoBoundPct = 1.0;
constexpr double kMonoBoundPct = 2.0;
constexpr double kMonoScaleError = 0.1;
// At rest: every keyframe's position within this of the first one (m), and
// unaligned, from the first pose: the final position within this (m).
constexpr double kRestHoldM = 0.01;
constexpr double kFinalDriftM = 0.1;

class RestStartE2e : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() /
           ("navion_rest_start_e2e_" + std::to_string(::getpid()));
    synth::GeneratorOptions o;
    o.preset = "easy";
    o.duration_s = kDuration;
    o.seed = 1;
    o.rest_s = kRest;
    o.vibration_accel = 0.1;
    o.vibration_gyro = 0.01;
    synth::Generator g(o);
    g.write(dir_);
    start_ns_ = g.start_ns();
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  // Checks shared by both modes; returns the keyframes' metrics.
  static eval::Metrics check(const golden::vio::VioResult& r, const dataset::Sequence& seq,
                             eval::Alignment alignment) {
    for (const auto& m : r.messages) std::printf("  %s\n", m.c_str());
    EXPECT_EQ(r.init_mode, "rest");
    EXPECT_LT(static_cast<double>(r.init_t_ns - start_ns_) * 1e-9, 0.5)
        << "initialized late: the IMU window at rest should pass at the first keyframe";
    EXPECT_EQ(r.resets, 0u);
    // Keyframe rule at rest: about one per second while still, none piling up.
    int still = 0;
    for (const Pose& p : r.keyframes)
      if (static_cast<double>(p.t_ns - start_ns_) * 1e-9 < kRest - 0.1) ++still;
    EXPECT_LE(still, 4) << "back-end keyframes during the first " << kRest << " s";
    EXPECT_GE(r.rest_keyframes, 2u);
    // Frames found at rest: most of those on the ground, none long after the take-off.
    std::size_t on_ground = 0, until_lag = 0;
    for (const auto& f : seq.frames) {
      const double t = static_cast<double>(f.timestamp_ns - start_ns_) * 1e-9;
      on_ground += t < kRest;
      until_lag += t < kRest + 0.3;
    }
    EXPECT_GE(r.rest_frames, on_ground / 2) << on_ground << " frames on the ground";
    EXPECT_LE(r.rest_frames, until_lag) << until_lag << " frames until 0.3 s after the take-off";
    EXPECT_GT(r.rest_tracked_keyframes, 0u);
    // The state is held: the keyframes at rest stay where the first one is.
    const Pose& first = r.keyframes.front();
    for (const Pose& p : r.keyframes)
      if (static_cast<double>(p.t_ns - start_ns_) * 1e-9 < kRest - 0.1)
        EXPECT_LT((p.p - first.p).norm(), kRestHoldM)
            << "keyframe at " << (p.t_ns - start_ns_) * 1e-9 << " s moved at rest";
    const Trajectory gt = eval::from_ground_truth(seq.ground_truth);
    eval::EvalOptions eo;
    eo.alignment = alignment;
    const eval::Metrics kf = eval::evaluate(r.keyframes, gt, eo);
    std::printf(
        "keyframes: %zu poses, ATE %.4f m over %.2f m, normalized %.3f %%, rotation %.3f deg, "
        "scale %.4f, unaligned final drift %.4f m\n",
        kf.matched, kf.ate_rmse_m, kf.path_length_m, kf.normalized_error_pct, kf.ate_rot_rmse_deg,
        kf.transform.s, kf.drift_final_m);
    EXPECT_GT(kf.path_length_m, 0.5) << "the take-off climbs";
    EXPECT_LT(kf.drift_final_m, kFinalDriftM) << "diverged";
    return kf;
  }

  // The defaults with the keyframe rule at rest on (one back-end keyframe a second).
  static golden::vio::VioConfig config(bool stereo) {
    golden::vio::VioConfig c;
    c.vfe.keyframe.stereo = stereo;
    c.rest.keyframe_interval = 1.0;
    return c;
  }

  static std::filesystem::path dir_;
  static std::int64_t start_ns_;
};
std::filesystem::path RestStartE2e::dir_;
std::int64_t RestStartE2e::start_ns_ = 0;

TEST_F(RestStartE2e, Stereo) {
  const dataset::Sequence seq = dataset::read_sequence(dir_);
  const golden::vio::VioResult r = run::run_vio(seq, config(true));
  const eval::Metrics kf = check(r, seq, eval::Alignment::kSE3);
  EXPECT_LT(kf.normalized_error_pct, kStereoBoundPct);
  EXPECT_EQ(r.vision_t_ns, 0) << "stereo has vision from the start";
}

TEST_F(RestStartE2e, MonoDefersVisionUntilParallax) {
  const dataset::Sequence seq = dataset::read_sequence(dir_);
  const golden::vio::VioResult r = run::run_vio(seq, config(false));
  const eval::Metrics kf = check(r, seq, eval::Alignment::kSim3);
  EXPECT_LT(kf.normalized_error_pct, kMonoBoundPct);
  EXPECT_NEAR(kf.transform.s, 1.0, kMonoScaleError) << "metric scale from the IMU";
  const double vision_s = static_cast<double>(r.vision_t_ns - start_ns_) * 1e-9;
  EXPECT_GT(vision_s, kRest) << "vision before the take-off (no parallax at rest)";
  EXPECT_LT(vision_s, kRest + 1.5) << "vision too late after the take-off";
  for (const auto& d : r.keyframe_log)
    if (d.t_ns < r.vision_t_ns)
      EXPECT_EQ(d.vision_factors, 0)
          << "vision factor at " << (d.t_ns - start_ns_) * 1e-9 << " s, before parallax";
  std::size_t after = 0;
  for (const auto& d : r.keyframe_log) after += d.t_ns > r.vision_t_ns && d.vision_factors > 20;
  EXPECT_GE(after, 5u) << "keyframes with vision factors after the take-off";
}

}  // namespace
