// The initializer against situations with a known answer: a still IMU at a
// known attitude with a known gyro bias, and the analytic motion of
// golden/ife/tests/trajectory.h seen as stereo points of known landmarks,
// its IMU preintegrated by the golden IFE. Estimates are compared in the body
// frame (the world's yaw is free); each bound is stated where it is checked.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "navion/common/calibration.h"
#include "navion/golden/ife/so3.h"
#include "navion/golden/vio/initializer.h"
#include "trajectory.h"

namespace navion::golden::vio {
namespace {

using ife::Mat3;
using ife::Vec3;

constexpr double kG = 9.81;
constexpr std::int64_t kT = 5'000'000'000;  // end of the rest window, ns
constexpr std::int64_t kStep = 5'000'000;   // 200 Hz

// Angle between two directions, rad.
double angle(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// The EuRoC left camera in the body (IMU) frame.
Eigen::Isometry3d camera_in_body() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.matrix() = euroc_calibration().cameras[0].T_B_S;
  return T;
}

Initializer initializer(const VioParams& p = {}) { return Initializer(p, kG, camera_in_body()); }

// n samples of a still IMU every kStep up to kT: specific force R^T (0 0 g)
// and rate bg, with white noise of the given sigmas.
std::vector<ImuSample> still(const Mat3& R_w_b, const Vec3& bg, int n, double gyro_sigma = 0,
                             double accel_sigma = 0, double g = kG) {
  std::mt19937 rng(7);
  std::normal_distribution<double> unit;
  const auto noise = [&](double s) { return Vec3(s * unit(rng), s * unit(rng), s * unit(rng)); };
  std::vector<ImuSample> out;
  for (int k = n - 1; k >= 0; --k) {
    ImuSample s;
    s.t_ns = kT - k * kStep;
    s.gyro = bg + noise(gyro_sigma);
    s.accel = R_w_b.transpose() * Vec3(0, 0, g) + noise(accel_sigma);
    out.push_back(s);
  }
  return out;
}

const Mat3 kR = so3::Exp(Vec3(0.1, -0.2, 1.0));  // roll, pitch and some yaw
const Vec3 kBg(0.003, -0.002, 0.001);

TEST(ImuWindowStats, MeanAndDeviationPerAxisOverTheClosedWindow) {
  std::vector<ImuSample> imu;
  for (int k = 0; k < 10; ++k) {
    ImuSample s;
    s.t_ns = k * kStep;
    s.gyro = Vec3(k % 2 ? 0.3 : -0.1, 2.0, 0);  // mean 0.1, deviation 0.2 on x
    s.accel = Vec3(0, 0, k);
    imu.push_back(s);
  }
  imu[4].accel.x() = std::numeric_limits<double>::quiet_NaN();  // skipped
  // Samples 2..7 (both ends included), 4 skipped: 2 3 5 6 7.
  const ImuWindowStats s = imu_window_stats(imu, 2 * kStep, 7 * kStep);
  EXPECT_EQ(s.n, 5);
  EXPECT_NEAR(s.gyro_mean.x(), (-0.1 + 0.3 - 0.1 + 0.3 + 0.3) / 5, 1e-15);
  EXPECT_NEAR(s.gyro_std.y(), 0.0, 1e-7) << "constant axis";
  const double mean_z = (2 + 3 + 5 + 6 + 7) / 5.0;
  const double var_z =
      ((2 - mean_z) * (2 - mean_z) + (3 - mean_z) * (3 - mean_z) + (5 - mean_z) * (5 - mean_z) +
       (6 - mean_z) * (6 - mean_z) + (7 - mean_z) * (7 - mean_z)) /
      5;
  EXPECT_NEAR(s.accel_mean.z(), mean_z, 1e-14);
  EXPECT_NEAR(s.accel_std.z(), std::sqrt(var_z), 1e-12);
  EXPECT_EQ(imu_window_stats(imu, 20 * kStep, 30 * kStep).n, 0) << "empty window";
}

TEST(GravityAligned, TurnsTheUpDirectionOntoZ) {
  const Vec3 up = Vec3(0.3, -0.5, 0.8).normalized();
  const Mat3 R = gravity_aligned(up);
  EXPECT_LT((R * up - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
}

TEST(InitializerFromRest, RecoversRollPitchAndGyroBias) {
  const std::optional<be::KeyframeState> x = initializer().from_rest(still(kR, kBg, 60), kT);
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(x->t_ns, kT);
  // Noise-free: exact up to rounding.
  EXPECT_LT(angle(x->R_w_b.transpose() * Vec3::UnitZ(), kR.transpose() * Vec3::UnitZ()), 1e-12)
      << "gravity direction in the body frame";
  EXPECT_LT((x->bg - kBg).norm(), 1e-15);
  EXPECT_EQ(x->v_w_b, Vec3::Zero());
  EXPECT_EQ(x->p_w_b, Vec3::Zero());
  EXPECT_EQ(x->ba, Vec3::Zero()) << "the accel bias is not observable at rest";
}

TEST(InitializerFromRest, NoisyImuIsWithinTheStatisticalBound) {
  // Noise below the rest thresholds (0.02 rad/s, 0.15 m/s^2); the 0.2 s
  // window at 200 Hz holds n = 41 samples, so the mean's error per axis is
  // sigma / sqrt(41); the bounds are 4 of those (the direction: two axes).
  const double sg = 0.005, sa = 0.05, n = 41;
  const std::optional<be::KeyframeState> x =
      initializer().from_rest(still(kR, kBg, 100, sg, sa), kT);
  ASSERT_TRUE(x.has_value());
  const Vec3 bias_error = x->bg - kBg;
  EXPECT_LT(bias_error.cwiseAbs().maxCoeff(), 4 * sg / std::sqrt(n)) << bias_error.transpose();
  const double tilt = angle(x->R_w_b.transpose() * Vec3::UnitZ(), kR.transpose() * Vec3::UnitZ());
  EXPECT_LT(tilt, 4 * std::sqrt(2.0) * sa / (kG * std::sqrt(n))) << "tilt error " << tilt << " rad";
}

// A window beyond int64 nanoseconds is clamped to 1e9 s (the cast of
// 1e300 * 1e9 is undefined; x86 gives INT64_MIN, a window in the future).
TEST(InitializerFromRest, HugeRestWindowIsClampedNotOverflowed) {
  for (const double w : {1e300, 1e10, std::numeric_limits<double>::infinity()}) {
    VioParams p;
    p.rest_window = w;
    EXPECT_EQ(initializer(p).rest_window_ns(), 1'000'000'000'000'000'000) << "rest_window " << w;
  }
  VioParams p;
  p.rest_window = 0.2;
  EXPECT_EQ(initializer(p).rest_window_ns(), 200'000'000);
}

TEST(InitializerFromRest, RejectsMotionWrongGravityAndTooFewSamples) {
  const Initializer init = initializer();
  EXPECT_FALSE(init.from_rest(still(kR, kBg, 60, 0.05, 0), kT)) << "gyro deviation 0.05 rad/s";
  EXPECT_FALSE(init.from_rest(still(kR, kBg, 60, 0, 0.5), kT)) << "accel deviation 0.5 m/s^2";
  EXPECT_FALSE(init.from_rest(still(kR, kBg, 60, 0, 0, kG - 0.6), kT)) << "|f| 0.6 below g";
  EXPECT_TRUE(init.from_rest(still(kR, kBg, 60, 0, 0, kG - 0.4), kT)) << "|f| 0.4 below g";
  EXPECT_FALSE(init.from_rest(still(kR, kBg, 4), kT)) << "4 samples";
  EXPECT_TRUE(init.from_rest(still(kR, kBg, 5), kT)) << "5 samples";
  // Samples before the window do not count.
  EXPECT_FALSE(init.from_rest(still(kR, kBg, 60), kT + 500'000'000)) << "window after the IMU";
}

TEST(InitializerFromGravity, RecoversRollPitchOnly) {
  const Initializer init = initializer();
  const std::optional<be::KeyframeState> x = init.from_gravity(still(kR, kBg, 60, 0.05), kT);
  ASSERT_TRUE(x.has_value()) << "no rest check";
  EXPECT_LT(angle(x->R_w_b.transpose() * Vec3::UnitZ(), kR.transpose() * Vec3::UnitZ()), 1e-12);
  EXPECT_EQ(x->bg, Vec3::Zero());
  EXPECT_EQ(x->v_w_b, Vec3::Zero());
  EXPECT_FALSE(init.from_gravity(still(kR, kBg, 4), kT)) << "4 samples";
}

// Keyframes along the analytic trajectory every 0.25 s from t0, each with
// stereo points of the same landmarks; the IMU between them at 1 kHz,
// preintegrated by the golden IFE.
struct MotionCase {
  ife::test::Trajectory truth;
  std::vector<MotionKeyframe> keyframes;
  std::vector<double> t;  // keyframe times, s
};

MotionCase motion(int landmarks = 40, double point_sigma = 0, double gyro_sigma = 0,
                  double accel_sigma = 0, double point_scale = 1) {
  MotionCase c;
  std::mt19937 rng(11);
  std::normal_distribution<double> unit;
  std::uniform_real_distribution<double> box(-4.0, 4.0);
  std::vector<Vec3> L;
  for (int i = 0; i < landmarks; ++i) L.emplace_back(box(rng), box(rng), box(rng));
  const Eigen::Isometry3d T_b_c = camera_in_body();
  const double rate = 1000;
  const ife::ImuParams params;
  for (int k = 0; k <= 4; ++k) {
    const double tk = 1.0 + 0.25 * k;
    c.t.push_back(tk);
    Eigen::Isometry3d T_w_b = Eigen::Isometry3d::Identity();
    T_w_b.linear() = c.truth.R(tk);
    T_w_b.translation() = c.truth.p(tk);
    const Eigen::Isometry3d T_c_w = (T_w_b * T_b_c).inverse();
    MotionKeyframe kf{
        static_cast<std::int64_t>(std::llround(tk * 1e9)), {}, ife::Preintegration(params)};
    for (int i = 0; i < landmarks; ++i) {
      vfe::Observation o;
      o.id = 100 + static_cast<std::uint64_t>(i);
      o.stereo.status = vfe::StereoStatus::kValid;
      o.stereo.p_c0 = point_scale * (T_c_w * L[static_cast<std::size_t>(i)]) +
                      point_sigma * Vec3(unit(rng), unit(rng), unit(rng));
      kf.features.push_back(o);
    }
    if (k > 0) {
      for (const ImuSample& s : c.truth.samples(c.t[static_cast<std::size_t>(k - 1)], rate, 250)) {
        const Vec3 ng(gyro_sigma * unit(rng), gyro_sigma * unit(rng), gyro_sigma * unit(rng));
        const Vec3 na(accel_sigma * unit(rng), accel_sigma * unit(rng), accel_sigma * unit(rng));
        kf.pim.integrate(s.gyro + ng, s.accel + na, 1 / rate);
      }
    }
    c.keyframes.push_back(std::move(kf));
  }
  return c;
}

// Errors of a motion initialization against the truth, in the frames where
// the free yaw drops out.
struct MotionErrors {
  double gravity_b0;    // |g_b0 estimate - truth|, m/s^2
  double tilt;          // gravity direction in the last body frame, rad
  double velocity;      // body-frame velocity at the last keyframe, m/s
  double displacement;  // body-frame displacement first -> last keyframe, m
};

MotionErrors errors(const MotionCase& c, const MotionInit& m) {
  const double t0 = c.t.front(), tM = c.t.back();
  const Mat3 R0 = c.truth.R(t0), RM = c.truth.R(tM);
  const be::KeyframeState& x = *m.state;
  MotionErrors e;
  e.gravity_b0 = (m.gravity_b0 - R0.transpose() * c.truth.g()).norm();
  e.tilt = angle(x.R_w_b.transpose() * Vec3::UnitZ(), RM.transpose() * Vec3::UnitZ());
  e.velocity = (x.R_w_b.transpose() * x.v_w_b - RM.transpose() * c.truth.v(tM)).norm();
  e.displacement =
      (x.R_w_b.transpose() * x.p_w_b - RM.transpose() * (c.truth.p(tM) - c.truth.p(t0))).norm();
  return e;
}

TEST(InitializerFromMotion, RecoversGravityVelocityAndPosition) {
  const MotionCase c = motion();
  const MotionInit m = initializer().from_motion(c.keyframes);
  ASSERT_TRUE(m.state.has_value()) << m.message;
  EXPECT_TRUE(m.message.empty());
  EXPECT_EQ(m.state->t_ns, c.keyframes.back().t_ns);
  const MotionErrors e = errors(c, m);
  // Exact stereo points; what is left is the preintegration's discretization
  // of the 1 kHz IMU (the midpoint rule between samples) over 1 s of motion at up to ~2 rad/s and
  // ~3 m/s^2 (the rotation between keyframes is the gyro's, so it reaches the translations too).
  EXPECT_LT(e.gravity_b0, 0.05) << "m/s^2";
  EXPECT_LT(e.tilt, 0.002) << "rad";
  EXPECT_LT(e.velocity, 0.01) << "m/s";
  EXPECT_LT(e.displacement, 0.002) << "m";
}

TEST(InitializerFromMotion, NoisyPointsAndImuStayWithinBounds) {
  // 1 cm point noise (per axis) on 40 points, IMU white noise 0.002 rad/s and
  // 0.02 m/s^2 per sample.
  const MotionCase c = motion(40, 0.01, 0.002, 0.02);
  const MotionInit m = initializer().from_motion(c.keyframes);
  ASSERT_TRUE(m.state.has_value()) << m.message;
  const MotionErrors e = errors(c, m);
  EXPECT_LT(e.gravity_b0, 0.3) << "m/s^2";
  EXPECT_LT(e.tilt, 0.03) << "rad";
  EXPECT_LT(e.velocity, 0.05) << "m/s";
  EXPECT_LT(e.displacement, 0.02) << "m";
}

TEST(InitializerFromMotion, RejectsTooFewStereoMatches) {
  MotionCase c = motion(12);
  // Keyframe 2 keeps 7 valid points of the 12 (one more is invalid, 4 are new).
  auto& f = c.keyframes[2].features;
  f.resize(8);
  f[7].stereo.status = vfe::StereoStatus::kNoMatch;
  for (int i = 0; i < 4; ++i) {
    vfe::Observation o;
    o.id = 900 + static_cast<std::uint64_t>(i);
    o.stereo.status = vfe::StereoStatus::kValid;
    f.push_back(o);
  }
  const MotionInit m = initializer().from_motion(c.keyframes);
  EXPECT_FALSE(m.state.has_value());
  EXPECT_EQ(m.message, "initialization from motion: only 7 stereo matches between keyframes");
}

TEST(InitializerFromMotion, RejectsAGravityEstimateOfTheWrongMagnitude) {
  // Stereo points ten times too far (a wrong baseline) disagree with the IMU's
  // metric scale: the fitted gravity is far from 9.81 m/s^2.
  const MotionCase c = motion(40, 0, 0, 0, 10.0);
  const MotionInit m = initializer().from_motion(c.keyframes);
  EXPECT_FALSE(m.state.has_value());
  const double g = m.gravity_b0.norm();
  EXPECT_FALSE(std::abs(g - kG) < 0.3 * kG) << "fitted gravity " << g << " m/s^2";
  EXPECT_NE(m.message.find("gravity estimate"), std::string::npos) << m.message;
  EXPECT_NE(m.message.find("rejected"), std::string::npos) << m.message;
}

}  // namespace
}  // namespace navion::golden::vio
