// Co-simulation of the shapes that used to be miscompiled or rejected:
// a local struct of mixed-width fields, values wider than 64 bits passed
// through memory by the ABI, and overlapping memmove. Bit-exact against the
// native build.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "mem_move_rtl.h"
#include "mixed_struct_rtl.h"
#include "struct_copy_rtl.h"
#include "struct_param_rtl.h"
#include "wide_bitint_rtl.h"

namespace {

TEST(CosimRegress, MixedStructKeepsWideFields) {
  std::mt19937 rng(61);
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<uint16_t> in(18);
    for (uint16_t& v : in) v = uint16_t(trial == 0 ? 0xfff * (&v - in.data() & 1) : rng() & 0xfff);
    int32_t want[2], got[2];
    const int64_t rw = mixed_struct(in.data(), want);
    const int64_t rg = rtl::mixed_struct(in.data(), got);
    ASSERT_EQ(rg, rw) << "trial " << trial;
    ASSERT_EQ(got[0], want[0]) << "trial " << trial;
    ASSERT_EQ(got[1], want[1]) << "trial " << trial;
    // The sums need more than 16 bits (a 16-bit bank would truncate them).
    if (trial == 0) EXPECT_GT(want[1], 1 << 16);
  }
}

TEST(CosimRegress, WideBitIntTemporaries) {
  std::mt19937_64 rng(62);
  std::vector<int64_t> a, b;
  const int64_t edge[] = {0,
                          1,
                          -1,
                          std::numeric_limits<int64_t>::max(),
                          std::numeric_limits<int64_t>::min(),
                          1 << 14,
                          -(1 << 14),
                          12345678901234LL};
  for (int64_t x : edge)
    for (int64_t y : edge) a.push_back(x), b.push_back(y);
  for (int i = 0; i < 36; ++i) {
    a.push_back(int64_t(rng()) >> (rng() % 40));
    b.push_back(int64_t(rng()) >> (rng() % 40));
  }
  const int n = int(a.size());
  std::vector<int64_t> want(size_t(4 * n)), got(size_t(4 * n));
  wide_bitint(a.data(), b.data(), want.data(), n);
  rtl::wide_bitint(a.data(), b.data(), got.data(), n);
  for (int i = 0; i < 4 * n; ++i) {
    ASSERT_EQ(got[size_t(i)], want[size_t(i)])
        << "element " << i / 4 << " result " << i % 4 << " a=" << a[size_t(i / 4)]
        << " b=" << b[size_t(i / 4)];
  }
}

TEST(CosimRegress, MemmoveOverlapsBothWays) {
  std::mt19937 rng(63);
  struct Case {
    int from, to, len;
  };
  const Case cases[] = {{0, 1, 20}, {1, 0, 20}, {0, 5, 15}, {7, 2, 18},
                        {3, 3, 10}, {0, 19, 1}, {10, 0, 0}, {2, 9, 12}};
  for (const Case& c : cases) {
    std::vector<int32_t> want(32), got(32);
    for (int32_t& v : want) v = int32_t(rng());
    got = want;
    const int32_t rw = mem_move(want.data(), 32, c.from, c.to, c.len);
    const int32_t rg = rtl::mem_move(got.data(), 32, c.from, c.to, c.len);
    ASSERT_EQ(rg, rw) << "from " << c.from << " to " << c.to << " len " << c.len;
    ASSERT_EQ(got, want) << "from " << c.from << " to " << c.to << " len " << c.len;
  }
}

// A local copy of a struct inside a pointer parameter, partly rewritten
// through a call and copied back: every word of the new slot (the fields
// the call writes and those that carry over) equals the native result.
TEST(CosimRegress, StructCopyThroughPointer) {
  std::mt19937_64 rng(64);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int trial = 0; trial < 4; ++trial) {
    CopyWindow want{};
    want.n = 1 + trial % 3;
    want.tag = int32_t(rng() & 0xffff);
    for (CopyState& s : want.x) {
      for (double& d : s.R) d = u(rng);
      for (int k = 0; k < 3; ++k)
        s.v[k] = u(rng), s.p[k] = u(rng), s.bg[k] = u(rng), s.ba[k] = u(rng);
      s.id[0] = int32_t(rng()), s.id[1] = int32_t(rng());
    }
    CopyWindow got = want;
    const double dt = 0.005 * (trial + 1);
    const int32_t rw = struct_copy(&want, &dt);
    const int32_t rg = rtl::struct_copy(&got, &dt);
    ASSERT_EQ(rg, rw) << "trial " << trial;
    ASSERT_EQ(got.n, want.n) << "trial " << trial;
    for (int s = 0; s < 4; ++s) {
      const auto* a = reinterpret_cast<const uint64_t*>(&got.x[s]);
      const auto* b = reinterpret_cast<const uint64_t*>(&want.x[s]);
      for (size_t k = 0; k < sizeof(CopyState) / 8; ++k)
        ASSERT_EQ(a[k], b[k]) << "trial " << trial << " slot " << s << " word " << k;
    }
  }
}

// A struct of bool/int/double arrays and scalars behind one pointer
// parameter, read and written (one port per field): every byte of the
// struct and the result equal the native build's.
TEST(CosimRegress, StructParamPortPerField) {
  std::mt19937_64 rng(65);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 4; ++trial) {
    MixSystem want;
    std::memset(&want, 0, sizeof want);  // padding bytes compared too
    for (bool& t : want.touched) t = (rng() & 3) == 0;
    want.count = int32_t(rng() % 5);
    for (double& d : want.diag) d = u(rng);
    for (int16_t& c : want.col) c = int16_t(rng());
    want.scale = 0.25 + 0.125 * trial;
    want.flag = uint8_t(rng());
    for (int64_t& b : want.band) b = int64_t(rng());
    MixSystem got;
    std::memcpy(&got, &want, sizeof want);
    const int n = 5 + 7 * trial;
    std::vector<double> in(static_cast<size_t>(n));
    for (double& d : in) d = u(rng);
    const double rw = struct_param(&want, in.data(), n);
    const double rr = rtl::struct_param(&got, in.data(), n);
    uint64_t bw, br;
    std::memcpy(&bw, &rw, 8);
    std::memcpy(&br, &rr, 8);
    ASSERT_EQ(br, bw) << "trial " << trial;
    // Padding included on purpose: both copies were zeroed, the RTL must leave it so.
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    ASSERT_EQ(std::memcmp(&got, &want, sizeof want), 0) << "trial " << trial;
  }
}

}  // namespace
