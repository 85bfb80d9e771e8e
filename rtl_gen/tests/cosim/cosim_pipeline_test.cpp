// Co-simulation of pipelined loops: every kernel against its native build,
// bit-exact, with the II rtl_gen reports for each labelled loop (the report's
// "pipelines") and the cycle count bounded by the schedule's own figures:
//   cycles <= sum over loops (trip * II + depth) + states + calls' overhead,
// where trip is the run's trip count, II and depth come from the report and
// the states of the FSM bound the cycles spent outside the loops.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "loop_stats.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "div_pow2_rtl.h"
#include "pipe_accumulate_rtl.h"
#include "pipe_early_exit_rtl.h"
#include "pipe_fp_share_rtl.h"
#include "pipe_histogram_rtl.h"
#include "pipe_mac_rtl.h"
#include "pipe_mul_recurrence_rtl.h"
#include "pipe_nested_rtl.h"
#include "pipe_partition_rtl.h"
#include "pipe_unroll_rtl.h"

namespace {

using rtlgen_test::loop;
using rtlgen_test::LoopFigures;
using rtlgen_test::stats;

// Cycles a run may take: each pipelined loop entry costs trip * II + depth,
// the rest of the FSM at most `states` cycles per call plus `extra`.
uint64_t bound(const nlohmann::json& s,
               std::initializer_list<std::pair<LoopFigures, uint64_t>> loops, uint64_t extra = 0) {
  uint64_t b = s.value("states", 0) + extra;
  for (auto& [f, trips] : loops) b += trips * uint64_t(f.ii) + uint64_t(f.depth);
  return b;
}

TEST(CosimPipeline, AccumulateAtIIOne) {
  const nlohmann::json s = stats(PIPE_ACCUMULATE_STATS);
  const LoopFigures f = loop(s, "sum_loop");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1);
  std::mt19937 rng(71);
  for (int n : {1, 2, 3, 17, 500}) {
    std::vector<int32_t> a(static_cast<size_t>(n));
    for (int32_t& x : a) x = int32_t(rng());
    ASSERT_EQ(rtl::pipe_accumulate(a.data(), n), pipe_accumulate(a.data(), n)) << "n=" << n;
    const uint64_t cycles = rtl::pipe_accumulate_cycles();
    EXPECT_LE(cycles, bound(s, {{f, uint64_t(n)}})) << "n=" << n << ": " << cycles << " cycles";
  }
  EXPECT_EQ(rtl::pipe_accumulate(nullptr, 0), 0);
}

TEST(CosimPipeline, MultiplierRecurrenceForcesIITwo) {
  const nlohmann::json s = stats(PIPE_MUL_RECURRENCE_STATS);
  const LoopFigures f = loop(s, "hash_loop");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 2) << f.reason;
  EXPECT_NE(f.reason.find("recurrence"), std::string::npos) << f.reason;
  std::mt19937 rng(72);
  for (int n : {1, 5, 64, 301}) {
    std::vector<uint32_t> a(static_cast<size_t>(n));
    for (uint32_t& x : a) x = rng();
    const uint32_t seed = rng();
    ASSERT_EQ(rtl::pipe_mul_recurrence(a.data(), n, seed), pipe_mul_recurrence(a.data(), n, seed))
        << "n=" << n;
    const uint64_t cycles = rtl::pipe_mul_recurrence_cycles();
    EXPECT_LE(cycles, bound(s, {{f, uint64_t(n)}})) << "n=" << n << ": " << cycles << " cycles";
  }
}

