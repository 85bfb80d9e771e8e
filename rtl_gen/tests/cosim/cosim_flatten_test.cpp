// Loop flattening: each kernel bit-exact against its native build; the
// flattened loops' II and cycle counts against the figures in the report.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "loop_stats.h"

#include "flat_kernels.h"
#include "flat_box_rtl.h"
#include "flat_next_row_rtl.h"
#include "flat_rejects_rtl.h"
#include "flat_transpose_nested_rtl.h"
#include "flat_transpose_rtl.h"

namespace {

using rtlgen_test::loop;
using rtlgen_test::LoopFigures;
using rtlgen_test::stats;

nlohmann::json flatten(const nlohmann::json& s, const std::string& name) {
  for (const auto& n : s.value("flatten", nlohmann::json::array()))
    if (n.value("name", "") == name) return n;
  return nlohmann::json::object();
}

// A flattened nest costs one pipeline fill for the whole image.
uint64_t flatBound(const nlohmann::json& s, const LoopFigures& f, uint64_t trips) {
  return trips * uint64_t(f.ii) + uint64_t(f.depth) + s.value("states", 0);
}

TEST(CosimFlatten, TransposeFlattenedAtIIOne) {
  const nlohmann::json s = stats(FLAT_TRANSPOSE_STATS);
  const nlohmann::json n = flatten(s, "transpose_rows");
  ASSERT_TRUE(n.value("flattened", false)) << n.dump();
  EXPECT_EQ(n.value("inner_trip_count", 0), kFlatCols);
  const LoopFigures f = loop(s, "transpose_rows");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 1) << f.reason;
  const nlohmann::json sn = stats(FLAT_TRANSPOSE_NESTED_STATS);
  const LoopFigures fn = loop(sn, "transpose_cols");
  ASSERT_TRUE(fn.found && fn.pipelined) << fn.reason;
  std::mt19937 rng(81);
  for (int rows : {0, 1, 2, 7, 12}) {
    const size_t px = size_t(rows) * kFlatCols;
    std::vector<int16_t> in(px), want(px), got(px, 0x5a5a), got2(px, 0x5a5a);
    for (int16_t& v : in) v = int16_t(rng());
    const int32_t sw = flat_transpose(in.data(), want.data(), rows);
    ASSERT_EQ(rtl::flat_transpose(in.data(), got.data(), rows), sw) << "rows=" << rows;
    ASSERT_EQ(got, want) << "rows=" << rows;
    const uint64_t cycles = rtl::flat_transpose_cycles();
    ASSERT_EQ(rtl::flat_transpose_nested(in.data(), got2.data(), rows), sw) << "rows=" << rows;
    ASSERT_EQ(got2, want) << "rows=" << rows;
    const uint64_t nested = rtl::flat_transpose_nested_cycles();
    std::printf(
        "transpose %dx%d: flattened %llu cycles (II %d, depth %d), nested %llu cycles (depth %d)\n",
        rows, kFlatCols, static_cast<unsigned long long>(cycles), f.ii, f.depth,
        static_cast<unsigned long long>(nested), fn.depth);
    EXPECT_LE(cycles, flatBound(s, f, px)) << "rows=" << rows << ": " << cycles;
    // The nested version refills its pipeline at every row: rows x (cols + depth).
    EXPECT_GE(nested, uint64_t(rows) * (kFlatCols + uint64_t(fn.depth)) - uint64_t(rows))
        << "rows=" << rows;
    if (rows >= 2) EXPECT_LT(cycles, nested) << "rows=" << rows;
  }
}

