// integrate_interval: sample selection over a keyframe interval, and every
// degenerate input reported with a clear status.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "navion/golden/ife/preintegration.h"
#include "navion/golden/ife/so3.h"
#include "trajectory.h"

namespace {

using namespace navion::golden::ife;
using navion::ImuSample;
namespace so3 = navion::golden::so3;

constexpr std::int64_t kMs = 1000000;
constexpr std::int64_t kPeriod = 5 * kMs;  // 200 Hz

std::vector<ImuSample> regular(int n, std::int64_t t0 = 0) {
  auto s = test::Trajectory().samples(0.0, 200.0, n);
  for (int k = 0; k < n; ++k) s[k].t_ns = t0 + k * kPeriod;
  return s;
}

// The same interval integrated by hand: sample k held for dt_k seconds.
Preintegration by_hand(const std::vector<std::pair<const ImuSample*, double>>& holds) {
  Preintegration p{ImuParams{}};
  for (const auto& [s, dt] : holds) p.integrate(s->gyro, s->accel, dt);
  return p;
}

void expect_same(const Preintegration& a, const Preintegration& b) {
  EXPECT_LT(so3::Log(a.delta_R().transpose() * b.delta_R()).norm(), 1e-14);
  EXPECT_LT((a.delta_v() - b.delta_v()).norm(), 1e-14);
  EXPECT_LT((a.delta_p() - b.delta_p()).norm(), 1e-14);
  EXPECT_NEAR(a.delta_t(), b.delta_t(), 1e-15);
}

TEST(ImuInterval, AlignedInterval) {
  const auto s = regular(100);
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 10 * kPeriod, 50 * kPeriod);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.describe(), "ok");
  EXPECT_EQ(r.used, 40);
  EXPECT_EQ(pim.steps(), 40);
  EXPECT_NEAR(pim.delta_t(), 0.2, 1e-12);
  std::vector<std::pair<const ImuSample*, double>> h;
  for (int k = 10; k < 50; ++k) h.push_back({&s[k], 0.005});
  expect_same(pim, by_hand(h));
}

TEST(ImuInterval, UnalignedIntervalSplitsTheEndSamples) {
  const auto s = regular(100);
  Preintegration pim{ImuParams{}};
  // From 2 ms after sample 10 to 3 ms after sample 20.
  const IntegrationReport r =
      integrate_interval(pim, s, 10 * kPeriod + 2 * kMs, 20 * kPeriod + 3 * kMs);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.used, 11);
  std::vector<std::pair<const ImuSample*, double>> h = {{&s[10], 0.003}};
  for (int k = 11; k < 20; ++k) h.push_back({&s[k], 0.005});
  h.push_back({&s[20], 0.003});
  expect_same(pim, by_hand(h));
}

TEST(ImuInterval, NoSamples) {
  Preintegration pim{ImuParams{}};
  const std::vector<ImuSample> none;
  IntegrationReport r = integrate_interval(pim, none, 0, 200 * kMs);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.issues, kImuNoSamples);
  EXPECT_NE(r.describe().find("no IMU sample"), std::string::npos) << r.describe();
  EXPECT_EQ(pim.steps(), 0);
  EXPECT_EQ(pim.delta_R(), Mat3::Identity());
  // Samples only after the interval are no samples for it either.
  const auto late = regular(10, 300 * kMs);
  r = integrate_interval(pim, late, 0, 200 * kMs);
  EXPECT_EQ(r.issues, kImuNoSamples);
  EXPECT_EQ(pim.steps(), 0);
}

TEST(ImuInterval, BadInterval) {
  const auto s = regular(10);
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 20 * kMs, 20 * kMs);
  EXPECT_EQ(r.issues, kImuBadInterval);
  EXPECT_NE(r.describe().find("bad interval"), std::string::npos);
  EXPECT_EQ(pim.steps(), 0);
}

TEST(ImuInterval, GapIsBridgedAndReported) {
  auto s = regular(100);
  s.erase(s.begin() + 30, s.begin() + 40);  // 50 ms without data, 55 ms held
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 10 * kPeriod, 60 * kPeriod);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.issues, kImuGap);
  EXPECT_NEAR(r.largest_hold, 0.055, 1e-12);
  EXPECT_NE(r.describe().find("IMU gap"), std::string::npos) << r.describe();
  EXPECT_NEAR(pim.delta_t(), 0.25, 1e-12);  // the whole interval is still covered
  EXPECT_EQ(r.used, 40);
}

