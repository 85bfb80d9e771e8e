// The rest of the interface: printing (in every base), constexpr use,
// trivially copyable storage, bit access on fixed values, shifts of fixed
// values, min/max and the special values, conversions to C++ integers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <random>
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

// to_string(x, base): the W-bit pattern read as unsigned, split at the
// binary point: max(I, 1) integer bits and W - I fraction bits, in whole
// digits (zero-padded: integer digits above, fraction digits below).
template <class T>
std::string pattern_string(const T& x, base_mode base) {
  const int b = base == BIN ? 1 : (base == OCT ? 3 : 4);
  const int F = T::f_width, Ii = std::max(T::i_width, 1);
  mpz_class u;  // the pattern, unsigned
  mpz_fdiv_r_2exp(u.get_mpz_t(), testref::raw_of(x).get_mpz_t(), T::width);
  auto digits = [&](mpz_class v, int n) {
    std::string d = v.get_str(static_cast<int>(base));
    for (char& c : d) c = static_cast<char>(std::toupper(c));
    return std::string(static_cast<std::size_t>(n) - d.size(), '0') + d;
  };
  const int nd = (Ii + b - 1) / b, nf = F > 0 ? (F + b - 1) / b : 0;
  // u * 2^(b * nf - F): integer digits above b * nf fraction-digit bits.
  mpz_class all = F > 0 ? testref::scale2(mpq_class(u), b * nf - F).get_num()
                        : testref::scale2(mpq_class(u), -F).get_num();
  mpz_class ip, fp;
  mpz_fdiv_q_2exp(ip.get_mpz_t(), all.get_mpz_t(), static_cast<unsigned>(b * nf));
  mpz_fdiv_r_2exp(fp.get_mpz_t(), all.get_mpz_t(), static_cast<unsigned>(b * nf));
  mpz_fdiv_r_2exp(ip.get_mpz_t(), ip.get_mpz_t(), static_cast<unsigned>(b * nd));
  std::string s = base == BIN ? "0b" : (base == OCT ? "0o" : "0x");
  s += digits(ip, nd);
  if (F > 0) s += "." + digits(fp, nf);
  return s;
}

template <class T>
void expect_patterns() {
  const int n = T::width <= 8 ? 1 << T::width : 300;
  std::mt19937_64 rng(T::width);
  for (int k = 0; k < n; ++k) {
    const T x = T::width <= 8 ? T::from_raw(detail::cast<T::width, T::sign>(k))
                              : testref::random_fixed<T>(rng);
    for (base_mode b : {BIN, OCT, HEX}) {
      ASSERT_EQ(to_string(x, b), pattern_string(x, b)) << testref::describe<T>() << " " << x;
    }
    ASSERT_EQ(to_string(x, DEC), to_string(x));
  }
}

TEST(Api, PrintsThePatternInOtherBases) {
  expect_patterns<fixed<8, 4>>();
  expect_patterns<fixed<7, 3, false>>();
  expect_patterns<fixed<6, -2>>();
  expect_patterns<fixed<5, 9, false>>();
  expect_patterns<fixed<1, 1>>();
  expect_patterns<integer<8>>();
  expect_patterns<integer<70, false>>();
  expect_patterns<fixed<100, 37>>();
  EXPECT_EQ(to_string(fixed<8, 4>(-2.375), HEX), "0xD.A");
  EXPECT_EQ(to_string(fixed<8, 4>(-2.375), BIN), "0b1101.1010");
  EXPECT_EQ(to_string(integer<8>(-2), HEX), "0xFE");
  EXPECT_EQ(to_string(integer<10>(-1), HEX), "0x3FF");
  EXPECT_EQ(to_string(integer<8, false>(255), OCT), "0o377");
  std::ostringstream os;
  os << std::hex << integer<12, false>(0xabc) << " " << fixed<8, 4>(1.25) << std::oct << " "
     << integer<6>(-1) << std::dec << " " << fixed<8, 4>(1.25);
  EXPECT_EQ(os.str(), "0xABC 0x1.4 0o77 1.25");
}

