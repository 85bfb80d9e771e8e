// The IFE top in C simulation against golden's Preintegration and
// integrate_interval on the same single-precision samples (converted to
// double on both sides): a 0.2 s keyframe interval and a 1 s one at 200 Hz
// with timestamp jitter, bias points away from zero, the interval bounds
// between samples; a sequence with every kind of bad sample; the end of the
// data (the last sample held).
// Error measure, per output array: max |kernel - golden| / max |golden|
// (max norm of the difference relative to the max norm of the golden
// array); tolerance 1e-9 on every array (dR, dv, dp, the five bias
// Jacobians, the 9x9 and 15x15 covariances), flags and counts exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "navion/ife/ife_tops.h"
#include "navion/golden/ife/preintegration.h"

namespace gi = navion::golden::ife;
using namespace navion::tops;

namespace {

struct Samples {
  std::vector<std::int64_t> t;
  std::vector<float> g, a;
};

Samples make_samples(int n, std::uint32_t seed, double t0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-3e5, 3e5);
  Samples s;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + k * 0.005;
    s.t.push_back(static_cast<std::int64_t>(std::llround(t * 1e9 + jitter(rng))));
    const double w[3] = {0.6 * std::sin(1.3 * t), -0.4 * std::cos(0.7 * t + 0.2),
                         0.9 * std::sin(0.5 * t + 1.0)};
    const double f[3] = {1.2 * std::sin(2.1 * t), 0.8 * std::cos(1.7 * t),
                         9.81 + 0.5 * std::sin(t)};
    for (int c = 0; c < 3; ++c) {
      s.g.push_back(static_cast<float>(w[c]));
      s.a.push_back(static_cast<float>(f[c]));
    }
  }
  return s;
}

std::vector<navion::ImuSample> to_golden(const Samples& s) {
  std::vector<navion::ImuSample> out;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    navion::ImuSample x;
    x.t_ns = s.t[k];
    x.gyro = Eigen::Vector3d(s.g[3 * k], s.g[3 * k + 1], s.g[3 * k + 2]);
    x.accel = Eigen::Vector3d(s.a[3 * k], s.a[3 * k + 1], s.a[3 * k + 2]);
    out.push_back(x);
  }
  return out;
}

ife_params kernel_params(const gi::ImuParams& p) {
  return {p.gyro_noise_density,
          p.gyro_random_walk,
          p.accel_noise_density,
          p.accel_random_walk,
          p.gravity,
          static_cast<std::int64_t>(std::llround(p.max_gap * 1e9)),
          p.bias_random_walk ? 1 : 0};
}

template <class M>
double rel(const double* k, const M& g) {
  double d = 0, s = 0;
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      d = std::max(d, std::abs(k[r * g.cols() + c] - g(r, c)));
      s = std::max(s, std::abs(g(r, c)));
    }
  return s > 0 ? d / s : d;
}

struct KRun {
  ife_preint out;
  ife_report rep;
};

KRun run_kernel(const gi::ImuParams& p, const Samples& s, const Eigen::Vector3d& bg,
                const Eigen::Vector3d& ba, std::int64_t t0, std::int64_t t1) {
  std::vector<std::int64_t> t(kIfeMaxSamples, 0);
  std::vector<float> g(3 * kIfeMaxSamples, 0.f), a(3 * kIfeMaxSamples, 0.f);
  std::copy(s.t.begin(), s.t.end(), t.begin());
  std::copy(s.g.begin(), s.g.end(), g.begin());
  std::copy(s.a.begin(), s.a.end(), a.begin());
  const ife_params kp = kernel_params(p);
  const double kbg[3] = {bg.x(), bg.y(), bg.z()}, kba[3] = {ba.x(), ba.y(), ba.z()};
  KRun r;
  navion_ife_preintegrate_top(&kp, kbg, kba, t.data(), g.data(), a.data(),
                              static_cast<int>(s.t.size()), t0, t1, &r.out, &r.rep);
  return r;
}

