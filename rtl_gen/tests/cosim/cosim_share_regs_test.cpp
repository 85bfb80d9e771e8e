// Register sharing: share_regs and share_regs_cfg built with rtl_gen's
// default (pipelined loops' value chains share registers, and so do the
// FSM's values and phis whose lives do not overlap, within a block or
// across blocks) and as <k>_ns with --no-share-registers. All are bit-exact
// against the native function on every output, each pair takes the same
// cycles (sharing does not touch the schedule), and the shared build has
// fewer register bits.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "file_bits.h"
#include "loop_stats.h"
#include "share_regs.h"
#include "share_regs_cfg.h"
#include "share_regs_cfg_ns_rtl.h"
#include "share_regs_cfg_rtl.h"
#include "share_regs_ns_rtl.h"
#include "share_regs_rtl.h"

namespace {

using rtlgen_test::bits;
using rtlgen_test::loop;
using rtlgen_test::stats;
using rtlgen_test::text;

TEST(ShareRegsCosim, BothBuildsBitExactInTheSameCycles) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  std::uniform_int_distribution<int32_t> di(-100000, 100000);
  for (int n : {0, 1, 2, 5, 17, 64}) {
    for (int trial = 0; trial < 3; ++trial) {
      const size_t m = size_t(n < 2 ? 2 : n);
      std::vector<double> x(m);
      std::vector<int32_t> k(m);
      for (double& v : x) v = d(rng);
      for (int32_t& v : k) v = di(rng);
      if (trial == 2) x[0] = 0.0;  // t1 = 0: the other side of the branches
      std::vector<double> yw(m + 2, 7.0), yg = yw, yn = yw;
      std::vector<int32_t> zw(m + 2, 9), zg = zw, zn = zw;
      double ow[6] = {0}, og[6] = {0}, on[6] = {0};
      share_regs(x.data(), k.data(), n, yw.data(), zw.data(), ow);
      rtl::share_regs(x.data(), k.data(), n, yg.data(), zg.data(), og);
      const uint64_t cs = rtl::share_regs_cycles();
      rtl::share_regs_ns(x.data(), k.data(), n, yn.data(), zn.data(), on);
      const uint64_t cn = rtl::share_regs_ns_cycles();
      for (size_t i = 0; i < yw.size(); ++i) {
        EXPECT_EQ(bits(yg[i]), bits(yw[i])) << "shared n " << n << " y[" << i << "]";
        EXPECT_EQ(bits(yn[i]), bits(yw[i])) << "own registers n " << n << " y[" << i << "]";
        EXPECT_EQ(zg[i], zw[i]) << "shared n " << n << " z[" << i << "]";
        EXPECT_EQ(zn[i], zw[i]) << "own registers n " << n << " z[" << i << "]";
      }
      for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(bits(og[i]), bits(ow[i]))
            << "shared n " << n << " out[" << i << "] " << og[i] << " vs " << ow[i];
        EXPECT_EQ(bits(on[i]), bits(ow[i]))
            << "own registers n " << n << " out[" << i << "] " << on[i] << " vs " << ow[i];
      }
      EXPECT_EQ(cs, cn) << "n " << n;
      if (trial == 0) std::printf("share_regs n %2d: %llu cycles\n", n, (unsigned long long)cs);
    }
  }
}

TEST(ShareRegsCosim, FewerRegisterBitsSameSchedule) {
  const auto shared = stats(SHARE_REGS_STATS), own = stats(SHARE_REGS_NS_STATS);
  for (const char* name : {"scale", "dot", "mix"}) {
    const auto a = loop(shared, name), b = loop(own, name);
    ASSERT_TRUE(a.found && b.found) << name;
    EXPECT_TRUE(a.pipelined) << name << ": " << a.reason;
    EXPECT_EQ(a.ii, b.ii) << name;
    EXPECT_EQ(a.depth, b.depth) << name;
  }
  EXPECT_EQ(loop(shared, "scale").ii, 1);
  EXPECT_GT(loop(shared, "dot").ii, 1) << "the sum's recurrence";
  EXPECT_EQ(shared.value("states", 0), own.value("states", -1));
  const long rs = shared.value("register_bits", 0L), rn = own.value("register_bits", 0L);
  std::printf("share_regs: %ld register bits shared, %ld with every register its own\n", rs, rn);
  EXPECT_GT(rs, 0);
  EXPECT_LT(rs, rn);
}

