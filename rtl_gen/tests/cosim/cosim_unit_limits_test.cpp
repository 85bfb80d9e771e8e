// Binary64 unit limits (--fp64-units add=1,mul=2,div=1,sqrt=1): fp_limit
// (one block of independent work) and pipe_fp_limit (a pipelined loop),
// each built without limits and as <k>_lim with them. Both builds are
// bit-exact against the native function; the limited Verilog instantiates
// at most the limit of each class (instances counted in the .v), takes more
// cycles, and the loop's II comes from the limit (the report).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fp_limit.h"
#include "fp_limit_lim_rtl.h"
#include "fp_limit_rtl.h"
#include "loop_stats.h"
#include "pipe_fp_div.h"
#include "pipe_fp_div_cp_rtl.h"
#include "pipe_fp_div_lim_rtl.h"
#include "pipe_fp_div_rtl.h"
#include "pipe_fp_limit.h"
#include "pipe_fp_limit_lim_rtl.h"
#include "pipe_fp_limit_rtl.h"

namespace {

using rtlgen_test::loop;
using rtlgen_test::stats;

uint64_t bits(double x) {
  uint64_t u;
  std::memcpy(&u, &x, 8);
  return u;
}

// Library instances of one fp64 class in a kernel's Verilog (shared units
// fu_<kind>_<k>).
size_t instances(const char* statsPath, const std::string& kind) {
  std::string v = statsPath;
  v.replace(v.rfind(".qor.json"), std::string::npos, ".v");
  std::ifstream in(v);
  EXPECT_TRUE(in) << "cannot read " << v;
  size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find_first_not_of(' ');
    if (at != std::string::npos && line.compare(at, kind.size() + 1, kind + " ") == 0) ++n;
  }
  return n;
}

TEST(UnitLimitsCosim, BlockBitExactWithinTheLimits) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-4.0, 4.0);
  uint64_t freeCycles = 0, limCycles = 0;
  for (int t = 0; t < 200; ++t) {
    double x[8], want[5], got[5], lim[5];
    for (double& v : x) v = d(rng);
    if (t == 0) x[1] = 0.0;                        // a quotient by zero
    if (t == 1) x[4] = std::nan(""), x[3] = -0.0;  // NaN through the root, -0 divisor
    fp_limit(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], want);
    rtl::fp_limit(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], got);
    freeCycles = rtl::fp_limit_cycles();
    rtl::fp_limit_lim(x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], lim);
    limCycles = rtl::fp_limit_lim_cycles();
    for (int k = 0; k < 5; ++k) {
      ASSERT_EQ(bits(got[k]), bits(want[k]))
          << "trial " << t << " y[" << k << "]: rtl " << got[k] << ", host " << want[k];
      ASSERT_EQ(bits(lim[k]), bits(want[k]))
          << "trial " << t << " y[" << k << "]: limited rtl " << lim[k] << ", host " << want[k];
    }
  }
  EXPECT_LE(instances(FP_LIMIT_LIM_STATS, "fp64_mul"), 2u);
  EXPECT_LE(instances(FP_LIMIT_LIM_STATS, "fp64_add"), 1u);
  EXPECT_LE(instances(FP_LIMIT_LIM_STATS, "fp64_div"), 1u);
  EXPECT_GT(instances(FP_LIMIT_STATS, "fp64_mul"), 2u);
  EXPECT_GT(limCycles, freeCycles);
  std::printf(
      "fp_limit: %zu mul, %zu add, %zu div units, %llu cycles; limited: %zu, %zu, %zu, %llu "
      "cycles\n",
      instances(FP_LIMIT_STATS, "fp64_mul"), instances(FP_LIMIT_STATS, "fp64_add"),
      instances(FP_LIMIT_STATS, "fp64_div"), static_cast<unsigned long long>(freeCycles),
      instances(FP_LIMIT_LIM_STATS, "fp64_mul"), instances(FP_LIMIT_LIM_STATS, "fp64_add"),
      instances(FP_LIMIT_LIM_STATS, "fp64_div"), static_cast<unsigned long long>(limCycles));
}

TEST(UnitLimitsCosim, PipelinedLoopBitExactAtTheLimitedII) {
  const auto sf = stats(PIPE_FP_LIMIT_STATS), sl = stats(PIPE_FP_LIMIT_LIM_STATS);
  const auto ff = loop(sf, "limit_loop"), fl = loop(sl, "limit_loop");
  ASSERT_TRUE(ff.found && fl.found);
  ASSERT_TRUE(ff.pipelined && fl.pipelined) << fl.reason;
  EXPECT_EQ(ff.ii, 1);
  // Four sums or differences per iteration (2 u may become u + u) on one
  // adder, three products on two multipliers: II = the adds' count.
  EXPECT_GE(fl.ii, 3) << fl.reason;
  EXPECT_NE(fl.reason.find("unit limit"), std::string::npos) << fl.reason;
  EXPECT_LE(instances(PIPE_FP_LIMIT_LIM_STATS, "fp64_add"), 1u);
  EXPECT_LE(instances(PIPE_FP_LIMIT_LIM_STATS, "fp64_mul"), 2u);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-1e3, 1e3);
  for (int n : {0, 1, 7, 64}) {
    std::vector<double> a(size_t(n) + 1), b(size_t(n) + 1), want(size_t(n) + 1), got(size_t(n) + 1),
        lim(size_t(n) + 1);
    for (int i = 0; i < n; ++i) a[size_t(i)] = d(rng), b[size_t(i)] = d(rng);
    pipe_fp_limit(a.data(), b.data(), want.data(), n);
    rtl::pipe_fp_limit(a.data(), b.data(), got.data(), n);
    const uint64_t cf = rtl::pipe_fp_limit_cycles();
    rtl::pipe_fp_limit_lim(a.data(), b.data(), lim.data(), n);
    const uint64_t cl = rtl::pipe_fp_limit_lim_cycles();
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(bits(got[size_t(i)]), bits(want[size_t(i)])) << "n=" << n << " i=" << i;
      ASSERT_EQ(bits(lim[size_t(i)]), bits(want[size_t(i)])) << "limited, n=" << n << " i=" << i;
    }
    if (n == 64) {
      EXPECT_GE(cl, cf + uint64_t(n) * uint64_t(fl.ii - 1) - uint64_t(fl.depth))
          << cl << " against " << cf;
      std::printf("pipe_fp_limit n=64: II %d, %llu cycles; limited II %d, %llu cycles\n", ff.ii,
                  static_cast<unsigned long long>(cf), fl.ii, static_cast<unsigned long long>(cl));
    }
  }
}

