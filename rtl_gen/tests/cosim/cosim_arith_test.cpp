// Co-simulation of the arithmetic coverage kernels: Verilated RTL against the
// natively compiled kernel on random inputs, bit-exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "arith_mix_rtl.h"
#include "bitint_widths_rtl.h"
#include "bool_logic_rtl.h"
#include "div_rem_rtl.h"
#include "fixed_bits_rtl.h"
#include "fixed_point_rtl.h"
#include "int64_mac_rtl.h"
#include "minmax_bits_rtl.h"
#include "narrow_signed_rtl.h"

namespace {

TEST(CosimArith, ArithMix) {
  std::mt19937 rng(1);
  for (int i = 0; i < 300; ++i) {
    int32_t a = int32_t(rng()), b = int32_t(rng());
    uint32_t c = rng();
    ASSERT_EQ(rtl::arith_mix(a, b, c), arith_mix(a, b, c)) << "a=" << a << " b=" << b << " c=" << c;
  }
  EXPECT_GT(rtl::arith_mix_cycles(), 0u);
}

TEST(CosimArith, DivRem) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 200; ++i) {
    int32_t a = int32_t(rng()), b = int32_t(rng() >> (rng() % 40)) | 1;
    uint32_t c = uint32_t(rng()), d = uint32_t(rng() >> (32 + rng() % 31)) | 2;
    int64_t e = int64_t(rng()), f = int64_t(rng() >> (rng() % 60)) | 1;
    if (i % 7 == 0) f = -f;
    if (i % 5 == 0) b = -b;
    ASSERT_EQ(rtl::div_rem(a, b, c, d, e, f), div_rem(a, b, c, d, e, f))
        << a << "/" << b << " " << c << "/" << d << " " << e << "/" << f;
  }
}

TEST(CosimArith, BitIntWidths) {
  std::mt19937_64 rng(3);
  constexpr int n = 64;
  std::vector<i13> a(n);
  std::vector<u24> b(n);
  std::vector<i130> got(n), want(n);
  for (int i = 0; i < n; ++i) {
    a[i] = i13(int(rng() % 8192) - 4096);
    b[i] = u24(rng() & 0xffffff);
  }
  bitint_widths(a.data(), b.data(), want.data(), n);
  rtl::bitint_widths(a.data(), b.data(), got.data(), n);
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(got[i] == want[i])
        << "element " << i << " a=" << int(a[i]) << " b=" << (unsigned long)b[i]
        << " low64 rtl=" << (unsigned long long)(got[i])
        << " native=" << (unsigned long long)(want[i]);
  }
}

TEST(CosimArith, Int64Mac) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 5; ++trial) {
    int n = int(rng() % 40) + 1;
    std::vector<int64_t> x(static_cast<size_t>(n));
    std::vector<int32_t> y(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      x[size_t(i)] = int64_t(rng());
      y[size_t(i)] = int32_t(rng());
    }
    ASSERT_EQ(rtl::int64_mac(x.data(), y.data(), n), int64_mac(x.data(), y.data(), n)) << "n=" << n;
  }
}

TEST(CosimArith, MinMaxBits) {
  std::mt19937 rng(5);
  constexpr int n = 100;
  std::vector<int32_t> a(n);
  std::vector<uint32_t> b(n), got(n), want(n);
  for (int i = 0; i < n; ++i) {
    a[size_t(i)] = int32_t(rng()) >> (rng() % 32);
    b[size_t(i)] = rng() >> (rng() % 32);
  }
  a[0] = INT32_MIN;
  a[1] = -1;
  b[2] = 0;
  minmax_bits(a.data(), b.data(), want.data(), n);
  rtl::minmax_bits(a.data(), b.data(), got.data(), n);
  EXPECT_EQ(got, want);
}

TEST(CosimArith, NarrowSigned) {
  std::mt19937 rng(6);
  constexpr int n = 120;
  std::vector<int8_t> a(n);
  std::vector<uint8_t> b(n);
  std::vector<int16_t> got(n), want(n);
  for (int i = 0; i < n; ++i) {
    a[size_t(i)] = int8_t(rng());
    b[size_t(i)] = uint8_t(rng());
  }
  int16_t rw = narrow_signed(a.data(), b.data(), want.data(), n);
  int16_t rg = rtl::narrow_signed(a.data(), b.data(), got.data(), n);
  EXPECT_EQ(rg, rw);
  EXPECT_EQ(got, want);
}