TEST(CosimPipeline, HistogramReadModifyWriteAcrossIterations) {
  const nlohmann::json s = stats(PIPE_HISTOGRAM_STATS);
  const LoopFigures count = loop(s, "count_bins"), clear = loop(s, "clear_bins"),
                    copy = loop(s, "copy_bins");
  ASSERT_TRUE(count.pipelined && clear.pipelined && copy.pipelined);
  EXPECT_EQ(count.ii, 2) << count.reason;  // the next iteration may read the bin just written
  EXPECT_NE(count.reason.find("memory recurrence"), std::string::npos) << count.reason;
  EXPECT_EQ(clear.ii, 1);
  EXPECT_EQ(copy.ii, 1);
  std::mt19937 rng(73);
  for (int n : {1, 2, 7, 400}) {
    std::vector<uint8_t> in(static_cast<size_t>(n));
    // Long runs of one value put the same bin in consecutive iterations.
    for (size_t i = 0; i < in.size(); ++i) in[i] = i % 9 < 4 ? uint8_t(0x31) : uint8_t(rng());
    std::vector<uint16_t> want(16), got(16);
    pipe_histogram(in.data(), n, want.data());
    rtl::pipe_histogram(in.data(), n, got.data());
    ASSERT_EQ(got, want) << "n=" << n;
    const uint64_t cycles = rtl::pipe_histogram_cycles();
    EXPECT_LE(cycles, bound(s, {{clear, 16}, {count, uint64_t(n)}, {copy, 16}}))
        << "n=" << n << ": " << cycles;
  }
}

TEST(CosimPipeline, EarlyExitWithDataDependentTripCount) {
  const nlohmann::json s = stats(PIPE_EARLY_EXIT_STATS);
  const LoopFigures f = loop(s, "scan");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1);
  std::mt19937 rng(74);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + int(rng() % 60);
    std::vector<int32_t> a(size_t(n) + 8, 0x7fffffff);  // elements past n must never be read
    for (int i = 0; i < n; ++i) a[size_t(i)] = int32_t(rng() % 200) - 50;
    const int32_t limit = int32_t(rng() % 800) - 100;
    int32_t sw = 0, sh = 0;
    const int iw = pipe_early_exit(a.data(), n, limit, &sw);
    const int ih = rtl::pipe_early_exit(a.data(), n, limit, &sh);
    ASSERT_EQ(ih, iw) << "trial " << trial << " n=" << n << " limit=" << limit;
    ASSERT_EQ(sh, sw) << "trial " << trial;
    const uint64_t cycles = rtl::pipe_early_exit_cycles();
    EXPECT_LE(cycles, bound(s, {{f, uint64_t(iw)}})) << "trips " << iw << ": " << cycles;
  }
  int32_t sum = 5;
  EXPECT_EQ(rtl::pipe_early_exit(nullptr, 0, 0, &sum), 0);
  EXPECT_EQ(sum, 0);
}

TEST(CosimPipeline, MultiplierInsideAtIIOne) {
  const nlohmann::json s = stats(PIPE_MAC_STATS);
  const LoopFigures f = loop(s, "mac_loop");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1);
  std::mt19937_64 rng(75);
  for (int n : {1, 2, 9, 250}) {
    std::vector<int32_t> a(static_cast<size_t>(n)), b(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      a[size_t(i)] = int32_t(rng());
      b[size_t(i)] = int32_t(rng());
    }
    const int64_t c = int64_t(rng());
    std::vector<int64_t> want(static_cast<size_t>(n)), got(static_cast<size_t>(n));
    pipe_mac(a.data(), b.data(), c, want.data(), n);
    rtl::pipe_mac(a.data(), b.data(), c, got.data(), n);
    ASSERT_EQ(got, want) << "n=" << n;
    const uint64_t cycles = rtl::pipe_mac_cycles();
    EXPECT_LE(cycles, bound(s, {{f, uint64_t(n)}})) << "n=" << n << ": " << cycles;
  }
}