TEST(ImuInterval, LeadingAndTrailingGaps) {
  const auto s = regular(20, 100 * kMs);  // data from 100 ms to 195 ms
  Preintegration pim{ImuParams{}};
  IntegrationReport r =
      integrate_interval(pim, s, 50 * kMs, 150 * kMs);  // starts 50 ms before the data
  EXPECT_EQ(r.issues, kImuGap) << r.describe();
  EXPECT_NEAR(r.largest_hold, 0.05, 1e-12);
  EXPECT_NEAR(pim.delta_t(), 0.1, 1e-12);
  pim.reset(Vec3::Zero(), Vec3::Zero());
  r = integrate_interval(pim, s, 150 * kMs, 300 * kMs);  // runs 105 ms past the data
  EXPECT_EQ(r.issues, kImuGap) << r.describe();
  EXPECT_NEAR(r.largest_hold, 0.105, 1e-12);
  EXPECT_NEAR(pim.delta_t(), 0.15, 1e-12);
}

TEST(ImuInterval, OutOfOrderDuplicateAndNonFiniteSamplesAreSkipped) {
  const auto clean = regular(60);
  auto s = clean;
  s.insert(s.begin() + 21, s[20]);      // duplicate of sample 20
  s.insert(s.begin() + 31, clean[25]);  // an old sample arriving late
  s.insert(s.begin() + 41, clean[35]);  // and another
  ImuSample bad = clean[45];
  bad.t_ns += 1 * kMs;
  bad.gyro.x() = std::numeric_limits<double>::quiet_NaN();
  s.insert(s.begin() + 49, bad);
  Preintegration pim{ImuParams{}}, ref{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 10 * kPeriod, 55 * kPeriod);
  EXPECT_EQ(r.issues, kImuDuplicate | kImuOutOfOrder | kImuNonFinite) << r.describe();
  EXPECT_EQ(r.duplicates, 1);
  EXPECT_EQ(r.out_of_order, 2);
  EXPECT_EQ(r.non_finite, 1);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.describe().find("2 out-of-order sample(s) skipped"), std::string::npos)
      << r.describe();
  // What remains is exactly the clean stream.
  const IntegrationReport rc = integrate_interval(ref, clean, 10 * kPeriod, 55 * kPeriod);
  EXPECT_TRUE(rc.ok());
  expect_same(pim, ref);
}

TEST(ImuInterval, DuplicatesAloneStillOk) {
  auto s = regular(30);
  s.insert(s.begin() + 11, s[10]);
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 0, 25 * kPeriod);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.issues, kImuDuplicate);
  EXPECT_EQ(r.used, 25);
}

TEST(ImuInterval, ZeroMotionSamples) {
  // All-zero samples (a sensor that reads nothing): deltas stay the
  // identity and zero, the covariance still grows, nothing is flagged.
  std::vector<ImuSample> s(41);
  for (int k = 0; k <= 40; ++k) s[k].t_ns = k * kPeriod;
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 0, 40 * kPeriod);
  EXPECT_TRUE(r.ok());
  EXPECT_LT((pim.delta_R() - Mat3::Identity()).norm(), 1e-15);
  EXPECT_EQ(pim.delta_v(), Vec3::Zero());
  EXPECT_EQ(pim.delta_p(), Vec3::Zero());
  // At rest the variances are the densities' sigma^2 T (white noise, after
  // the sigma^2 / dt discretization) and sigma^2 T (bias random walk).
  const ImuParams p;
  const double T = 0.2;
  EXPECT_NEAR(pim.covariance()(0, 0), p.gyro_noise_density * p.gyro_noise_density * T, 1e-15);
  EXPECT_NEAR(pim.covariance()(3, 3), p.accel_noise_density * p.accel_noise_density * T, 1e-15);
  EXPECT_NEAR(pim.covariance15()(9, 9), p.gyro_random_walk * p.gyro_random_walk * T, 1e-15);
  EXPECT_NEAR(pim.covariance15()(12, 12), p.accel_random_walk * p.accel_random_walk * T, 1e-15);
}

}  // namespace