TEST(ShareRegsCosim, TheSharedRegistersAreInTheVerilog) {
  const std::string s = text(SHARE_REGS_VERILOG), n = text(SHARE_REGS_NS_VERILOG);
  // II 1 chains of doubles, FSM registers of doubles.
  EXPECT_NE(s.find("reg [63:0] sr1_w64_0_1;"), std::string::npos);
  EXPECT_NE(s.find("reg [63:0] rq_w64_0;"), std::string::npos);
  EXPECT_EQ(n.find("sr1_w64_"), std::string::npos);
  EXPECT_EQ(n.find("rq_w64_"), std::string::npos);
}

// Values across blocks: every path of share_regs_cfg (the early exit taken
// or not, each arm of the branch and the switch, n even and odd).
TEST(ShareRegsCosim, AcrossBlocksBitExactInTheSameCycles) {
  std::mt19937_64 rng(23);
  std::uniform_int_distribution<int32_t> da(-5000, 5000), ds(-40, 40);
  int exits = 0, full = 0;
  for (int n : {0, 1, 2, 3, 8, 19, 40}) {
    for (int trial = 0; trial < 8; ++trial) {
      const size_t m = size_t(n < 2 ? 2 : n);
      std::vector<int32_t> a(m);
      for (int32_t& v : a) v = da(rng);
      const int32_t sel = ds(rng);
      std::vector<double> yw(m + 2, 3.0), yg = yw, yn = yw;
      int32_t ow[8] = {0}, og[8] = {0}, on[8] = {0};
      share_regs_cfg(a.data(), n, sel, yw.data(), ow);
      rtl::share_regs_cfg(a.data(), n, sel, yg.data(), og);
      const uint64_t cs = rtl::share_regs_cfg_cycles();
      rtl::share_regs_cfg_ns(a.data(), n, sel, yn.data(), on);
      const uint64_t cn = rtl::share_regs_cfg_ns_cycles();
      for (size_t i = 0; i < yw.size(); ++i) {
        EXPECT_EQ(bits(yg[i]), bits(yw[i]))
            << "shared n " << n << " sel " << sel << " y[" << i << "]";
        EXPECT_EQ(bits(yn[i]), bits(yw[i]))
            << "own registers n " << n << " sel " << sel << " y[" << i << "]";
      }
      for (int i = 0; i < 8; ++i) {
        EXPECT_EQ(og[i], ow[i]) << "shared n " << n << " sel " << sel << " out[" << i << "]";
        EXPECT_EQ(on[i], ow[i]) << "own registers n " << n << " sel " << sel << " out[" << i << "]";
      }
      EXPECT_EQ(cs, cn) << "n " << n << " sel " << sel;
      (ow[3] < n ? exits : full) += 1;
    }
  }
  EXPECT_GT(exits, 5) << "the early exit taken";
  EXPECT_GT(full, 5) << "the scan run to its end";
}

TEST(ShareRegsCosim, AcrossBlocksFewerRegisterBitsPhisShared) {
  const auto shared = stats(SHARE_REGS_CFG_STATS), own = stats(SHARE_REGS_CFG_NS_STATS);
  EXPECT_EQ(shared.value("states", 0), own.value("states", -1));
  const long rs = shared.value("register_bits", 0L), rn = own.value("register_bits", 0L);
  std::printf("share_regs_cfg: %ld register bits shared, %ld with every register its own\n", rs,
              rn);
  EXPECT_GT(rs, 0);
  EXPECT_LT(rs, rn);
  const std::string s = text(SHARE_REGS_CFG_VERILOG), n = text(SHARE_REGS_CFG_NS_VERILOG);
  EXPECT_NE(s.find("reg [31:0] rq_w32_0;"), std::string::npos) << "values of 32 bits share";
  EXPECT_NE(s.find("reg [31:0] rp_w32_0;"), std::string::npos) << "phis of 32 bits share";
  EXPECT_EQ(n.find("rp_w32_"), std::string::npos);
}

}  // namespace
