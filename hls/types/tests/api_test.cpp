// The rest of the interface: printing, constexpr use, trivially copyable
// storage, bit access on fixed values, shifts of fixed values, min/max.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <type_traits>

#include "navion/types/fixed.h"
#include "navion/types/io.h"
#include "reference.h"

namespace navion {
namespace {

static_assert(std::is_trivially_copyable_v<fixed<24, 8>>);
static_assert(std::is_trivially_copyable_v<integer<130>>);
static_assert(std::is_trivially_default_constructible_v<fixed<24, 8>>);
static_assert(sizeof(fixed<16, 8>) <= 8);

// Everything but the conversions to double is usable in constant
// expressions.
constexpr fixed<16, 8> kHalf = 0.5;
constexpr auto kProd = kHalf * fixed<12, 4>(3);
static_assert(kProd == fixed<8, 4>(1.5));
static_assert(fixed<8, 4, true, RND>(fixed<10, 4>(1.046875)).raw() == 17);
static_assert((integer<8>(100) * integer<8>(100)).to_int64() == 10000);
static_assert((integer<12>(-7) % 3).to_int() == -1);

TEST(Api, PrintsTheExactDecimalValue) {
  std::ostringstream os;
  os << fixed<8, 4>(-2.375) << " " << fixed<8, 4, false>(15.9375) << " " << integer<70>(-123456789)
     << " " << fixed<4, 8>(-64) << " " << fixed<6, -2>(0.015625) << " "
     << fixed<130, 2>(std::ldexp(1.0, -20));
  EXPECT_EQ(os.str(), "-2.375 15.9375 -123456789 -64 0.015625 0.00000095367431640625");
}

TEST(Api, FixedBitAccessAndSlices) {
  fixed<8, 4> x = 0;
  x[7] = true;  // the sign bit
  EXPECT_EQ(x.to_double(), -8.0);
  x.set_slc(0, integer<4, false>(0xf));
  EXPECT_EQ(x.to_double(), -8.0 + 0.9375);
  EXPECT_EQ(x.slc<4>(0).to_int(), -1);  // slices of a signed value are signed
  EXPECT_EQ((fixed<8, 4, false>(x).slc<4>(0).to_int()), 15);
}

TEST(Api, ShiftsKeepTheType) {
  const fixed<8, 4> a = 1.25;
  static_assert(std::is_same_v<decltype(a << 2), fixed<8, 4>>);
  EXPECT_EQ((a << 2).to_double(), 5.0);
  EXPECT_EQ((a << 3).to_double(), -6.0);   // 10.0 wrapped, not saturated
  EXPECT_EQ((a >> 3).to_double(), 0.125);  // bits fall off, not rounded
  fixed<8, 4, true, RND, SAT> s = 7.5;
  s <<= 1;
  EXPECT_EQ(s.to_double(), -1.0);  // shifts ignore Q and O, as ac_fixed
}

TEST(Api, MinMaxAndConversions) {
  EXPECT_EQ((fixed<8, 4>::max().to_double()), 7.9375);
  EXPECT_EQ((fixed<8, 4>::min().to_double()), -8.0);
  EXPECT_EQ((fixed<8, 4, false>::max().to_double()), 15.9375);
  EXPECT_EQ((integer<1, true>::min().to_int()), -1);
  EXPECT_EQ((fixed<8, 4>(-2.5).to_int()), -3);  // floor
  EXPECT_EQ((fixed<70, 68>(-3.75).to_int64()), -4);
  EXPECT_EQ((fixed<8, 10>(-512).to_int()), -512);
  EXPECT_NEAR((fixed<24, 2>(0.1).to_float()), 0.1f, std::ldexp(1.0, -22));  // TRN: below by < 1 LSB
}

// to_int, to_uint, to_long, to_ulong, to_int64, to_uint64: the floor of the
// value, wrapped to the result's width.
template <int W, int I, bool S>
void expect_cpp_conversions() {
  using T = fixed<W, I, S>;
  for (int k = 0; k < (1 << W); ++k) {
    const T x = T::from_raw(detail::cast<W, S>(k));
    const mpz_class fl = testref::floor_q(testref::value_of(x));
    auto wrap = [&](int n, bool s) {
      mpz_class m;
      mpz_fdiv_r_2exp(m.get_mpz_t(), fl.get_mpz_t(), static_cast<unsigned>(n));
      if (s && m >= testref::pow2(n - 1)) m -= testref::pow2(n);
      return m;
    };
    EXPECT_EQ(mpz_class(x.to_int()), wrap(32, true)) << testref::describe<T>() << " " << x;
    EXPECT_EQ(mpz_class(x.to_uint()), wrap(32, false)) << x;
    EXPECT_EQ(mpz_class(x.to_long()), wrap(64, true)) << x;
    EXPECT_EQ(mpz_class(x.to_ulong()), wrap(64, false)) << x;
    EXPECT_EQ(mpz_class(static_cast<long>(x.to_int64())), wrap(64, true)) << x;
    EXPECT_EQ(mpz_class(static_cast<unsigned long>(x.to_uint64())), wrap(64, false)) << x;
  }
}

TEST(Api, ConversionsToCppIntegers) {
  expect_cpp_conversions<6, 3, true>();
  expect_cpp_conversions<6, 3, false>();
  expect_cpp_conversions<5, -2, true>();
  expect_cpp_conversions<5, 40, true>();   // LSB 2^35: to_int wraps to 0
  expect_cpp_conversions<4, 66, false>();  // LSB 2^62
  EXPECT_EQ((fixed<8, 4>(-2.5).to_uint64()), static_cast<std::uint64_t>(-3));
  EXPECT_EQ((fixed<8, 4>(-0.5).to_uint()), 0xffffffffu);
}

}  // namespace
}  // namespace navion