// A divider and a square root in a pipelined loop: each iteration starts
// its own units at its offset; the II is the root's latency.
TEST(UnitLimitsCosim, IterativeUnitsInAPipelinedLoop) {
  for (const char* path : {PIPE_FP_DIV_STATS, PIPE_FP_DIV_LIM_STATS}) {
    const auto f = loop(stats(path), "div_loop");
    ASSERT_TRUE(f.found && f.pipelined) << path << ": " << f.reason;
    EXPECT_EQ(f.ii, 30) << path << ": " << f.reason;
    EXPECT_NE(f.reason.find("is busy for 30 cycles"), std::string::npos) << f.reason;
  }
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> d(-1e3, 1e3);
  for (int n : {1, 2, 9}) {
    const size_t m = static_cast<size_t>(n);
    std::vector<double> a(m), b(m), want(m), got(m), lim(m);
    for (int i = 0; i < n; ++i) a[size_t(i)] = d(rng), b[size_t(i)] = d(rng);
    if (n == 9) b[3] = 0.0, a[5] = -0.0;
    pipe_fp_div(a.data(), b.data(), want.data(), n);
    rtl::pipe_fp_div(a.data(), b.data(), got.data(), n);
    rtl::pipe_fp_div_lim(a.data(), b.data(), lim.data(), n);
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(bits(got[size_t(i)]), bits(want[size_t(i)]))
          << "n=" << n << " i=" << i << ": rtl " << got[size_t(i)] << ", host " << want[size_t(i)];
      ASSERT_EQ(bits(lim[size_t(i)]), bits(want[size_t(i)])) << "limited, n=" << n << " i=" << i;
    }
    std::printf("pipe_fp_div n=%d: %llu cycles\n", n,
                static_cast<unsigned long long>(rtl::pipe_fp_div_cycles()));
  }
}

// --fp64-copies 3: the divider and the root of the loop in three copies
// each, started in turn by successive iterations: II 10 (30 / 3), bit-exact,
// and about a third of the cycles for a long loop.
TEST(UnitLimitsCosim, CopiesOfIterativeUnitsLowerTheIi) {
  const auto one = loop(stats(PIPE_FP_DIV_STATS), "div_loop");
  const auto three = loop(stats(PIPE_FP_DIV_CP_STATS), "div_loop");
  ASSERT_TRUE(three.found && three.pipelined) << three.reason;
  EXPECT_EQ(three.ii, 10) << three.reason;
  EXPECT_EQ(one.ii, 30) << one.reason;
  const auto units = stats(PIPE_FP_DIV_CP_STATS).value("fp64_units", 0);
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> d(-1e3, 1e3);
  uint64_t c1 = 0, c3 = 0;
  for (int n : {1, 2, 3, 4, 7, 40}) {
    const size_t m = static_cast<size_t>(n);
    std::vector<double> a(m), b(m), want(m), got(m);
    for (int i = 0; i < n; ++i) a[size_t(i)] = d(rng), b[size_t(i)] = d(rng);
    if (n == 7) b[3] = 0.0, a[5] = -0.0, a[6] = std::nan("");
    pipe_fp_div(a.data(), b.data(), want.data(), n);
    rtl::pipe_fp_div_cp(a.data(), b.data(), got.data(), n);
    for (int i = 0; i < n; ++i)
      ASSERT_EQ(bits(got[size_t(i)]), bits(want[size_t(i)]))
          << "copies, n=" << n << " i=" << i << ": rtl " << got[size_t(i)] << ", host "
          << want[size_t(i)];
    if (n == 40) {
      std::vector<double> one_unit(m);
      rtl::pipe_fp_div(a.data(), b.data(), one_unit.data(), n);
      c1 = rtl::pipe_fp_div_cycles();
      rtl::pipe_fp_div_cp(a.data(), b.data(), got.data(), n);
      c3 = rtl::pipe_fp_div_cp_cycles();
    }
  }
  std::printf(
      "pipe_fp_div n=40: %llu cycles with one unit per operation, %llu with three copies (%d fp64 "
      "units)\n",
      static_cast<unsigned long long>(c1), static_cast<unsigned long long>(c3), int(units));
  // 39 more starts at II 10 instead of 30.
  EXPECT_LE(c3 + 39 * 20 - 8, c1);
}

}  // namespace