void compare(const gi::ImuParams& p, const Samples& s, std::int64_t t0, std::int64_t t1,
             const char* what) {
  const Eigen::Vector3d bg(0.01, -0.02, 0.005), ba(0.1, 0.05, -0.2);
  gi::Preintegration pim(p, bg, ba);
  const std::vector<navion::ImuSample> gs = to_golden(s);
  const gi::IntegrationReport grep = gi::integrate_interval(pim, gs, t0, t1);
  const KRun k = run_kernel(p, s, bg, ba, t0, t1);
  EXPECT_EQ(k.rep.issues, grep.issues) << what << ": golden says " << grep.describe();
  EXPECT_EQ(k.rep.used, grep.used) << what;
  EXPECT_EQ(k.rep.end_holds, grep.end_holds) << what;
  EXPECT_EQ(k.out.steps, pim.steps()) << what;
  EXPECT_NEAR(k.rep.largest_hold_ns * 1e-9, grep.largest_hold, 1e-15) << what;
  const auto row = [](const Eigen::MatrixXd& m) { return m; };
  const struct {
    const char* name;
    const double* k;
    Eigen::MatrixXd g;
  } outs[] = {
      {"dR", k.out.dR, row(pim.delta_R())},
      {"dv", k.out.dv, row(pim.delta_v().transpose())},
      {"dp", k.out.dp, row(pim.delta_p().transpose())},
      {"dR/dbg", k.out.dR_dbg, row(pim.dR_dbg())},
      {"dv/dbg", k.out.dv_dbg, row(pim.dv_dbg())},
      {"dv/dba", k.out.dv_dba, row(pim.dv_dba())},
      {"dp/dbg", k.out.dp_dbg, row(pim.dp_dbg())},
      {"dp/dba", k.out.dp_dba, row(pim.dp_dba())},
      {"cov9", k.out.cov9, row(pim.covariance())},
      {"cov15", k.out.cov15, row(pim.covariance15())},
  };
  std::string line;
  for (const auto& o : outs) {
    const double e = rel(o.k, o.g);
    char buf[64];
    std::snprintf(buf, sizeof buf, " %s %.1e", o.name, e);
    line += buf;
    EXPECT_LE(e, 1e-9) << what << ": " << o.name;
  }
  EXPECT_NEAR(k.out.dt_sum, pim.delta_t(), 1e-15) << what;
  std::printf("%s (%d steps), relative error:%s\n", what, pim.steps(), line.c_str());
}

TEST(IfePreintegration, KeyframeIntervalMatchesGolden) {
  const gi::ImuParams p;
  const Samples s = make_samples(48, 1, 1.0);
  compare(p, s, s.t[2] + 1234567, s.t[2] + 200000000, "0.2 s interval");
}

TEST(IfePreintegration, OneSecondMatchesGolden) {
  const gi::ImuParams p;
  const Samples s = make_samples(210, 2, 3.0);
  compare(p, s, s.t[0] - 2000000, s.t[0] + 1000000000,
          "1 s interval, start before the first sample");
}

TEST(IfePreintegration, WithoutBiasRandomWalk) {
  gi::ImuParams p;
  p.bias_random_walk = false;
  const Samples s = make_samples(48, 3, 0.5);
  compare(p, s, s.t[1], s.t[41], "0.2 s, 9x9 only");
}

TEST(IfePreintegration, EndOfDataMatchesGolden) {
  const gi::ImuParams p;
  const Samples s = make_samples(48, 5, 1.5);
  // No sample after the end: the last one held to it (golden counts it).
  compare(p, s, s.t[6] + 777777, s.t[47] + 3000000, "end of data");
  // A single sample inside the interval: held back to the start and on to the end.
  const Samples one = make_samples(1, 6, 2.0);
  compare(p, one, one.t[0] - 4000000, one.t[0] + 1000000, "one sample");
  gi::Preintegration pim(p);
  const gi::IntegrationReport r =
      gi::integrate_interval(pim, to_golden(s), s.t[6] + 777777, s.t[47] + 3000000);
  EXPECT_EQ(r.end_holds, 1);
}

TEST(IfePreintegration, BadSamplesFlaggedAsGolden) {
  const gi::ImuParams p;
  Samples s = make_samples(60, 4, 2.0);
  const float nan = std::numeric_limits<float>::quiet_NaN(),
              inf = std::numeric_limits<float>::infinity();
  s.g[3 * 10 + 1] = nan;  // non-finite
  s.a[3 * 20 + 2] = inf;
  s.t[15] = s.t[14];                                 // duplicate
  s.t[30] = s.t[28] - 5;                             // out of order
  for (int k = 40; k < 60; ++k) s.t[k] += 30000000;  // a 30 ms gap
  compare(p, s, s.t[3], s.t[55], "bad samples");
  const KRun k =
      run_kernel(p, s, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), s.t[3], s.t[55]);
  const unsigned all = gi::kImuGap | gi::kImuOutOfOrder | gi::kImuDuplicate | gi::kImuNonFinite;
  EXPECT_EQ(k.rep.issues, all);
  EXPECT_EQ(k.rep.non_finite, 2);
  EXPECT_EQ(k.rep.duplicates, 1);
  EXPECT_EQ(k.rep.out_of_order, 1);
  // No sample before the end, and an empty interval.
  const KRun none =
      run_kernel(p, s, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), s.t[0] - 100, s.t[0] - 10);
  EXPECT_EQ(none.rep.issues, static_cast<unsigned>(gi::kImuNoSamples));
  const KRun bad =
      run_kernel(p, s, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), s.t[5], s.t[5]);
  EXPECT_EQ(bad.rep.issues, static_cast<unsigned>(gi::kImuBadInterval));
  EXPECT_EQ(bad.out.steps, 0);
}

}  // namespace
