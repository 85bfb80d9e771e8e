// integrate_interval: sample selection over a keyframe interval, the
// midpoint rule between samples against exact arithmetic, and every
// degenerate input reported with a clear status.
#include <gtest/gtest.h>

#include <algorithm>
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

// The same interval integrated by hand: one (gyro, accel, dt) per piece.
struct Piece {
  Vec3 gyro, accel;
  double dt;
};
Preintegration by_hand(const std::vector<Piece>& pieces) {
  Preintegration p{ImuParams{}};
  for (const Piece& q : pieces) p.integrate(q.gyro, q.accel, q.dt);
  return p;
}

// The piece between samples a and b: the mean of their rates.
Piece between(const ImuSample& a, const ImuSample& b) {
  return {0.5 * (a.gyro + b.gyro), 0.5 * (a.accel + b.accel), (b.t_ns - a.t_ns) * 1e-9};
}

// The rates at a + f (b - a), 0 <= f <= 1, linear between a and b.
ImuSample at(const ImuSample& a, const ImuSample& b, double f) {
  return {a.t_ns + std::llround(f * static_cast<double>(b.t_ns - a.t_ns)),
          (1 - f) * a.gyro + f * b.gyro, (1 - f) * a.accel + f * b.accel};
}

void expect_same(const Preintegration& a, const Preintegration& b, double tol = 1e-14) {
  EXPECT_LT(so3::Log(a.delta_R().transpose() * b.delta_R()).norm(), tol);
  EXPECT_LT((a.delta_v() - b.delta_v()).norm(), tol);
  EXPECT_LT((a.delta_p() - b.delta_p()).norm(), tol);
  EXPECT_NEAR(a.delta_t(), b.delta_t(), 1e-15);
}

TEST(ImuInterval, AlignedInterval) {
  const auto s = regular(100);
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 10 * kPeriod, 50 * kPeriod);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.describe(), "ok");
  EXPECT_EQ(r.used, 41);  // samples 10 .. 50: the one at the end closes the last piece
  EXPECT_EQ(r.end_holds, 0);
  EXPECT_EQ(pim.steps(), 40);
  EXPECT_NEAR(pim.delta_t(), 0.2, 1e-12);
  std::vector<Piece> h;
  for (int k = 10; k < 50; ++k) h.push_back(between(s[k], s[k + 1]));
  expect_same(pim, by_hand(h));
}

TEST(ImuInterval, UnalignedIntervalInterpolatesItsEnds) {
  const auto s = regular(100);
  Preintegration pim{ImuParams{}};
  // From 2 ms after sample 10 to 3 ms after sample 20.
  const IntegrationReport r =
      integrate_interval(pim, s, 10 * kPeriod + 2 * kMs, 20 * kPeriod + 3 * kMs);
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.used, 12);  // samples 10 .. 21
  EXPECT_EQ(r.end_holds, 0);
  EXPECT_EQ(pim.steps(), 11);
  std::vector<Piece> h = {between(at(s[10], s[11], 0.4), s[11])};
  for (int k = 11; k < 20; ++k) h.push_back(between(s[k], s[k + 1]));
  h.push_back(between(s[20], at(s[20], s[21], 0.6)));
  // The interpolation weights are computed differently (1 - f, f here).
  expect_same(pim, by_hand(h), 1e-13);
}

