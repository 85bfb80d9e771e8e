// The IFE preintegration top's RTL (rtl_gen's Verilog of
// navion_ife_preintegrate_top, Verilated) against the same top compiled
// natively, on the same single-precision samples: every double of the
// preintegrated measurement (bias point, dR, dv, dp, dt_sum, the five bias
// Jacobians, the 9x9 and 15x15 covariances) compared by bit pattern, the
// step count and every report field exact. Cases: random rates and
// accelerations with timestamp jitter and the interval bounds between
// samples (15x15 covariance on); zero rate and zero acceleration at a zero
// bias point (9x9 only); bad samples (non-finite, duplicate, out of order)
// and a gap. Output structs are pre-filled with different byte patterns on
// the two sides, so a field either side leaves unwritten is a mismatch.
// Clock cycles per integration step are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "ife_preintegrate_rtl.h"
#include "navion/ife/ife_tops.h"

using namespace navion::tops;

namespace {

struct Samples {
  std::vector<std::int64_t> t = std::vector<std::int64_t>(kIfeMaxSamples, 0);
  std::vector<float> g = std::vector<float>(3 * kIfeMaxSamples, 0.0f);
  std::vector<float> a = std::vector<float>(3 * kIfeMaxSamples, 0.0f);
  int n = 0;
};

// n samples at 200 Hz from t0 (ns) with +-0.3 ms jitter, random rates
// (|w| < 2 rad/s) and accelerations (gravity plus up to 3 m/s^2).
Samples random_samples(int n, std::uint32_t seed, std::int64_t t0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-3e5, 3e5), w(-2.0, 2.0), f(-3.0, 3.0);
  Samples s;
  s.n = n;
  for (int k = 0; k < n; ++k) {
    s.t[k] = t0 + static_cast<std::int64_t>(k) * 5000000 +
             static_cast<std::int64_t>(std::llround(jitter(rng)));
    for (int c = 0; c < 3; ++c) {
      s.g[3 * k + c] = static_cast<float>(w(rng));
      s.a[3 * k + c] = static_cast<float>(f(rng) + (c == 2 ? 9.81 : 0.0));
    }
  }
  return s;
}

ife_params params(bool bias_walk) {
  return {1.6968e-4, 1.9393e-5, 2.0e-3, 3.0e-3, 9.81, 20000000, bias_walk ? 1 : 0};
}

struct Outcome {
  ife_preint out;
  ife_report rep;
  std::uint64_t cycles = 0;
};

