// The IFE kernel's covariance propagation and its rotation-only step, bit for
// bit against references written the direct way:
//   - propagate_covariance<D> (term by term over whole block rows and
//     columns, for the pipelined loops) against one sum per entry, 0 + the
//     nonzero blocks' terms in block order, noise on the lower triangle,
//     mirrored: every output double identical (D = 9 and 15, random A blocks
//     in preint_step's pattern, P with negative zeros and mixed magnitudes);
//   - preintegrate_interval with full = false against the full integration of
//     the same samples: dR, dt_sum, steps and the report identical, the rest
//     of the state as the reset left it.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "navion/ife/ife_preintegrate.h"

namespace ife = navion::kernels::ife;
namespace so3k = navion::kernels::so3k;
using M3 = so3k::m3<double>;

namespace {

struct StepMatrices {
  M3 A[5][5];
  bool nz[5][5];
  M3 JrJrT, dRdRT;
  double qg, qa, qbg, qba, dt;
};

StepMatrices random_step(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StepMatrices m;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      m.nz[i][j] = i == j;
      for (int k = 0; k < 9; ++k) m.A[i][j].a[k] = k % 4 == 0 ? 1.0 : 0.0;
    }
  // preint_step's nonzero blocks besides the identity diagonal.
  const int off[][2] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {0, 3}, {1, 4}, {2, 4}};
  for (const auto& b : off) {
    m.nz[b[0]][b[1]] = true;
    for (int k = 0; k < 9; ++k) m.A[b[0]][b[1]].a[k] = u(rng) * (k == 4 ? 1e-3 : 1.0);
  }
  for (int k = 0; k < 9; ++k) m.JrJrT.a[k] = u(rng), m.dRdRT.a[k] = u(rng);
  m.qg = 1e-4 * (1.5 + u(rng)), m.qa = 1e-3 * (1.5 + u(rng));
  m.qbg = 1e-9 * (1.5 + u(rng)), m.qba = 1e-7 * (1.5 + u(rng));
  m.dt = 0.005 * (1.0 + 0.1 * u(rng));
  return m;
}

// One sum per entry, in block order: the definition the kernel keeps.
template <int D>
void reference(double* P, const StepMatrices& m) {
  constexpr int NB = D / 3;
  std::vector<double> AP(D * D);
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) {
      double s = 0.0;
      for (int bk = 0; bk < NB; ++bk) {
        if (!m.nz[r / 3][bk]) continue;
        for (int kk = 0; kk < 3; ++kk) s = s + m.A[r / 3][bk](r % 3, kk) * P[(3 * bk + kk) * D + c];
      }
      AP[r * D + c] = s;
    }
  for (int r = 0; r < D; ++r)
    for (int c = 0; c <= r; ++c) {
      double s = 0.0;
      for (int bk = 0; bk < NB; ++bk) {
        if (!m.nz[c / 3][bk]) continue;
        for (int kk = 0; kk < 3; ++kk) s = s + AP[r * D + 3 * bk + kk] * m.A[c / 3][bk](c % 3, kk);
      }
      P[r * D + c] = s;
    }
  const double dt2 = m.dt * m.dt;
  const double gq = m.qg * dt2, a11 = m.qa * dt2, a12 = 0.5 * m.qa * dt2 * m.dt,
               a22 = 0.25 * m.qa * dt2 * dt2;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c <= r; ++c) {
      P[r * D + c] = P[r * D + c] + gq * m.JrJrT(r, c);
      P[(3 + r) * D + 3 + c] = P[(3 + r) * D + 3 + c] + a11 * m.dRdRT(r, c);
      P[(6 + r) * D + 6 + c] = P[(6 + r) * D + 6 + c] + a22 * m.dRdRT(r, c);
    }
    for (int c = 0; c < 3; ++c)
      P[(6 + r) * D + 3 + c] = P[(6 + r) * D + 3 + c] + a12 * m.dRdRT(r, c);
  }
  if (D == 15)
    for (int k = 0; k < 3; ++k) {
      P[(9 + k) * D + 9 + k] = P[(9 + k) * D + 9 + k] + m.qbg;
      P[(12 + k) * D + 12 + k] = P[(12 + k) * D + 12 + k] + m.qba;
    }
  for (int r = 0; r < D; ++r)
    for (int c = r + 1; c < D; ++c) P[r * D + c] = P[c * D + r];
}