TEST(ImuInterval, RateLinearInTimeIsIntegratedExactly) {
  // Rotation about a fixed axis at a rate alpha + beta t, and a specific
  // force linear in time along it (no rotation of the force): the midpoint
  // rule is exact for both, at unequal sample spacing and with the
  // interval's ends between samples. Closed form: angle = alpha T + beta
  // (te^2 - tb^2) / 2, dv = axis (f0 T + f1 (te^2 - tb^2) / 2).
  const Vec3 axis = Vec3(1.0, -2.0, 0.5).normalized();
  const double alpha = 0.7, beta = 3.0, f0 = 1.5, f1 = -4.0;
  std::vector<ImuSample> s;
  std::int64_t t = 0;
  for (int k = 0; k < 60; ++k) {
    const double ts = static_cast<double>(t) * 1e-9;
    s.push_back({t, (alpha + beta * ts) * axis, (f0 + f1 * ts) * axis});
    t += (k % 3 == 0 ? 3 : 7) * kMs;  // unequal spacing
  }
  const std::int64_t tb = 11 * kMs + 123, te = 250 * kMs + 4567;
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, tb, te);
  EXPECT_TRUE(r.ok()) << r.describe();
  const double b = static_cast<double>(tb) * 1e-9, e = static_cast<double>(te) * 1e-9;
  const double angle = alpha * (e - b) + beta * (e * e - b * b) / 2;
  const Vec3 phi = so3::Log(pim.delta_R());
  EXPECT_LT((phi - angle * axis).norm(), 1e-12)
      << "angle " << phi.norm() << " rad, closed form " << angle << " rad";
  const Vec3 dv = (f0 * (e - b) + f1 * (e * e - b * b) / 2) * axis;
  EXPECT_LT((pim.delta_v() - dv).norm(), 1e-12)
      << "dv " << pim.delta_v().transpose() << ", closed form " << dv.transpose();
  // The zero-order hold this replaces lags by half a sample: off by about
  // beta T h / 2, far beyond the tolerance above.
  Preintegration zoh{ImuParams{}};
  for (std::size_t k = 0; k + 1 < s.size(); ++k) {
    const std::int64_t from = std::max(s[k].t_ns, tb), to = std::min(s[k + 1].t_ns, te);
    if (to > from) zoh.integrate(s[k].gyro, s[k].accel, (to - from) * 1e-9);
  }
  EXPECT_GT(std::abs(so3::Log(zoh.delta_R()).norm() - angle), 1e-4);
}

TEST(ImuInterval, ConstantRatesAsTheHold) {
  // Constant rates: interpolating changes nothing against holding each
  // sample (up to the interpolation's rounding).
  auto s = regular(60);
  for (ImuSample& x : s) {
    x.gyro = Vec3(0.3, -1.1, 0.6);
    x.accel = Vec3(0.5, 0.2, 9.7);
  }
  const std::int64_t tb = 10 * kPeriod + 1 * kMs, te = 40 * kPeriod + 4 * kMs;
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, tb, te);
  EXPECT_TRUE(r.ok()) << r.describe();
  std::vector<Piece> h = {{s[10].gyro, s[10].accel, 0.004}};
  for (int k = 11; k < 40; ++k) h.push_back({s[k].gyro, s[k].accel, 0.005});
  h.push_back({s[40].gyro, s[40].accel, 0.004});
  expect_same(pim, by_hand(h), 1e-13);
}

TEST(ImuInterval, EndOfDataHoldsTheLastSampleAndCountsIt) {
  const auto s = regular(30);  // the last sample at 145 ms
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 20 * kPeriod, 29 * kPeriod + 3 * kMs);
  EXPECT_TRUE(r.ok()) << r.describe();  // not an issue, counted
  EXPECT_EQ(r.end_holds, 1);
  EXPECT_EQ(r.used, 10);
  std::vector<Piece> h;
  for (int k = 20; k < 29; ++k) h.push_back(between(s[k], s[k + 1]));
  h.push_back({s[29].gyro, s[29].accel, 0.003});
  expect_same(pim, by_hand(h));
  // With the sample after the end present, nothing is held.
  Preintegration all{ImuParams{}};
  const auto more = regular(31);
  const IntegrationReport r2 = integrate_interval(all, more, 20 * kPeriod, 29 * kPeriod + 3 * kMs);
  EXPECT_EQ(r2.end_holds, 0);
  EXPECT_EQ(r2.used, 11);
  // A sample exactly at the end needs nothing after it.
  Preintegration exact{ImuParams{}};
  const IntegrationReport r3 = integrate_interval(exact, s, 20 * kPeriod, 29 * kPeriod);
  EXPECT_EQ(r3.end_holds, 0);
  EXPECT_EQ(exact.steps(), 9);
}