TEST(CosimPipeline, FullAndPartialUnroll) {
  const nlohmann::json s = stats(PIPE_UNROLL_STATS);
  const LoopFigures filter = loop(s, "filter"), pairs = loop(s, "sum_pairs");
  ASSERT_TRUE(filter.pipelined && pairs.pipelined) << filter.reason << " / " << pairs.reason;
  EXPECT_EQ(filter.ii, 1);                 // the inner loops are unrolled away
  EXPECT_EQ(pairs.ii, 2) << pairs.reason;  // two reads of y per iteration, one port
  std::mt19937 rng(76);
  for (int n : {1, 2, 3, 8, 101}) {
    std::vector<int16_t> x(static_cast<size_t>(n));
    for (int16_t& v : x) v = int16_t(rng());
    std::vector<int32_t> want(static_cast<size_t>(n)), got(static_cast<size_t>(n));
    const int32_t sw = pipe_unroll(x.data(), want.data(), n);
    const int32_t sh = rtl::pipe_unroll(x.data(), got.data(), n);
    ASSERT_EQ(got, want) << "n=" << n;
    ASSERT_EQ(sh, sw) << "n=" << n;
    // The unrolled loop runs n / 2 times; the remainder (n odd) takes one
    // sequential iteration of at most `states` cycles, counted in the bound.
    const uint64_t cycles = rtl::pipe_unroll_cycles();
    EXPECT_LE(cycles,
              bound(s, {{filter, uint64_t(n)}, {pairs, uint64_t(n / 2)}}, s.value("states", 0)))
        << "n=" << n << ": " << cycles;
  }
}

TEST(CosimPipeline, PartitionedArraysGiveEachLoopItsPorts) {
  const nlohmann::json s = stats(PIPE_PARTITION_STATS);
  // cyclic(4): four banks of 8; block(2): two banks of 16; complete: no
  // memory left (registers).
  std::vector<std::string> banks;
  for (const auto& m : s["memories"]) banks.push_back(m.value("name", ""));
  for (const char* b : {"table_p0", "table_p1", "table_p2", "table_p3", "halves_p0", "halves_p1"})
    EXPECT_NE(std::find(banks.begin(), banks.end(), b), banks.end()) << b;
  for (const std::string& b : banks) {
    EXPECT_EQ(b.rfind('w', 0), std::string::npos)
        << "the completely partitioned window is still a memory: " << b;
    EXPECT_EQ(b.rfind("kCoef", 0), std::string::npos) << b;
  }
  for (const char* name : {"fill", "quads", "rest", "pairs", "filter"}) {
    const LoopFigures f = loop(s, name);
    ASSERT_TRUE(f.found && f.pipelined) << name << ": " << f.reason;
    // quads reads 4 elements of table, rest/pairs touch both halves of
    // halves each iteration: one port per bank is enough at II=1.
    EXPECT_EQ(f.ii, 1) << name << ": " << f.reason;
  }
  std::mt19937 rng(78);
  for (int n : {1, 4, 33}) {
    std::vector<int16_t> x(static_cast<size_t>(n));
    for (int16_t& v : x) v = int16_t(rng());
    std::vector<int32_t> want(static_cast<size_t>(n)), got(static_cast<size_t>(n));
    const int32_t sw = pipe_partition(x.data(), want.data(), n);
    const int32_t sh = rtl::pipe_partition(x.data(), got.data(), n);
    ASSERT_EQ(sh, sw) << "n=" << n;
    ASSERT_EQ(got, want) << "n=" << n;
    const uint64_t cycles = rtl::pipe_partition_cycles();
    EXPECT_LE(cycles, bound(s, {{loop(s, "fill"), 32},
                                {loop(s, "quads"), 8},
                                {loop(s, "rest"), 8},
                                {loop(s, "pairs"), 16},
                                {loop(s, "filter"), uint64_t(n)}}))
        << "n=" << n << ": " << cycles;
  }
}