template <int D>
void check_propagation(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> scale(-12, 2);
  const StepMatrices m = random_step(rng);
  std::vector<double> P(D * D);
  for (int r = 0; r < D; ++r)
    for (int c = 0; c <= r; ++c) {
      // Mixed magnitudes, some exact and negative zeros (0 + -0 is +0).
      double v = u(rng) * std::ldexp(1.0, scale(rng));
      if ((r + 2 * c + static_cast<int>(seed)) % 7 == 0) v = -0.0;
      if ((r * c + static_cast<int>(seed)) % 11 == 3) v = 0.0;
      P[r * D + c] = P[c * D + r] = v;
    }
  std::vector<double> want = P, got = P;
  reference<D>(want.data(), m);
  ife::propagate_covariance<double, D>(got.data(), m.A, m.nz, m.JrJrT, m.dRdRT, m.qg, m.qa, m.qbg,
                                       m.qba, m.dt);
  int differ = 0, first = -1;
  for (int i = 0; i < D * D; ++i)
    if (std::memcmp(&want[i], &got[i], sizeof(double)) != 0) {
      if (first < 0) first = i;
      ++differ;
    }
  EXPECT_EQ(differ, 0) << "D " << D << " seed " << seed << ": first differing entry (" << first / D
                       << ", " << first % D << "): " << (first >= 0 ? want[first] : 0.0)
                       << " expected, " << (first >= 0 ? got[first] : 0.0) << " computed";
}

}  // namespace

TEST(IfeCovariance, PropagationEqualsOneSumPerEntry9) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) check_propagation<9>(seed);
}

TEST(IfeCovariance, PropagationEqualsOneSumPerEntry15) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) check_propagation<15>(seed);
}

TEST(IfeCovariance, RotationOnlyIntervalKeepsTheRotationsBits) {
  constexpr int kMax = 64;
  std::vector<std::int64_t> t(kMax, 0);
  std::vector<float> g(3 * kMax, 0.f), a(3 * kMax, 0.f);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-3e5, 3e5);
  const int n = 14;
  for (int k = 0; k < n; ++k) {
    const double s = 1.0 + k * 0.005;
    t[k] = static_cast<std::int64_t>(s * 1e9 + jitter(rng));
    g[3 * k] = static_cast<float>(0.8 * std::sin(3.0 * s));
    g[3 * k + 1] = static_cast<float>(-0.5 * std::cos(2.0 * s));
    g[3 * k + 2] = static_cast<float>(1.1 * std::sin(s + 0.3));
    for (int c = 0; c < 3; ++c) a[3 * k + c] = static_cast<float>(c == 2 ? 9.8 : 0.3 * c);
  }
  t[7] = t[6];  // a duplicate: flagged the same way in both modes
  const ife::imu_params prm{1.7e-4, 2e-5, 2e-3, 3e-3, 9.81, 20'000'000, 1};
  const double bg[3] = {0.01, -0.02, 0.005}, ba[3] = {0.1, 0.05, -0.2};
  const std::int64_t t0 = t[1] + 1'234'567, t1 = t[n - 2] - 765'432;
  ife::preint<double> full, rot;
  ife::preint_reset(full, bg, ba);
  ife::preint_reset(rot, bg, ba);
  ife::preint<double> reset = rot;
  const ife::interval_report rf =
      ife::preintegrate_interval<double, kMax>(full, prm, t.data(), g.data(), a.data(), n, t0, t1);
  const ife::interval_report rr = ife::preintegrate_interval<double, kMax>(
      rot, prm, t.data(), g.data(), a.data(), n, t0, t1, false);
  EXPECT_GT(full.steps, 8);
  EXPECT_EQ(std::memcmp(full.dR, rot.dR, sizeof full.dR), 0)
      << "dR(0,1): full " << full.dR[1] << ", rotation only " << rot.dR[1];
  EXPECT_EQ(std::memcmp(&full.dt_sum, &rot.dt_sum, sizeof(double)), 0);
  EXPECT_EQ(full.steps, rot.steps);
  EXPECT_EQ(rf.issues, rr.issues);
  EXPECT_EQ(rf.used, rr.used);
  EXPECT_EQ(rf.duplicates, rr.duplicates);
  EXPECT_EQ(rf.duplicates, 1);
  EXPECT_EQ(rf.largest_hold_ns, rr.largest_hold_ns);
  EXPECT_EQ(rf.end_holds, rr.end_holds);
  // What the rotation-only mode leaves alone.
  EXPECT_EQ(std::memcmp(rot.dv, reset.dv, sizeof rot.dv), 0);
  EXPECT_EQ(std::memcmp(rot.dp, reset.dp, sizeof rot.dp), 0);
  EXPECT_EQ(std::memcmp(rot.dR_dbg, reset.dR_dbg, sizeof rot.dR_dbg), 0);
  EXPECT_EQ(std::memcmp(rot.cov9, reset.cov9, sizeof rot.cov9), 0);
  EXPECT_EQ(std::memcmp(rot.cov15, reset.cov15, sizeof rot.cov15), 0);
  EXPECT_NE(full.cov9[0], 0.0);
}
