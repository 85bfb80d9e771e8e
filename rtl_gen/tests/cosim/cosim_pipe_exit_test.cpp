// Co-simulation of pipelined loops that leave from more than one place
// (break, return) and of select-only recurrences (arg-min): every kernel
// against its native build, bit-exact, including the memory written by the
// iterations before and at the exit (and nothing written by later ones); the
// achieved II from the report; the cycle count bounded by the schedule's
// figures (trip * II + depth + FSM states) and compared with the same kernel
// compiled with pipelining switched off (rtl::<kernel>_seq).
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loop_stats.h"
#include "pipe_argmin_packed_rtl.h"
#include "pipe_argmin_packed_seq_rtl.h"
#include "pipe_argmin_rtl.h"
#include "pipe_argmin_seq_rtl.h"
#include "pipe_exit.h"
#include "pipe_return_rtl.h"
#include "pipe_return_seq_rtl.h"
#include "pipe_search_rtl.h"
#include "pipe_search_seq_rtl.h"
#include "pipe_two_exits_rtl.h"
#include "pipe_two_exits_seq_rtl.h"

namespace {

using rtlgen_test::loop;
using rtlgen_test::LoopFigures;
using rtlgen_test::stats;

// Cycles a run may take: each pipelined loop entry costs trips * II + depth,
// the rest of the FSM at most `states` cycles.
uint64_t bound(const nlohmann::json& s, const LoopFigures& f, uint64_t trips) {
  return s.value("states", 0) + trips * uint64_t(f.ii) + uint64_t(f.depth);
}

// Totals over a test's runs, printed for the report.
struct CycleTally {
  uint64_t piped = 0, sequential = 0;
  void add(uint64_t p, uint64_t s) {
    piped += p;
    sequential += s;
  }
  void print(const char* kernel) const {
    std::cout << kernel << ": " << piped << " cycles pipelined, " << sequential << " sequential ("
              << double(sequential) / double(piped ? piped : 1) << "x)\n";
  }
};

TEST(CosimPipeExit, LinearSearchWithBreakStoresUpToTheExit) {
  const nlohmann::json s = stats(PIPE_SEARCH_STATS);
  const LoopFigures f = loop(s, "search");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1) << f.reason;
  std::mt19937 rng(81);
  CycleTally tally;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + int(rng() % 80);
    std::vector<int32_t> a(static_cast<size_t>(n));
    for (int32_t& v : a) v = int32_t(rng() % 2000) - 1000;
    // Thresholds from below every value (exit at 0) to above all (no exit).
    const int32_t threshold = trial % 8 == 0   ? 5000
                              : trial % 8 == 1 ? -5000
                                               : int32_t(rng() % 2000) - 900 + trial * 3;
    const int32_t sentinel = int32_t(0x5a5a5a5a);
    std::vector<int32_t> want(size_t(n), sentinel), got(size_t(n), sentinel),
        seq(size_t(n), sentinel);
    const int iw = pipe_search(a.data(), n, threshold, want.data());
    const int ih = rtl::pipe_search(a.data(), n, threshold, got.data());
    const uint64_t cycles = rtl::pipe_search_cycles();
    const int is = rtl::pipe_search_seq(a.data(), n, threshold, seq.data());
    tally.add(cycles, rtl::pipe_search_seq_cycles());
    ASSERT_EQ(ih, iw) << "trial " << trial << " n=" << n << " threshold=" << threshold;
    ASSERT_EQ(got, want) << "trial " << trial << " n=" << n << " found " << iw;
    ASSERT_EQ(is, iw) << "trial " << trial;
    ASSERT_EQ(seq, want) << "trial " << trial;
    const uint64_t trips = iw < 0 ? uint64_t(n) : uint64_t(iw) + 1;
    EXPECT_LE(cycles, bound(s, f, trips)) << "trial " << trial << " trips " << trips;
  }
  EXPECT_LT(tally.piped, tally.sequential);
  tally.print("pipe_search");
}