TEST(CosimArith, BoolLogic) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    int n = int(rng() % 12) + 1;
    bool flags[12];
    for (bool& f : flags) f = rng() & 1;
    bool a = rng() & 1, b = rng() & 1;
    int32_t x = int32_t(rng() % 2000) - 500;
    ASSERT_EQ(rtl::bool_logic(a, b, x, flags, n), bool_logic(a, b, x, flags, n))
        << "trial " << trial;
  }
}

TEST(CosimArith, FixedPoint) {
  std::mt19937 rng(8);
  constexpr int n = 64;
  std::vector<q4_12> x(n);
  std::vector<q2_14> k(n);
  std::vector<q8_8_sat> yg(n), yw(n);
  std::vector<u6_10> zg(n), zw(n);
  for (int i = 0; i < n; ++i) {
    x[size_t(i)] = q4_12::from_raw(static_cast<q4_12::raw_type>(int16_t(rng())));
    int16_t kr = int16_t(rng());
    if (kr == -24576) kr = 0;  // k = -1.5 would divide by zero below
    k[size_t(i)] = q2_14::from_raw(static_cast<q2_14::raw_type>(kr));
  }
  fixed_point(x.data(), k.data(), yw.data(), zw.data(), n);
  rtl::fixed_point(x.data(), k.data(), yg.data(), zg.data(), n);
  for (int i = 0; i < n; ++i) {
    ASSERT_EQ(int(yg[size_t(i)].raw()), int(yw[size_t(i)].raw()))
        << "y[" << i << "] x=" << x[size_t(i)].to_double();
    ASSERT_EQ(unsigned(zg[size_t(i)].raw()), unsigned(zw[size_t(i)].raw())) << "z[" << i << "]";
  }
}

// range / set_range, normalize at every exponent of its type (so that it
// also stops at the smallest) and shiftl / shiftr: RTL against the native
// build, bit for bit.
TEST(CosimArith, FixedBits) {
  std::mt19937 rng(9);
  constexpr int n = 96;
  std::vector<word16> w(n), sg(n), sw(n);
  std::vector<q4_12> x(n), mg(n), mw(n);
  std::vector<exp5> eg(n), ew(n);
  std::vector<q4_12w> wg(n), ww(n);
  bool fg[n], fw[n];
  for (int i = 0; i < n; ++i) {
    w[size_t(i)] = word16(uint16_t(rng()));
    // Values of every magnitude, zero among them.
    const int16_t r = int16_t(int32_t(rng()) >> (rng() % 17));
    x[size_t(i)] = q4_12::from_raw(static_cast<q4_12::raw_type>(i % 31 == 0 ? 0 : r));
    // Exponents near the minimum (little room) and anywhere.
    const int e = i % 2 == 0 ? int(i % 6) - 16 : int(rng() % 32) - 16;
    eg[size_t(i)] = ew[size_t(i)] = exp5(e);
  }
  fixed_bits(w.data(), x.data(), sw.data(), mw.data(), ew.data(), fw, ww.data(), n);
  rtl::fixed_bits(w.data(), x.data(), sg.data(), mg.data(), eg.data(), fg, wg.data(), n);
  for (int i = 0; i < n; ++i) {
    const size_t k = size_t(i);
    ASSERT_EQ(sg[k].to_int(), sw[k].to_int()) << "swapped[" << i << "] of " << w[k].to_int();
    ASSERT_EQ(int(mg[k].raw()), int(mw[k].raw())) << "mant[" << i << "] x=" << x[k].to_double();
    ASSERT_EQ(eg[k].to_int(), ew[k].to_int()) << "expo[" << i << "] x=" << x[k].to_double();
    ASSERT_EQ(fg[i], fw[i]) << "full[" << i << "]";
    ASSERT_EQ(wg[k].to_int64(), ww[k].to_int64()) << "widened[" << i << "]";
    ASSERT_EQ(wg[k].to_double(), ww[k].to_double()) << "widened[" << i << "]";
  }
  // Both outcomes of normalize occur: fully normalized, and stopped at -16.
  EXPECT_GT(std::count(fw, fw + n, true), 10);
  EXPECT_GT(std::count(fw, fw + n, false), 10);
  // The native results themselves, against the definitions.
  for (int i = 0; i < n; ++i) {
    const size_t k = size_t(i);
    const unsigned v = unsigned(w[k].to_int());
    EXPECT_EQ(unsigned(sw[k].to_int()), ((v & 0xffu) << 8) | (v >> 8)) << "swapped[" << i << "]";
    const double want = x[k].to_double() + std::floor(x[k].to_double() * 64.0) / 64.0;
    EXPECT_EQ(ww[k].to_double(), want) << "widened[" << i << "]";
  }
}

}  // namespace
