// Stationarity detector: on IMU samples generated here (gravity, white noise
// of EuRoC's densities at 200 Hz, vibration tones) at rest and in slow
// motion, and on tracks with a known displacement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "navion/golden/vio/stationarity.h"

namespace {

using namespace navion;
using namespace navion::golden::vio;
namespace vfe = navion::golden::vfe;

constexpr double kGravity = 9.81;
constexpr double kRate = 200.0;
const Eigen::Vector3d kGyroBias(0.003, -0.002, 0.001);

// Body motion: R(t) from a constant rate about z, position p(t) (second
// derivative `accel`), the IMU measuring R^T (a + g) and omega + bias, with
// noise and vibration.
struct Motion {
  double yaw_rate = 0;                             // rad/s
  std::function<Eigen::Vector3d(double)> accel_w;  // m/s^2 in the world
};

std::vector<ImuSample> generate(const Motion& m, double duration, std::uint32_t seed,
                                double vibration_accel = 0.1, double vibration_gyro = 0.01) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  const double dt = 1.0 / kRate;
  const double sg = 1.7e-4 / std::sqrt(dt), sa = 2.0e-3 / std::sqrt(dt);
  // Four tones per axis of RMS vibration_* (each adds amplitude^2 / 2 to the variance).
  const double tone = std::sqrt(2.0 / 4.0);
  std::vector<ImuSample> out;
  for (int k = 0; k * dt <= duration; ++k) {
    const double t = k * dt;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(m.yaw_rate * t, Eigen::Vector3d::UnitZ()).matrix();
    const Eigen::Vector3d a = m.accel_w ? m.accel_w(t) : Eigen::Vector3d::Zero();
    ImuSample s;
    s.t_ns = static_cast<std::int64_t>(std::llround(t * 1e9));
    s.gyro = Eigen::Vector3d(0, 0, m.yaw_rate) + kGyroBias;
    s.accel = R.transpose() * (a + Eigen::Vector3d(0, 0, kGravity));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 4; ++j) {
        const double f = 2 * M_PI * (25.0 + 17.0 * j + 3.0 * i);
        s.gyro[i] += vibration_gyro * tone * std::sin(f * t + i + 2 * j);
        s.accel[i] += vibration_accel * tone * std::sin(1.1 * f * t + 2 * i + j);
      }
      s.gyro[i] += sg * n(rng);
      s.accel[i] += sa * n(rng);
    }
    out.push_back(s);
  }
  return out;
}

// Fraction of the windows ending at 50 ms steps from 0.2 s on that are at rest.
double rest_fraction(const std::vector<ImuSample>& imu, double duration,
                     const Eigen::Vector3d* bias) {
  const VioParams p;
  const RestParams r;
  int rest = 0, n = 0;
  for (double t = 0.2; t <= duration; t += 0.05, ++n) {
    const auto t_ns = static_cast<std::int64_t>(std::llround(t * 1e9));
    rest += imu_at_rest(imu_window_stats(imu, t_ns - 200'000'000, t_ns), p, r, kGravity, bias);
  }
  return static_cast<double>(rest) / n;
}

TEST(Stationarity, ImuAtRestWithVibration) {
  const std::vector<ImuSample> imu = generate(Motion{}, 5.0, 1);
  const double before = rest_fraction(imu, 5.0, nullptr);
  const double after = rest_fraction(imu, 5.0, &kGyroBias);
  EXPECT_GE(before, 0.95) << "windows at rest found still, without a bias estimate";
  EXPECT_GE(after, 0.95) << "windows at rest found still, with the bias estimate";
}

