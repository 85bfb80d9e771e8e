// Dual-port memory ports (--dual-port): dual_axpy and dual_bins read and
// write one parameter inside a pipelined loop; each is built plain (one
// port) and as <k>_dp with the parameter as a read port and a write port.
// Both builds are bit-exact against the native function (every word of the
// array and guard words after it); the dual-port loop's II is 1 where the
// one port gives 2, and the dual-port Verilog has the write address port.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "dual_axpy_dp_rtl.h"
#include "dual_axpy_rtl.h"
#include "dual_bins_dp_rtl.h"
#include "dual_bins_rtl.h"
#include "dual_port.h"
#include "file_bits.h"
#include "loop_stats.h"

namespace {

using rtlgen_test::bits;
using rtlgen_test::loop;
using rtlgen_test::stats;
using rtlgen_test::text;

TEST(DualPortCosim, AxpyBitExactAtIiOne) {
  const auto plain = loop(stats(DUAL_AXPY_STATS), "axpy");
  const auto dual = loop(stats(DUAL_AXPY_DP_STATS), "axpy");
  ASSERT_TRUE(plain.found && dual.found);
  EXPECT_EQ(plain.ii, 2) << plain.reason;
  EXPECT_EQ(dual.ii, 1) << dual.reason;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  for (int n : {0, 1, 2, 7, 40, 129}) {
    const int guard = 4;
    std::vector<double> x(size_t(n) + guard), y0(size_t(n) + guard);
    for (double& v : x) v = d(rng);
    for (double& v : y0) v = d(rng);
    const double w = d(rng);
    std::vector<double> want = y0, got = y0, got_dp = y0;
    dual_axpy(x.data(), want.data(), n, w);
    rtl::dual_axpy(x.data(), got.data(), n, w);
    const uint64_t c1 = rtl::dual_axpy_cycles();
    rtl::dual_axpy_dp(x.data(), got_dp.data(), n, w);
    const uint64_t c2 = rtl::dual_axpy_dp_cycles();
    for (size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(bits(got[k]), bits(want[k])) << "plain n " << n << " y[" << k << "]";
      EXPECT_EQ(bits(got_dp[k]), bits(want[k])) << "dual port n " << n << " y[" << k << "]";
    }
    std::printf("dual_axpy n %3d: one port %4llu cycles, dual port %4llu\n", n,
                (unsigned long long)c1, (unsigned long long)c2);
    // One iteration per cycle against one per two (same depth within a few cycles).
    if (n >= 40) {
      EXPECT_LE(c2 + uint64_t(n) - 8, c1) << "n " << n;
    }
  }
}

TEST(DualPortCosim, BinsKeepTheMemoryRecurrence) {
  const auto plain = loop(stats(DUAL_BINS_STATS), "bins_loop");
  const auto dual = loop(stats(DUAL_BINS_DP_STATS), "bins_loop");
  ASSERT_TRUE(plain.found && dual.found);
  EXPECT_LE(dual.ii, plain.ii) << dual.reason;
  std::mt19937 rng(9);
  for (int n : {0, 1, 3, 16, 100, 255}) {
    std::vector<uint8_t> v(size_t(n) + 1);
    // Runs of one bin, so that consecutive iterations read the bin just written.
    for (int k = 0; k < n; ++k) v[size_t(k)] = uint8_t(k % 5 < 3 ? 3 : rng());
    std::vector<int32_t> want(12), got, got_dp;
    for (int32_t& b : want) b = int32_t(rng() % 1000);
    got = want, got_dp = want;
    dual_bins(v.data(), n, want.data());
    rtl::dual_bins(v.data(), n, got.data());
    rtl::dual_bins_dp(v.data(), n, got_dp.data());
    for (size_t k = 0; k < want.size(); ++k) {
      EXPECT_EQ(got[k], want[k]) << "plain n " << n << " bins[" << k << "]";
      EXPECT_EQ(got_dp[k], want[k]) << "dual port n " << n << " bins[" << k << "]";
    }
  }
  std::printf("dual_bins: II %d with one port, %d with two\n", plain.ii, dual.ii);
}

TEST(DualPortCosim, TheDualPortHasAWriteAddress) {
  const std::string dual = text(DUAL_AXPY_DP_VERILOG);
  EXPECT_NE(dual.find("output reg  [31:0] y_waddr"), std::string::npos);
  // <build>/dual_axpy_dp_rtl/dual_axpy_dp.v -> <build>/dual_axpy_rtl/dual_axpy.v
  std::string path = DUAL_AXPY_DP_VERILOG;
  for (size_t at; (at = path.find("dual_axpy_dp")) != std::string::npos;)
    path.replace(at, 12, "dual_axpy");
  const std::string single = text(path.c_str());
  EXPECT_NE(single.find("output reg  [31:0] y_addr"), std::string::npos) << path;
  EXPECT_EQ(single.find("y_waddr"), std::string::npos) << path;
}

}  // namespace
