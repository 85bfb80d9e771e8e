// The fixed-lag smoother on simulated measurements: landmarks projected
// through the true trajectory with pixel noise, IMU from the true trajectory
// (with noise and biases). Checks the estimate against the truth, IMU-only
// stretches, damping and reset on a singular H, and bounded memory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "navion/golden/be/smoother.h"
#include "sim_world.h"

namespace {

using namespace navion::golden::be;
namespace so3 = navion::golden::so3;
using navion::golden::ife::ImuParams;

struct RunResult {
  double max_position_error = 0, final_position_error = 0, max_rotation_error_deg = 0,
         final_velocity_error = 0;
  Vec3 final_ba = Vec3::Zero(), final_bg = Vec3::Zero();
  std::vector<std::string> messages;
  int resets = 0;
  std::size_t max_landmarks = 0, max_window = 0;
};

// Runs `keyframes` keyframes; features are withheld for keyframes in [blind_from, blind_to).
RunResult run(const test::SimOptions& o, BeParams p, int keyframes, int blind_from = -1,
              int blind_to = -1, const Mat15* prior = nullptr) {
  test::SimWorld w(o);
  // The measurement model matches the simulated pixel noise.
  p.pixel_sigma = o.pixel_noise;
  p.huber_pixels = 3.0 * o.pixel_noise;
  ImuParams imu;
  // The simulated IMU noise per sample is sigma_c / sqrt(dt).
  if (o.gyro_noise > 0) imu.gyro_noise_density = o.gyro_noise * std::sqrt(1.0 / o.imu_rate);
  if (o.accel_noise > 0) imu.accel_noise_density = o.accel_noise * std::sqrt(1.0 / o.imu_rate);
  Smoother s(p, w.camera(), o.stereo);
  KeyframeState x0 = w.truth(0);
  x0.bg.setZero();
  x0.ba.setZero();
  s.initialize(x0.t_ns, x0, prior ? *prior : Smoother::prior_information(p, x0.R_w_b),
               w.features(0));
  RunResult out;
  for (int kf = 1; kf < keyframes; ++kf) {
    const KeyframeState& last = s.latest();
    const bool blind = kf >= blind_from && kf < blind_to;
    const KeyframeReport& rep =
        s.add_keyframe(w.truth(kf).t_ns, w.preintegrate(kf, imu, last.bg, last.ba),
                       blind ? std::vector<FeatureObservation>{} : w.features(kf));
    for (const auto& m : rep.messages) out.messages.push_back(m);
    out.resets += rep.reset;
    const KeyframeState t = w.truth(kf);
    const KeyframeState& e = s.latest();
    out.max_position_error = std::max(out.max_position_error, (e.p_w_b - t.p_w_b).norm());
    out.max_rotation_error_deg = std::max(
        out.max_rotation_error_deg, so3::Log(t.R_w_b.transpose() * e.R_w_b).norm() * 180 / M_PI);
    out.final_position_error = (e.p_w_b - t.p_w_b).norm();
    out.final_velocity_error = (e.v_w_b - t.v_w_b).norm();
    out.final_ba = e.ba;
    out.final_bg = e.bg;
    out.max_landmarks = std::max(out.max_landmarks, s.landmark_count());
    out.max_window = std::max(out.max_window, s.states().size());
  }
  return out;
}

TEST(Smoother, StereoTracksTheTruth) {
  test::SimOptions o;
  o.gyro_noise = 2e-3;
  o.accel_noise = 2e-2;
  o.bg = Vec3(0.004, -0.003, 0.002);
  o.ba = Vec3(0.05, -0.04, 0.03);
  const RunResult r = run(o, BeParams{}, 50);
  std::printf(
      "stereo: max position error %.4f m, final %.4f m, max rotation error %.3f deg, velocity %.4f "
      "m/s\n",
      r.max_position_error, r.final_position_error, r.max_rotation_error_deg,
      r.final_velocity_error);
  EXPECT_LT(r.max_position_error, 0.05);
  EXPECT_LT(r.max_rotation_error_deg, 0.5);
  EXPECT_LT(r.final_velocity_error, 0.05);
  EXPECT_LT((r.final_bg - o.bg).norm(), 1e-3) << "gyro bias " << r.final_bg.transpose();
  EXPECT_TRUE(r.messages.empty()) << r.messages.front();
  EXPECT_EQ(static_cast<int>(r.max_window), BeParams{}.horizon);
}

TEST(Smoother, MonoTracksTheTruth) {
  test::SimOptions o;
  o.stereo = false;
  o.gyro_noise = 2e-3;
  o.accel_noise = 2e-2;
  BeParams p;
  const RunResult r = run(o, p, 50);
  std::printf("mono: max position error %.4f m, final %.4f m, max rotation error %.3f deg\n",
              r.max_position_error, r.final_position_error, r.max_rotation_error_deg);
  EXPECT_LT(r.max_position_error, 0.15);
  EXPECT_LT(r.max_rotation_error_deg, 1.0);
}

TEST(Smoother, ImuOnlyStretchStaysBounded) {
  test::SimOptions o;
  o.gyro_noise = 2e-3;
  o.accel_noise = 2e-2;
  // Ten keyframes (2 s) without any feature, then vision returns.
  const RunResult r = run(o, BeParams{}, 45, 20, 30);
  std::printf("IMU-only stretch: max position error %.4f m, final %.4f m\n", r.max_position_error,
              r.final_position_error);
  EXPECT_LT(r.max_position_error, 0.3);
  EXPECT_LT(r.final_position_error, 0.1);
}

TEST(Smoother, SingularHIsDampedWithAMessage) {
  test::SimOptions o;
  BeParams p;
  // No prior on position and yaw: H is singular along the gauge directions.
  Mat15 prior = Smoother::prior_information(p, test::SimWorld(o).truth(0).R_w_b);
  prior.block<3, 3>(kPos, kPos).setZero();
  prior.block<3, 3>(kRot, kRot).setZero();
  const RunResult r = run(o, p, 8, -1, -1, &prior);
  ASSERT_FALSE(r.messages.empty());
  EXPECT_NE(r.messages.front().find("back end"), std::string::npos) << r.messages.front();
  EXPECT_EQ(r.resets, 0);
  EXPECT_LT(r.max_position_error, 0.1);
}

TEST(Smoother, UnsolvableHResetsTheWindow) {
  test::SimOptions o;
  BeParams p;
  p.damping_retries = 0;  // no damping: the singular H cannot be solved
  Mat15 prior = Mat15::Zero();
  const RunResult r = run(o, p, 8, -1, -1, &prior);
  EXPECT_GT(r.resets, 0);
  bool found = false;
  for (const auto& m : r.messages) found = found || m.find("reset") != std::string::npos;
  EXPECT_TRUE(found);
  EXPECT_LT(r.max_position_error, 0.1) << "after the reset the IMU prediction is kept";
}

TEST(Smoother, MemoryStaysBoundedOnALongRun) {
  test::SimOptions o;
  o.max_features = 60;
  BeParams p;
  p.horizon = 10;
  const RunResult r = run(o, p, 150);
  EXPECT_EQ(static_cast<int>(r.max_window), p.horizon);
  // Each keyframe adds at most max_features landmarks; none outlives the window.
  EXPECT_LE(r.max_landmarks, static_cast<std::size_t>(o.max_features * p.horizon));
  EXPECT_LT(r.max_position_error, 0.1);
}

}  // namespace