TEST(ImuInterval, SegmentsAreWhatIsIntegrated) {
  const auto s = regular(40);
  std::vector<IntervalSegment> g;
  const IntegrationReport r =
      interval_segments(ImuParams{}, s, 3 * kPeriod + 1 * kMs, 30 * kPeriod + 2 * kMs, g);
  Preintegration pim{ImuParams{}}, ref{ImuParams{}};
  const IntegrationReport ri =
      integrate_interval(pim, s, 3 * kPeriod + 1 * kMs, 30 * kPeriod + 2 * kMs);
  EXPECT_EQ(r.used, ri.used);
  ASSERT_EQ(g.size(), 28u);
  EXPECT_EQ(g.front().from_ns, 3 * kPeriod + 1 * kMs);
  EXPECT_EQ(g.back().to_ns, 30 * kPeriod + 2 * kMs);
  for (std::size_t k = 0; k < g.size(); ++k) {
    if (k > 0) {
      EXPECT_EQ(g[k].from_ns, g[k - 1].to_ns);
      EXPECT_EQ(g[k].gyro_from, g[k - 1].gyro_to) << "piece " << k;
    }
    ref.integrate(0.5 * (g[k].gyro_from + g[k].gyro_to), 0.5 * (g[k].accel_from + g[k].accel_to),
                  (g[k].to_ns - g[k].from_ns) * 1e-9);
  }
  EXPECT_EQ(g[5].gyro_from, s[8].gyro);  // a sample's stamp: its own rates exactly
  // The same arithmetic: bit-identical.
  EXPECT_EQ(pim.delta_R(), ref.delta_R());
  EXPECT_EQ(pim.delta_v(), ref.delta_v());
  EXPECT_EQ(pim.delta_p(), ref.delta_p());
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
  s.erase(s.begin() + 30, s.begin() + 40);  // 50 ms without data: 55 ms between samples 29 and 40
  Preintegration pim{ImuParams{}};
  const IntegrationReport r = integrate_interval(pim, s, 10 * kPeriod, 60 * kPeriod);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.issues, kImuGap);
  EXPECT_NEAR(r.largest_hold, 0.055, 1e-12);
  EXPECT_NE(r.describe().find("IMU gap"), std::string::npos) << r.describe();
  EXPECT_NEAR(pim.delta_t(), 0.25, 1e-12);  // the whole interval is still covered
  EXPECT_EQ(r.used, 41);
}

TEST(ImuInterval, LeadingAndTrailingGaps) {
  const auto s = regular(20, 100 * kMs);  // data from 100 ms to 195 ms
  Preintegration pim{ImuParams{}};
  IntegrationReport r =
      integrate_interval(pim, s, 50 * kMs, 150 * kMs);  // starts 50 ms before the data
  EXPECT_EQ(r.issues, kImuGap) << r.describe();
  EXPECT_NEAR(r.largest_hold, 0.05, 1e-12);  // the first sample held back 50 ms
  EXPECT_NEAR(pim.delta_t(), 0.1, 1e-12);
  EXPECT_EQ(r.end_holds, 0);
  pim.reset(Vec3::Zero(), Vec3::Zero());
  r = integrate_interval(pim, s, 150 * kMs, 300 * kMs);  // runs 105 ms past the data
  EXPECT_EQ(r.issues, kImuGap) << r.describe();
  EXPECT_NEAR(r.largest_hold, 0.105, 1e-12);  // the last one held 105 ms
  EXPECT_NEAR(pim.delta_t(), 0.15, 1e-12);
  EXPECT_EQ(r.end_holds, 1);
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
  EXPECT_EQ(r.used, 26);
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
