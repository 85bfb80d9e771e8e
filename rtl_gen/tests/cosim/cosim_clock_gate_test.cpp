// Sub-module instances on gated clocks (rtl_gen --clock-gate,
// navion_clock_gate.v): the kernel body of cg_blocks.h built twice, cg_plain
// without the gates and cg_gated with them. On a sequence of calls (a reset of
// the kept table, then blocks of random data), both RTL models return the
// native results bit for bit and take the same number of cycles per call;
// the gated Verilog puts every sub-module instance behind one gate.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "cg_gated_rtl.h"
#include "cg_kernels.h"
#include "cg_plain_rtl.h"
#include "file_bits.h"

namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

uint64_t bits(double d) {
  uint64_t u = 0;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

TEST(CosimClockGate, GatedSubmodulesGiveTheSameBitsAndCycles) {
  std::mt19937 rng(811);
  std::vector<int32_t> in(48);
  int calls = 0;
  for (int op : {0, 1, 3, 2, 0, 5, 4, 7, 1, 6}) {
    for (int32_t& x : in) x = int32_t(rng()) >> (rng() % 20);
    std::vector<int32_t> ref(48, 0), plain(48, 0), gated(48, 0);
    double er = 0.0, ep = 0.0, eg = 0.0;
    const uint32_t r = cg_plain(op, in.data(), ref.data(), &er);
    const uint32_t p = rtl::cg_plain(op, in.data(), plain.data(), &ep);
    const uint64_t pc = rtl::cg_plain_cycles();
    const uint32_t g = rtl::cg_gated(op, in.data(), gated.data(), &eg);
    const uint64_t gc = rtl::cg_gated_cycles();
    ASSERT_EQ(p, r) << "ungated RTL, call " << calls << " (op " << op << ")";
    ASSERT_EQ(g, r) << "gated RTL, call " << calls << " (op " << op << ")";
    ASSERT_EQ(plain, ref) << "ungated RTL's block, call " << calls;
    ASSERT_EQ(gated, ref) << "gated RTL's block, call " << calls;
    if (op != 0) {
      ASSERT_EQ(bits(ep), bits(er)) << "ungated energy " << ep << " against " << er;
      ASSERT_EQ(bits(eg), bits(er)) << "gated energy " << eg << " against " << er;
    }
    ASSERT_EQ(gc, pc) << "cycles of call " << calls << " (op " << op << ")";
    std::printf("call %d (op %d): %llu cycles, gated and not\n", calls, op,
                static_cast<unsigned long long>(gc));
    ++calls;
  }
  EXPECT_EQ(calls, 10);
}

// The busy counters (dbg_busy): each gated instance's cycles between its
// start and its return to idle. The calls never overlap, so the blocks'
// cycles add up to at most the call's; a reset calls none of them.
TEST(CosimClockGate, BusyCountersFollowTheCalls) {
  ASSERT_EQ(rtl::cg_gated_busy_blocks, 3);
  const char* const* names = rtl::cg_gated_busy_names();
  EXPECT_STREQ(names[0], "filter");
  EXPECT_STREQ(names[1], "histogram");
  EXPECT_STREQ(names[2], "energy");
  std::vector<int32_t> in(48, 3), out(48);
  double e = 0;
  rtl::cg_gated(0, in.data(), out.data(), &e);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(rtl::cg_gated_busy_cycles()[k], 0u) << names[k];
  rtl::cg_gated(2, in.data(), out.data(), &e);
  const uint64_t* busy = rtl::cg_gated_busy_cycles();
  const uint64_t total = rtl::cg_gated_cycles();
  std::printf("op 2: %llu cycles; filter %llu, histogram %llu, energy %llu\n",
              static_cast<unsigned long long>(total), static_cast<unsigned long long>(busy[0]),
              static_cast<unsigned long long>(busy[1]), static_cast<unsigned long long>(busy[2]));
  EXPECT_GE(busy[0], 2u * 48u) << "two calls of a 48-iteration loop";
  EXPECT_GE(busy[1], 48u) << "48 iterations, each calling bucket";
  EXPECT_GE(busy[2], 48u) << "48 binary64 iterations";
  EXPECT_LE(busy[0] + busy[1] + busy[2], total);
}

TEST(CosimClockGate, EverySubmoduleInstanceHasOneGate) {
  const std::string gated = rtlgen_test::text(CG_GATED_V);
  const std::string plain = rtlgen_test::text(CG_PLAIN_V);
  // filter, histogram, energy in the top; bucket inside histogram.
  EXPECT_EQ(count(gated, "  navion_clock_gate u_"), 4) << CG_GATED_V;
  EXPECT_EQ(count(plain, "navion_clock_gate"), 0) << CG_PLAIN_V;
  EXPECT_EQ(count(gated, "\n  cg_gated_"), count(plain, "\n  cg_plain_"))
      << "the same sub-module instances";
}

}  // namespace
