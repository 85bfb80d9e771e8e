// Co-simulation of division and remainder by constants (multiply-high,
// div_by_constant.h): 23 quotients and remainders of 8- to 64-bit operands,
// against the host CPU's division (the native build), on edge and random
// values; no divider is left in the Verilog.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <vector>

#include "div_const_rtl.h"

namespace {

TEST(CosimDivConst, MatchesTheHostOnEdgesAndRandomValues) {
  const std::vector<int64_t> edges = {0,
                                      1,
                                      -1,
                                      2,
                                      -2,
                                      3,
                                      -3,
                                      6,
                                      -7,
                                      999,
                                      -1000,
                                      65537,
                                      std::numeric_limits<int32_t>::max(),
                                      std::numeric_limits<int32_t>::min(),
                                      std::numeric_limits<int64_t>::max(),
                                      std::numeric_limits<int64_t>::min(),
                                      int64_t(0xfffffffb),
                                      int64_t(0x80000001)};
  std::mt19937_64 rng(2307);
  int checked = 0;
  auto check = [&](uint64_t v) {
    const auto sa = int32_t(v);
    const auto sc = int64_t(v);
    const auto ub = uint32_t(v >> 3 | v << 61);
    const auto se = int16_t(v >> 17);
    const uint64_t ud = v * 0x9e3779b97f4a7c15u;
    const auto uf = uint8_t(v >> 40);
    ASSERT_EQ(rtl::div_const(sa, ub, sc, ud, se, uf), div_const(sa, ub, sc, ud, se, uf))
        << "v = " << v << " (" << int64_t(v) << ")";
    ++checked;
  };
  for (int64_t e : edges) check(uint64_t(e));
  for (int i = 0; i < 3000; ++i) check(rng() >> (rng() % 64));
  EXPECT_EQ(checked, int(edges.size()) + 3000);
}

}  // namespace