Outcome run(bool use_rtl, const ife_params& p, const double bg[3], const double ba[3],
            const Samples& s, std::int64_t t_begin, std::int64_t t_end) {
  Outcome r;
  std::memset(&r.out, use_rtl ? 0x5a : 0xa5, sizeof r.out);
  std::memset(&r.rep, use_rtl ? 0x5a : 0xa5, sizeof r.rep);
  if (use_rtl) {
    rtl::navion_ife_preintegrate_top(&p, bg, ba, s.t.data(), s.g.data(), s.a.data(), s.n, t_begin,
                                     t_end, &r.out, &r.rep);
    r.cycles = rtl::navion_ife_preintegrate_top_cycles();
  } else {
    navion_ife_preintegrate_top(&p, bg, ba, s.t.data(), s.g.data(), s.a.data(), s.n, t_begin, t_end,
                                &r.out, &r.rep);
  }
  return r;
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Number of doubles whose bit patterns differ in one output array; the
// first few are printed.
int compare(const char* name, const double* c, const double* r, int n) {
  int bad = 0;
  for (int k = 0; k < n; ++k) {
    if (bits(c[k]) == bits(r[k])) continue;
    if (++bad <= 4) {
      std::printf("  %s[%d]: csim %.17g (0x%016llx) rtl %.17g (0x%016llx)\n", name, k, c[k],
                  static_cast<unsigned long long>(bits(c[k])), r[k],
                  static_cast<unsigned long long>(bits(r[k])));
    }
  }
  return bad;
}

// Runs both sides and checks every output field; returns the RTL run.
Outcome check(const char* label, const ife_params& p, const double bg[3], const double ba[3],
              const Samples& s, std::int64_t t_begin, std::int64_t t_end) {
  const Outcome c = run(false, p, bg, ba, s, t_begin, t_end);
  const Outcome r = run(true, p, bg, ba, s, t_begin, t_end);
  int bad = 0;
  bad += compare("bg", c.out.bg, r.out.bg, 3);
  bad += compare("ba", c.out.ba, r.out.ba, 3);
  bad += compare("dR", c.out.dR, r.out.dR, 9);
  bad += compare("dv", c.out.dv, r.out.dv, 3);
  bad += compare("dp", c.out.dp, r.out.dp, 3);
  bad += compare("dt_sum", &c.out.dt_sum, &r.out.dt_sum, 1);
  bad += compare("dR_dbg", c.out.dR_dbg, r.out.dR_dbg, 9);
  bad += compare("dv_dbg", c.out.dv_dbg, r.out.dv_dbg, 9);
  bad += compare("dv_dba", c.out.dv_dba, r.out.dv_dba, 9);
  bad += compare("dp_dbg", c.out.dp_dbg, r.out.dp_dbg, 9);
  bad += compare("dp_dba", c.out.dp_dba, r.out.dp_dba, 9);
  bad += compare("cov9", c.out.cov9, r.out.cov9, 81);
  bad += compare("cov15", c.out.cov15, r.out.cov15, 225);
  EXPECT_EQ(bad, 0) << label << ": " << bad << " of 370 output doubles differ in bit pattern";
  EXPECT_EQ(c.out.steps, r.out.steps) << label;
  EXPECT_EQ(c.rep.issues, r.rep.issues) << label;
  EXPECT_EQ(c.rep.used, r.rep.used) << label;
  EXPECT_EQ(c.rep.out_of_order, r.rep.out_of_order) << label;
  EXPECT_EQ(c.rep.duplicates, r.rep.duplicates) << label;
  EXPECT_EQ(c.rep.non_finite, r.rep.non_finite) << label;
  EXPECT_EQ(c.rep.largest_hold_ns, r.rep.largest_hold_ns) << label;
  EXPECT_EQ(c.rep.end_holds, r.rep.end_holds) << label;
  const int steps = r.out.steps > 0 ? r.out.steps : 1;
  std::printf("%s: %d samples, %d steps, %llu cycles, %.0f cycles per step (%.1f us at 10 ns)\n",
              label, s.n, r.out.steps, static_cast<unsigned long long>(r.cycles),
              static_cast<double>(r.cycles) / steps, static_cast<double>(r.cycles) / steps * 1e-2);
  return r;
}

TEST(CosimIfePreintegration, RandomSamplesBitExact) {
  const double bg[3] = {0.011, -0.007, 0.004}, ba[3] = {-0.05, 0.08, 0.12};
  const std::int64_t t0 = 1000000000;
  const Samples s = random_samples(8, 41, t0);
  // Bounds between samples: the first and last steps are split.
  const Outcome r = check("random, 15x15", params(true), bg, ba, s, t0 + 2100000, t0 + 37700000);
  EXPECT_GT(r.out.steps, 5);
  EXPECT_NE(bits(r.out.cov15[9 * 15 + 9]), 0u) << "bias-walk block not propagated";
}

TEST(CosimIfePreintegration, ZeroRateZeroAccelBitExact) {
  const double zero[3] = {0.0, 0.0, 0.0};
  Samples s;
  s.n = 6;
  for (int k = 0; k < s.n; ++k) s.t[k] = 2000000000 + static_cast<std::int64_t>(k) * 5000000;
  const Outcome r =
      check("zero rate/accel, 9x9", params(false), zero, zero, s, 2000000000, 2025000000);
  // Exp(0) = I exactly; dv and dp stay zero.
  for (int k = 0; k < 9; ++k) EXPECT_EQ(r.out.dR[k], k % 4 == 0 ? 1.0 : 0.0) << "dR[" << k << "]";
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(r.out.dv[k], 0.0) << "dv[" << k << "]";
    EXPECT_EQ(r.out.dp[k], 0.0) << "dp[" << k << "]";
  }
}

TEST(CosimIfePreintegration, BadSamplesAndGapBitExact) {
  const double bg[3] = {0.0, 0.02, -0.01}, ba[3] = {0.1, 0.0, -0.1};
  const std::int64_t t0 = 3000000000;
  Samples s = random_samples(8, 7, t0);
  s.g[3 * 2 + 1] = std::numeric_limits<float>::quiet_NaN();  // non-finite
  s.a[3 * 4 + 0] = std::numeric_limits<float>::infinity();   // non-finite
  s.t[5] = s.t[3];                                           // duplicate of an accepted time
  s.t[6] = s.t[3] - 1000;                                    // out of order
  for (int k = 7; k < s.n; ++k) s.t[k] += 30000000;          // a 30 ms gap (max 20 ms)
  const Outcome r =
      check("bad samples + gap, 15x15", params(true), bg, ba, s, t0, s.t[s.n - 1] + 2000000);
  EXPECT_NE(r.rep.issues & navion::kernels::ife::kImuNonFinite, 0u);
  EXPECT_NE(r.rep.issues & navion::kernels::ife::kImuGap, 0u);
  EXPECT_EQ(r.rep.non_finite, 2);
}

}  // namespace