TEST(CosimPipeExit, TwoBreaksToDifferentBlocks) {
  const nlohmann::json s = stats(PIPE_TWO_EXITS_STATS);
  const LoopFigures f = loop(s, "sum_until");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1) << f.reason;
  std::mt19937 rng(82);
  CycleTally tally;
  int exits[3] = {0, 0, 0};  // low, high, end of array
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + int(rng() % 70);
    std::vector<int32_t> a(static_cast<size_t>(n));
    for (int32_t& v : a) v = int32_t(rng() % 1000) - (trial % 3 == 0 ? 40 : 2);
    const int32_t lo = trial % 5 == 0 ? INT32_MIN : -int32_t(rng() % 30);
    const int32_t hi = trial % 7 == 0 ? INT32_MAX : int32_t(rng() % 30000);
    int32_t ww = 0x1234, wh = 0x1234, ws = 0x1234;
    const int32_t rw = pipe_two_exits(a.data(), n, lo, hi, &ww);
    const int32_t rh = rtl::pipe_two_exits(a.data(), n, lo, hi, &wh);
    const uint64_t cycles = rtl::pipe_two_exits_cycles();
    const int32_t rs = rtl::pipe_two_exits_seq(a.data(), n, lo, hi, &ws);
    tally.add(cycles, rtl::pipe_two_exits_seq_cycles());
    ASSERT_EQ(rh, rw) << "trial " << trial << " n=" << n << " lo=" << lo << " hi=" << hi;
    ASSERT_EQ(wh, ww) << "trial " << trial << " n=" << n << " lo=" << lo << " hi=" << hi;
    ASSERT_EQ(rs, rw) << "trial " << trial;
    ASSERT_EQ(ws, ww) << "trial " << trial;
    const int kind = ww < 0 ? 0 : ww >= 1000 ? 1 : 2;
    ++exits[kind];
    const uint64_t trips = kind == 0   ? uint64_t(-1 - ww) + 1
                           : kind == 1 ? uint64_t(ww - 1000) + 1
                                       : uint64_t(n);
    EXPECT_LE(cycles, bound(s, f, trips)) << "trial " << trial << " trips " << trips;
  }
  // Every exit was taken in some trial.
  EXPECT_GT(exits[0], 0);
  EXPECT_GT(exits[1], 0);
  EXPECT_GT(exits[2], 0);
  EXPECT_LT(tally.piped, tally.sequential);
  tally.print("pipe_two_exits");
}

TEST(CosimPipeExit, ReturnFromInsideTheLoop) {
  const nlohmann::json s = stats(PIPE_RETURN_STATS);
  const LoopFigures f = loop(s, "pairs");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1) << f.reason;
  std::mt19937 rng(83);
  CycleTally tally;
  int returned = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + int(rng() % 90);
    std::vector<int16_t> a(static_cast<size_t>(n));
    for (int16_t& v : a) v = int16_t(int(rng() % 64) - 32);
    const int32_t target = trial % 6 == 0 ? 1000 : int32_t(rng() % 40) - 20;
    std::vector<uint8_t> want(size_t(n), 0xee), got(size_t(n), 0xee), seq(size_t(n), 0xee);
    const int32_t rw = pipe_return(a.data(), n, target, want.data());
    const int32_t rh = rtl::pipe_return(a.data(), n, target, got.data());
    const uint64_t cycles = rtl::pipe_return_cycles();
    const int32_t rs = rtl::pipe_return_seq(a.data(), n, target, seq.data());
    tally.add(cycles, rtl::pipe_return_seq_cycles());
    ASSERT_EQ(rh, rw) << "trial " << trial << " n=" << n << " target=" << target;
    ASSERT_EQ(got, want) << "trial " << trial << " returned " << rw;
    ASSERT_EQ(rs, rw) << "trial " << trial;
    ASSERT_EQ(seq, want) << "trial " << trial;
    if (rw >= 0) ++returned;
    const uint64_t trips = rw < 0 ? uint64_t(n) : uint64_t(rw) + 1;
    EXPECT_LE(cycles, bound(s, f, trips)) << "trial " << trial << " trips " << trips;
  }
  EXPECT_GT(returned, 0);
  EXPECT_LT(returned, 40);
  EXPECT_LT(tally.piped, tally.sequential);
  tally.print("pipe_return");
}