TEST(CosimPipeline, DivisionByPowersOfTwoIsShiftsAndMasks) {
  const nlohmann::json s = stats(DIV_POW2_STATS);
  EXPECT_EQ(s.value("dividers", -1), 0);  // no navion_div left
  const LoopFigures f = loop(s, "divide");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  // Every 16-bit pattern, the extremes of int32 and random values, signs
  // both ways, against the host's C++ division.
  std::vector<int32_t> x;
  for (int32_t v = -32768; v < 32768; ++v) x.push_back(v);
  for (int32_t v : {INT32_MIN, INT32_MIN + 1, INT32_MAX, INT32_MAX - 7, -65536, 65536, -65537})
    x.push_back(v);
  std::mt19937 rng(79);
  for (int k = 0; k < 4000; ++k) x.push_back(int32_t(rng()));
  const int n = int(x.size());
  std::vector<int32_t> want(8 * x.size()), got(8 * x.size());
  div_pow2(x.data(), want.data(), n);
  rtl::div_pow2(x.data(), got.data(), n);
  for (size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(got[i], want[i]) << "x=" << x[i / 8] << " operation " << i % 8;
  EXPECT_LE(rtl::div_pow2_cycles(), bound(s, {{f, uint64_t(n)}}));
}

TEST(CosimPipeline, NestedLoopFallsBackExactly) {
  const nlohmann::json s = stats(PIPE_NESTED_STATS);
  const LoopFigures f = loop(s, "rows_loop");
  ASSERT_TRUE(f.found);
  EXPECT_FALSE(f.pipelined);
  EXPECT_NE(f.reason.find("nested loop"), std::string::npos) << f.reason;
  const LoopFigures inner = loop(s, "cols_inner");
  ASSERT_TRUE(inner.found && inner.pipelined) << inner.reason;
  EXPECT_EQ(inner.ii, 1);
  std::mt19937 rng(77);
  for (auto [r, c] : {std::pair{1, 1}, std::pair{3, 5}, std::pair{8, 13}, std::pair{4, 1}}) {
    std::vector<int16_t> m(static_cast<size_t>(r * c));
    for (int16_t& v : m) v = int16_t(rng());
    ASSERT_EQ(rtl::pipe_nested(m.data(), r, c), pipe_nested(m.data(), r, c)) << r << "x" << c;
  }
}

// Three multiplies of one iteration bound to one fp64_mul unit (offsets 0, 4,
// 8 at II 3): bit patterns equal to the host's on random and edge operands,
// II 3 kept, and 2 units (1 mul, 1 add) for the 4 operations.
TEST(CosimPipeline, FpOperationsShareAUnitAcrossSlotsOfTheII) {
  const nlohmann::json s = stats(PIPE_FP_SHARE_STATS);
  const LoopFigures f = loop(s, "share_loop");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 3) << f.reason;
  EXPECT_EQ(s.value("fp64_operations", 0), 4);
  EXPECT_EQ(s.value("fp64_units", 0), 2);
  const double edge[] = {0.0,
                         -0.0,
                         1.0,
                         -1.5,
                         4.9e-324,
                         -2.2250738585072014e-308,
                         1.7976931348623157e308,
                         std::numeric_limits<double>::infinity(),
                         -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN(),
                         1e-160,
                         3e200};
  std::mt19937_64 rng(75);
  auto bits = [](double v) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    return u;
  };
  for (int n : {1, 2, 3, 12, 97}) {
    std::vector<double> x(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      if (i < 12 && n == 12)
        x[size_t(i)] = edge[i];
      else {
        uint64_t u = rng();
        u = (u & 0x800fffffffffffffull) |
            (uint64_t(1023 - 40 + rng() % 80) << 52);  // 2^-40 .. 2^40
        std::memcpy(&x[size_t(i)], &u, 8);
      }
    }
    for (double c : {0.75, -3.0e-3, 1.0e300}) {
      std::vector<double> want(x.size()), got(x.size());
      pipe_fp_share(x.data(), want.data(), n, c);
      rtl::pipe_fp_share(x.data(), got.data(), n, c);
      for (int i = 0; i < n; ++i)
        ASSERT_EQ(bits(got[size_t(i)]), bits(want[size_t(i)]))
            << "n=" << n << " i=" << i << " x=" << x[size_t(i)] << " c=" << c << ": rtl "
            << got[size_t(i)] << ", host " << want[size_t(i)];
      const uint64_t cycles = rtl::pipe_fp_share_cycles();
      EXPECT_LE(cycles, bound(s, {{f, uint64_t(n)}})) << "n=" << n << ": " << cycles << " cycles";
    }
  }
}

}  // namespace