TEST(CosimFlatten, BoxFilterWindowRestartsEveryRow) {
  const nlohmann::json s = stats(FLAT_BOX_STATS);
  const nlohmann::json n = flatten(s, "box_rows");
  ASSERT_TRUE(n.value("flattened", false)) << n.dump();
  // The inner loop's request applies to the flattened loop, named after the outer one.
  const LoopFigures f = loop(s, "box_rows");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason << " " << s.dump();
  EXPECT_EQ(f.ii, 1) << f.reason;
  std::mt19937 rng(82);
  for (int rows : {1, 3, 10}) {
    const size_t px = size_t(rows) * kFlatCols;
    std::vector<uint8_t> in(px);
    for (uint8_t& v : in) v = uint8_t(rng());
    if (rows == 3) std::fill(in.begin(), in.end(), uint8_t(255));  // the largest sums
    std::vector<uint16_t> want(px), got(px, 0xdead);
    const uint32_t sw = flat_box(in.data(), want.data(), rows);
    ASSERT_EQ(rtl::flat_box(in.data(), got.data(), rows), sw) << "rows=" << rows;
    ASSERT_EQ(got, want) << "rows=" << rows;
    const uint64_t cycles = rtl::flat_box_cycles();
    EXPECT_LE(cycles, flatBound(s, f, px)) << "rows=" << rows << ": " << cycles;
  }
}

// Two row bases computed before the inner loop (rows r and r + 1), carried
// into the next row by the copy of the outer loop's header code.
TEST(CosimFlatten, RowBasesAdvanceEveryRow) {
  const nlohmann::json s = stats(FLAT_NEXT_ROW_STATS);
  ASSERT_TRUE(flatten(s, "diff_rows").value("flattened", false)) << s.dump();
  const LoopFigures f = loop(s, "diff_rows");
  ASSERT_TRUE(f.found && f.pipelined) << f.reason;
  EXPECT_EQ(f.ii, 2) << f.reason;  // two reads of `in` per pixel on one port
  EXPECT_NE(f.reason.find("'in' has 2 accesses"), std::string::npos) << f.reason;
  std::mt19937 rng(84);
  for (int rows : {1, 2, 5, 9}) {
    const size_t px = size_t(rows) * kFlatCols;
    std::vector<int16_t> in(px + kFlatCols), want(px), got(px, 0x7777);
    for (int16_t& v : in) v = int16_t(rng() % 2001) - 1000;
    const int32_t sw = flat_next_row(in.data(), want.data(), rows);
    ASSERT_EQ(rtl::flat_next_row(in.data(), got.data(), rows), sw) << "rows=" << rows;
    ASSERT_EQ(got, want) << "rows=" << rows;
    EXPECT_LE(rtl::flat_next_row_cycles(), flatBound(s, f, px)) << "rows=" << rows;
  }
}

TEST(CosimFlatten, NestsThatAreNotPerfectStayNestedAndSayWhy) {
  const nlohmann::json s = stats(FLAT_REJECTS_STATS);
  const nlohmann::json a = flatten(s, "store_between"), b = flatten(s, "runtime_cols");
  ASSERT_FALSE(a.empty() || b.empty()) << s.dump();
  EXPECT_FALSE(a.value("flattened", true));
  EXPECT_NE(a.value("reason", "").find("between the loops"), std::string::npos) << a.dump();
  EXPECT_FALSE(b.value("flattened", true));
  EXPECT_NE(b.value("reason", "").find("trip count is not a compile-time constant"),
            std::string::npos)
      << b.dump();
  const LoopFigures f = loop(s, "store_between");
  ASSERT_TRUE(f.found);
  EXPECT_FALSE(f.pipelined);
  EXPECT_NE(f.reason.find("nested loop"), std::string::npos) << f.reason;
  std::mt19937 rng(83);
  for (auto [rows, cols] : {std::pair{1, 8}, std::pair{3, 5}, std::pair{6, 13}, std::pair{2, 0}}) {
    const size_t px = size_t(rows) * size_t(std::max(cols, 8));
    std::vector<int16_t> in(px);
    for (int16_t& v : in) v = int16_t(rng());
    std::vector<int32_t> want(static_cast<size_t>(rows)), got(static_cast<size_t>(rows), -1);
    const int32_t sw = flat_rejects(in.data(), want.data(), rows, cols);
    ASSERT_EQ(rtl::flat_rejects(in.data(), got.data(), rows, cols), sw) << rows << "x" << cols;
    ASSERT_EQ(got, want) << rows << "x" << cols;
  }
}

}  // namespace