// ac_types' set_val<AC_VAL_...> values under every mode.
template <int W, int I, bool S>
void expect_special_values() {
  testref::for_all_modes([&](auto qc, auto oc) {
    using T = fixed<W, I, S, decltype(qc)::value, decltype(oc)::value>;
    constexpr o_mode O = decltype(oc)::value;
    constexpr bool sym = O == SAT_SYM && S;
    using testref::raw_of;
    EXPECT_EQ(raw_of(T::template value<VAL_0>()), 0);
    EXPECT_EQ(T::template value<VAL_MAX>(), T::max());
    EXPECT_EQ(raw_of(T::template value<VAL_QUANTUM>()), S && W == 1 ? -1 : 1);  // the pattern 1
    const T lo = T::template value<VAL_MIN>();
    const mpz_class want_lo = sym ? mpz_class(-raw_of(T::max())) : raw_of(T::min());
    EXPECT_EQ(raw_of(lo), want_lo) << testref::describe<T>();
    // It is what a conversion of a value far below the range produces.
    if constexpr (O == SAT || O == SAT_SYM) {
      EXPECT_EQ(lo, T(-1e300));
    }
    T x{};
    EXPECT_EQ(x.template set_val<VAL_MIN>(), lo);
    EXPECT_EQ(raw_of(x.template set_val<VAL_QUANTUM>()), raw_of(T::template value<VAL_QUANTUM>()));
  });
}

TEST(Api, SpecialValues) {
  expect_special_values<8, 4, true>();
  expect_special_values<8, 4, false>();
  expect_special_values<1, 1, true>();
  expect_special_values<70, 3, true>();
  EXPECT_EQ((fixed<8, 4, true, TRN, SAT_SYM>::value<VAL_MIN>().to_double()), -7.9375);
  EXPECT_EQ((fixed<1, 1, true, TRN, SAT_SYM>::value<VAL_MIN>().to_double()), 0.0);
  EXPECT_EQ((fixed<8, 4>::value<VAL_QUANTUM>().to_double()), 0.0625);
  static_assert(std::is_same_v<decltype(integer<8>::value<VAL_MAX>()), integer<8>>);
  integer<8> i;
  EXPECT_EQ(i.set_val<VAL_MIN>().to_int(), -128);
  static_assert(fixed<12, 4>::length() == 12 && integer<70>{}.length() == 70);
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

// integer<W <= 64> converts implicitly to long long (signed) or unsigned
// long long (unsigned), as ac_int; wider integers and fixed values do not,
// and mixed expressions keep the library's own operators.
static_assert(std::is_convertible_v<integer<64, true>, long long>);
static_assert(std::is_convertible_v<integer<1, false>, unsigned long long>);
static_assert(!std::is_convertible_v<integer<65, true>, long long>);
static_assert(!std::is_convertible_v<integer<65, false>, unsigned long long>);
static_assert(!std::is_convertible_v<fixed<16, 16, true>, long long>);
static_assert(std::is_same_v<decltype(integer<8>(1) + 1), integer<33, true>>);
static_assert(std::is_same_v<decltype(integer<8>(1) * integer<8, false>(1)), integer<16, true>>);
static_assert(std::is_same_v<decltype(integer<8>(1) < 2.5), bool>);

TEST(Api, IntegersUpTo64BitsConvertToLongLong) {
  for (int v = -128; v < 128; ++v) {
    const long long got = integer<8>(v);
    EXPECT_EQ(got, v);
    const unsigned long long ugot = integer<8, false>(v);
    EXPECT_EQ(ugot, static_cast<unsigned long long>(v & 0xff));
  }
  const long long lo = integer<64>::min();
  EXPECT_EQ(lo, std::numeric_limits<long long>::min());
  const unsigned long long hi = integer<64, false>::max();
  EXPECT_EQ(hi, std::numeric_limits<unsigned long long>::max());
  int table[8] = {0, 10, 20, 30, 40, 50, 60, 70};
  EXPECT_EQ((table[integer<3, false>(6)]), 60);  // an index, as with ac_int
  EXPECT_EQ((integer<8>(-3) + 1).to_int(), -2);
}

}  // namespace
}  // namespace navion
