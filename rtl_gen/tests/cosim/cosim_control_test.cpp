// Co-simulation of the control-flow coverage kernels (if/else, switch, loop
// nests, data-dependent exits, inlined calls, sorting), bit-exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "early_exit_rtl.h"
#include "if_else_rtl.h"
#include "inlined_calls_rtl.h"
#include "nested_loops_rtl.h"
#include "sat_clamp_rtl.h"
#include "sort_search_rtl.h"
#include "switch_case_rtl.h"

namespace {

TEST(CosimControl, IfElse) {
  std::mt19937 rng(11);
  for (int i = 0; i < 400; ++i) {
    int32_t a = int32_t(rng() % 200) - 100, b = int32_t(rng() % 200) - 100,
            c = int32_t(rng() % 1000) - 500;
    if (i % 10 == 0) b = a;
    ASSERT_EQ(rtl::if_else(a, b, c), if_else(a, b, c)) << a << " " << b << " " << c;
  }
}

TEST(CosimControl, SwitchCase) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 10; ++trial) {
    int n = int(rng() % 60);
    std::vector<uint8_t> ops(64);
    std::vector<int32_t> args(64);
    for (int i = 0; i < 64; ++i) {
      ops[size_t(i)] = uint8_t(rng());
      args[size_t(i)] = int32_t(rng());
    }
    ASSERT_EQ(rtl::switch_case(ops.data(), args.data(), n), switch_case(ops.data(), args.data(), n))
        << "trial " << trial;
  }
}

TEST(CosimControl, NestedLoops) {
  std::mt19937 rng(13);
  int16_t a[6][6], b[6][6];
  int32_t got[6][6], want[6][6];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      a[i][j] = int16_t(rng());
      b[i][j] = int16_t(rng());
    }
  nested_loops(a, b, want);
  rtl::nested_loops(a, b, got);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) ASSERT_EQ(got[i][j], want[i][j]) << "c[" << i << "][" << j << "]";
  std::printf("nested_loops: %llu cycles for a 6x6x6 multiply\n",
              (unsigned long long)rtl::nested_loops_cycles());
}

TEST(CosimControl, EarlyExit) {
  std::mt19937 rng(14);
  for (int trial = 0; trial < 40; ++trial) {
    int n = int(rng() % 50);
    std::vector<int32_t> d(50);
    for (int32_t& v : d) v = int32_t(rng() % 100);
    if (trial % 4 == 1) d[size_t(rng() % 50)] = 5000000;
    int32_t key = (trial % 3 == 0 && n > 0) ? d[size_t(rng() % size_t(n))] : int32_t(rng() % 120);
    ASSERT_EQ(rtl::early_exit(d.data(), n, key), early_exit(d.data(), n, key)) << "trial " << trial;
  }
}

TEST(CosimControl, InlinedCalls) {
  std::mt19937 rng(15);
  std::vector<uint32_t> v(33);
  for (uint32_t& x : v) x = rng();
  for (int n : {0, 1, 7, 33})
    ASSERT_EQ(rtl::inlined_calls(v.data(), n), inlined_calls(v.data(), n)) << "n=" << n;
}

TEST(CosimControl, SortSearch) {
  std::mt19937 rng(16);
  for (int trial = 0; trial < 6; ++trial) {
    int n = int(rng() % 30) + 1, m = 12;
    std::vector<int32_t> v(static_cast<size_t>(n)), keys(static_cast<size_t>(m)),
        pos_got(static_cast<size_t>(m)), pos_want(static_cast<size_t>(m));
    for (int32_t& x : v) x = int32_t(rng() % 64) - 32;
    for (int32_t& k : keys) k = int32_t(rng() % 64) - 32;
    std::vector<int32_t> v_got = v, v_want = v;
    int32_t hw = sort_search(v_want.data(), n, keys.data(), pos_want.data(), m);
    int32_t hg = rtl::sort_search(v_got.data(), n, keys.data(), pos_got.data(), m);
    ASSERT_EQ(hg, hw);
    ASSERT_EQ(v_got, v_want);
    ASSERT_EQ(pos_got, pos_want);
    ASSERT_TRUE(std::is_sorted(v_got.begin(), v_got.end()));
  }
}

TEST(CosimControl, SatClamp) {
  std::mt19937 rng(17);
  constexpr int n = 200;
  std::vector<int32_t> in(n);
  std::vector<uint8_t> got(n), want(n);
  for (int32_t& x : in) x = int32_t(rng() % 100000) - 30000;
  for (int32_t gain : {1, 7, 256, -3, 100000}) {
    sat_clamp(in.data(), want.data(), n, gain);
    rtl::sat_clamp(in.data(), got.data(), n, gain);
    ASSERT_EQ(got, want) << "gain " << gain;
  }
}

}  // namespace