TEST(Stationarity, ImuInSlowMotion) {
  // Horizontal sway of 5 cm at 1 Hz (peak 0.3 m/s, 2 m/s^2).
  Motion sway;
  sway.accel_w = [](double t) {
    const double w = 2 * M_PI;
    return Eigen::Vector3d(-0.05 * w * w * std::sin(w * t), 0, 0);
  };
  EXPECT_LE(rest_fraction(generate(sway, 5.0, 2), 5.0, nullptr), 0.05)
      << "swaying windows found still";
  // A steady turn of 0.05 rad/s: no spread in the rates, only their mean
  // against the bias estimate (and the images) tell it from rest.
  Motion turn;
  turn.yaw_rate = 0.05;
  const std::vector<ImuSample> imu = generate(turn, 5.0, 3);
  EXPECT_EQ(rest_fraction(imu, 5.0, &kGyroBias), 0.0) << "turning windows found still";
  // A vertical take-off ramp: acceleration rising to 1 m/s^2 over 1 s.
  Motion lift;
  lift.accel_w = [](double t) { return Eigen::Vector3d(0, 0, std::min(1.0, t)); };
  EXPECT_LE(rest_fraction(generate(lift, 3.0, 4), 3.0, nullptr), 0.25)
      << "lifting windows found still (only its first 0.5 s may pass)";
}

std::vector<vfe::Observation> tracks(int n, double dx_px, double f, int id0 = 0) {
  std::vector<vfe::Observation> v;
  for (int k = 0; k < n; ++k) {
    vfe::Observation o;
    o.id = static_cast<std::uint64_t>(id0 + k);
    o.xn = Eigen::Vector2d(0.01 * (k % 17) + dx_px / f, -0.2 + 0.013 * (k % 29));
    v.push_back(o);
  }
  return v;
}

TEST(Stationarity, MedianFlowOfKnownDisplacements) {
  const double f = 450.0;
  std::vector<vfe::Observation> prev = tracks(50, 0.0, f), curr = tracks(50, 0.4, f);
  // Ten outliers moving 30 px do not move the median.
  for (int k = 0; k < 10; ++k) curr[static_cast<std::size_t>(k)].xn.x() += 30.0 / f;
  int common = 0;
  const double flow = median_flow_px(prev, curr, f, common);
  EXPECT_EQ(common, 50);
  EXPECT_NEAR(flow, 0.4, 1e-9) << "median flow " << flow;
  EXPECT_TRUE(std::isnan(median_flow_px(prev, tracks(5, 0.0, f, 1000), f, common)));
  EXPECT_EQ(common, 0);
}

TEST(Stationarity, DetectorNeedsStillImagesAndImu) {
  const double f = 450.0;
  const VioParams p;
  const RestParams r;
  const std::vector<ImuSample> still = generate(Motion{}, 2.0, 5);
  const auto at = [](double t) { return static_cast<std::int64_t>(std::llround(t * 1e9)); };
  // Still IMU, tracks still (0.05 px of jitter): at rest.
  StationarityDetector a(p, r, kGravity, f);
  a.update(still, at(0.5), tracks(100, 0.0, f), nullptr);
  EXPECT_TRUE(a.update(still, at(0.55), tracks(100, 0.05, f), nullptr).at_rest());
  // Still IMU, tracks 2 px from where they were (a constant velocity): moving.
  StationarityDetector b(p, r, kGravity, f);
  b.update(still, at(0.5), tracks(100, 0.0, f), nullptr);
  const RestCheck c = b.update(still, at(0.55), tracks(100, 2.0, f), nullptr);
  EXPECT_TRUE(c.imu);
  EXPECT_FALSE(c.images) << "flow " << c.flow_px;
  EXPECT_FALSE(c.at_rest());
  // Too few tracks: not at rest.
  StationarityDetector d(p, r, kGravity, f);
  d.update(still, at(0.5), tracks(5, 0.0, f), nullptr);
  EXPECT_FALSE(d.update(still, at(0.55), tracks(5, 0.0, f), nullptr).at_rest());
  // Most tracks replaced at once: the previous verdict holds.
  a.update(still, at(0.6), tracks(100, 0.05, f), nullptr);
  std::vector<vfe::Observation> replaced = tracks(100, 0.0, f, 5000);
  for (int k = 0; k < 20; ++k)
    replaced[static_cast<std::size_t>(k)].id = static_cast<std::uint64_t>(k);
  EXPECT_TRUE(a.update(still, at(0.65), replaced, nullptr).images);
}

}  // namespace