TEST(CosimPipeExit, ArgMinSelectRecurrenceAtIIOne) {
  const nlohmann::json s = stats(PIPE_ARGMIN_STATS);
  const LoopFigures f16 = loop(s, "argmin16"), f32 = loop(s, "argmin32");
  ASSERT_TRUE(f16.found && f16.pipelined) << f16.reason;
  ASSERT_TRUE(f32.found && f32.pipelined) << f32.reason;
  EXPECT_EQ(f16.ii, 1) << f16.reason;
  EXPECT_EQ(f32.ii, 1) << f32.reason;
  std::mt19937 rng(84);
  CycleTally tally;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + int(rng() % 120), m = 1 + int(rng() % 120);
    // Few distinct values: ties, resolved to the first index.
    const int spread = trial % 3 == 0 ? 4 : 65536;
    std::vector<int16_t> a(static_cast<size_t>(n));
    for (int16_t& v : a) v = int16_t(int(rng() % unsigned(spread)) - spread / 2);
    std::vector<int32_t> b(static_cast<size_t>(m));
    for (int32_t& v : b) v = trial % 3 == 0 ? int32_t(rng() % 5) : int32_t(rng());
    if (trial == 1) a.assign(size_t(n), INT16_MAX);  // the initial minimum itself: index 0
    if (trial == 2) b.assign(size_t(m), INT32_MAX);
    int32_t ow[3] = {0, 0, 0}, oh[3] = {0, 0, 0}, os[3] = {0, 0, 0};
    const int32_t rw = pipe_argmin(a.data(), n, b.data(), m, ow);
    const int32_t rh = rtl::pipe_argmin(a.data(), n, b.data(), m, oh);
    const uint64_t cycles = rtl::pipe_argmin_cycles();
    const int32_t rs = rtl::pipe_argmin_seq(a.data(), n, b.data(), m, os);
    tally.add(cycles, rtl::pipe_argmin_seq_cycles());
    ASSERT_EQ(rh, rw) << "trial " << trial << " n=" << n << " m=" << m;
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(oh[k], ow[k]) << "trial " << trial << " out[" << k << "]";
      ASSERT_EQ(os[k], ow[k]) << "trial " << trial << " out[" << k << "]";
    }
    ASSERT_EQ(rs, rw) << "trial " << trial;
    EXPECT_LE(cycles,
              s.value("states", 0) + uint64_t(n) + uint64_t(m) + uint64_t(f16.depth + f32.depth))
        << "trial " << trial;
  }
  EXPECT_LT(tally.piped, tally.sequential);
  tally.print("pipe_argmin");
}

// The adds of the cost read the whole word, tag included, which the previous
// iteration wrote: a dependence through the chain that no bit of the cost has
// (rtl_gen drops it, dead_bit_uses.h), so the recurrence is the compare and
// select of the minimum and the merge of the word: II 1.
TEST(CosimPipeExit, PackedCostArgMinAtIIOne) {
  const nlohmann::json s = stats(PIPE_ARGMIN_PACKED_STATS);
  const LoopFigures f = loop(s, "argmin_packed");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1) << f.reason;
  std::mt19937 rng(85);
  CycleTally tally;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + int(rng() % 150);
    std::vector<uint32_t> a(static_cast<size_t>(n));
    // Small costs give ties; markers (7) reset the word's tag.
    for (uint32_t& v : a) v = trial % 2 ? rng() : rng() % 3 == 0 ? 7u : rng() % 16;
    const uint32_t word = rng();
    uint32_t cw = 1, ch = 2, cs = 3;
    const int32_t iw = pipe_argmin_packed(a.data(), n, word, &cw);
    const int32_t ih = rtl::pipe_argmin_packed(a.data(), n, word, &ch);
    const uint64_t cycles = rtl::pipe_argmin_packed_cycles();
    const int32_t is = rtl::pipe_argmin_packed_seq(a.data(), n, word, &cs);
    tally.add(cycles, rtl::pipe_argmin_packed_seq_cycles());
    ASSERT_EQ(ih, iw) << "trial " << trial << " n=" << n;
    ASSERT_EQ(ch, cw) << "trial " << trial << " n=" << n;
    ASSERT_EQ(is, iw) << "trial " << trial;
    ASSERT_EQ(cs, cw) << "trial " << trial;
    EXPECT_LE(cycles, bound(s, f, uint64_t(n))) << "trial " << trial;
  }
  EXPECT_LT(tally.piped, tally.sequential);
  tally.print("pipe_argmin_packed");
}

}  // namespace
