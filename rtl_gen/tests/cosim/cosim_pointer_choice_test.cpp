// Co-simulation of the accesses through a choice of arrays (issue 23, items
// 1-3): one of two arrays read or written, a pointer walk's exit value, a
// static read cursor; each bit-exact against its native build.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "pointer_walk_exit_rtl.h"
#include "read_cursor_rtl.h"
#include "two_array_read_rtl.h"

namespace {

TEST(CosimPointerChoice, TwoArrayRead) {
  std::mt19937 rng(231);
  for (int32_t mode : {0, 1, 5, -3, 1000}) {
    for (int n : {0, 1, 16, 40}) {
      std::vector<int32_t> pa(40), pb(40), want(40, -1), got(40, -1);
      for (size_t i = 0; i < pa.size(); ++i) {
        pa[i] = int32_t(rng() % 2001) - 1000;
        pb[i] = int32_t(rng() % 2001) - 1000;
      }
      const int32_t w = two_array_read(pa.data(), pb.data(), want.data(), mode, n);
      const int32_t g = rtl::two_array_read(pa.data(), pb.data(), got.data(), mode, n);
      ASSERT_EQ(g, w) << "mode " << mode << " n " << n;
      ASSERT_EQ(got, want) << "mode " << mode << " n " << n;
    }
  }
}

TEST(CosimPointerChoice, PointerWalkExit) {
  for (uint32_t e : {0u, 1u, 2u, 31u, 63u, 64u, 100u, 0xffffffffu}) {
    const uint32_t v = 0x12345678u ^ e;
    ASSERT_EQ(rtl::pointer_walk_exit(e, v), pointer_walk_exit(e, v)) << "e " << e;
  }
}

TEST(CosimPointerChoice, ReadCursor) {
  std::mt19937 rng(233);
  std::vector<uint8_t> in(64);
  for (uint8_t& x : in) x = uint8_t(rng());
  for (uint32_t n : {0u, 1u, 2u, 33u, 63u, 64u}) {
    ASSERT_EQ(rtl::read_cursor(in.data(), n), read_cursor(in.data(), n)) << "n " << n;
  }
}

}  // namespace
