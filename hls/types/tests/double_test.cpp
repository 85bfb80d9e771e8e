// Conversions between fixed and double: every double converts exactly as
// its rational value would (checked against GMP under all 32 modes, with
// ties, subnormals and huge values), NaN and infinities as documented, and
// to_double is the nearest double, ties to even.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::convert_ref;
using testref::for_all_modes;
using testref::raw_of;
using testref::value_of;

// Doubles around the scale of a format: random mantissas, exponents over
// the format's range and beyond, exact ties at the LSB, and the edges.
std::vector<double> probe_doubles(int W, int I, std::mt19937_64& rng) {
  std::vector<double> v = {0.0,     -0.0,     DBL_MIN, -DBL_MIN, DBL_TRUE_MIN, -DBL_TRUE_MIN,
                           DBL_MAX, -DBL_MAX, 1.0,     -1.0,     0.5,          -0.5};
  const int F = W - I;
  std::uniform_int_distribution<int> e(-F - 8, I + 8);
  for (int k = 0; k < 600; ++k) {
    const double m = std::ldexp(static_cast<double>(rng() >> 11), -53);  // [0, 1)
    const double x = std::ldexp(1.0 + m, e(rng));
    v.push_back((rng() & 1) ? -x : x);
    // A tie: an integer number of LSBs plus half an LSB.
    const double t = std::ldexp(static_cast<double>(static_cast<int>(rng() % 64) - 32) + 0.5, -F);
    v.push_back(t);
  }
  return v;
}

template <int W, int I, bool S>
void expect_from_double() {
  std::mt19937_64 rng(W * 1000 + I);
  const std::vector<double> xs = probe_doubles(W, I, rng);
  long bad = 0;
  std::string first;
  for_all_modes([&](auto qc, auto oc) {
    using T = fixed<W, I, S, decltype(qc)::value, decltype(oc)::value>;
    for (double x : xs) {
      const T y = x;
      const mpz_class want = convert_ref(mpq_class(x), W, I, S, qc.value, oc.value);
      if (raw_of(y) != want && bad++ == 0) {
        first = testref::describe<T>() + " from " + std::to_string(x) + " (" +
                mpq_class(x).get_str() + "): got raw " + raw_of(y).get_str() + ", want " +
                want.get_str();
      }
    }
  });
  EXPECT_EQ(bad, 0) << bad << " wrong conversions; first: " << first;
}

TEST(FromDouble, SmallFormats) {
  expect_from_double<8, 4, true>();
  expect_from_double<8, 4, false>();
  expect_from_double<6, -3, true>();
  expect_from_double<6, 12, false>();
}
TEST(FromDouble, WideFormats) {
  expect_from_double<40, 20, true>();
  expect_from_double<70, 35, true>();
  expect_from_double<130, 64, true>();
  expect_from_double<130, 64, false>();
}

TEST(FromDouble, NanAndInfinity) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using W = fixed<8, 4, true, TRN, WRAP>;
  using S = fixed<8, 4, true, TRN, SAT>;
  using Z = fixed<8, 4, true, TRN, SAT_ZERO>;
  using Y = fixed<8, 4, true, TRN, SAT_SYM>;
  for (auto v : {W(nan).to_double(), S(nan).to_double(), Z(nan).to_double(), Y(nan).to_double()})
    EXPECT_EQ(v, 0.0);
  EXPECT_EQ(W(inf), W::max());
  EXPECT_EQ(W(-inf), W::min());
  EXPECT_EQ(S(inf), S::max());
  EXPECT_EQ(S(-inf), S::min());
  EXPECT_EQ(Z(inf).to_double(), 0.0);
  EXPECT_EQ(Y(-inf).to_double(), -Y::max().to_double());
  EXPECT_EQ((fixed<8, 4, false, TRN, SAT>(-inf).to_double()), 0.0);
}

// d is the double nearest to x, ties to even (x exact, d normal).
bool is_nearest_even(const mpq_class& x, double d) {
  const mpq_class err = abs(x - mpq_class(d));
  for (double n : {std::nextafter(d, -INFINITY), std::nextafter(d, INFINITY)}) {
    const mpq_class e2 = abs(x - mpq_class(n));
    if (e2 < err) return false;
    if (e2 == err) {  // a tie: d must have an even significand
      int e;
      const double m = std::frexp(d, &e);
      const auto sig = static_cast<std::int64_t>(std::ldexp(std::fabs(m), 53));
      if (sig & 1) return false;
    }
  }
  return true;
}

template <int W, int I, bool S>
void expect_to_double(int samples) {
  using T = fixed<W, I, S>;
  std::mt19937_64 rng(W + 7 * I);
  long bad = 0;
  std::string first;
  for (int k = 0; k < samples; ++k) {
    T x = testref::random_fixed<T>(rng);
    // Short patterns too, so that values with few significant bits and
    // exact ties at 53 bits occur.
    if (k % 3 == 1) x = x >> (static_cast<int>(rng() % W));
    if (k % 3 == 2)
      x = T::from_raw(detail::cast<W, S>((x >> (W > 60 ? W - 60 : 0)).raw()))
          << static_cast<int>(rng() % 8);
    const double d = x.to_double();
    const mpq_class v = value_of(x);
    const bool ok = (v == 0) ? d == 0.0 : (std::fabs(d) >= DBL_MIN ? is_nearest_even(v, d) : true);
    if (!ok && bad++ == 0)
      first = testref::describe<T>() + " value " + v.get_str() + " -> " + std::to_string(d);
  }
  EXPECT_EQ(bad, 0) << bad << " wrong conversions; first: " << first;
}

TEST(ToDouble, NearestTiesToEven) {
  expect_to_double<8, 4, true>(2000);
  expect_to_double<53, 10, true>(5000);
  expect_to_double<64, 0, false>(5000);
  expect_to_double<64, 70, true>(5000);
  expect_to_double<100, 50, true>(5000);
  expect_to_double<128, -10, false>(5000);
  expect_to_double<200, 100, true>(3000);
}

TEST(ToDouble, RoundTripOfRepresentableValues) {
  // A double with at most W significant bits at the right scale survives.
  EXPECT_EQ((fixed<64, 32>(-12345.678955078125).to_double()), -12345.678955078125);
  EXPECT_EQ((fixed<130, 64>(1.0e18).to_double()), 1.0e18);
  EXPECT_EQ((fixed<16, 1, false>(0.75).to_double()), 0.75);
}

// Comparisons with doubles are exact: a value against doubles at, just
// beside and between its neighbours, far outside the range, subnormal,
// infinite and NaN (unordered: only != holds), in both operand orders.
template <class T>
void check_compare(const T& x, double d, long& bad, std::string& first) {
  const mpq_class v = value_of(x);
  const bool nan = std::isnan(d);
  bool lt = false, eq = false, gt = false;
  if (!nan && std::isinf(d)) {
    lt = d > 0;
    gt = d < 0;
  } else if (!nan) {
    const mpq_class q(d);
    lt = v < q;
    eq = v == q;
    gt = v > q;
  }
  const bool ok = (x == d) == eq && (x != d) == !eq && (x < d) == lt && (x <= d) == (lt || eq) &&
                  (x > d) == gt && (x >= d) == (gt || eq) && (d == x) == eq && (d != x) == !eq &&
                  (d < x) == gt && (d <= x) == (gt || eq) && (d > x) == lt &&
                  (d >= x) == (lt || eq);
  if (!ok && bad++ == 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%a", d);
    first = testref::describe<T>() + " " + v.get_str() + " vs " + buf;
  }
}

template <class T>
std::vector<double> doubles_around(const T& x) {
  const double lsb = std::ldexp(1.0, -T::f_width);
  const double d = x.to_double();
  std::vector<double> v = {d,
                           std::nextafter(d, INFINITY),
                           std::nextafter(d, -INFINITY),
                           d + lsb / 2,
                           d - lsb / 2,
                           d + lsb,
                           d + std::ldexp(lsb, -70),
                           d - std::ldexp(lsb, -70),
                           -d,
                           0.0,
                           -0.0,
                           DBL_TRUE_MIN,
                           -DBL_TRUE_MIN,
                           DBL_MAX,
                           -DBL_MAX,
                           std::ldexp(1.0, T::i_width),
                           -std::ldexp(1.0, T::i_width - 1),
                           std::ldexp(1.0, 300),
                           -std::ldexp(1.0, -300),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN()};
  return v;
}

template <int W, int I, bool S>
void expect_comparisons() {
  using T = fixed<W, I, S>;
  long bad = 0;
  std::string first;
  std::mt19937_64 rng(3 * W + I);
  const int n = W <= 8 ? (1 << W) : 400;
  for (int k = 0; k < n; ++k) {
    const T x = W <= 8 ? T::from_raw(detail::cast<W, S>(k)) : testref::random_fixed<T>(rng);
    for (double d : doubles_around(x)) check_compare(x, d, bad, first);
    check_compare(x, static_cast<double>(static_cast<float>(x.to_double())), bad, first);
    const float f = static_cast<float>(x.to_double()) * 1.5f;
    if ((x < f) != (value_of(x) < mpq_class(f)) || (f == x) != (value_of(x) == mpq_class(f))) ++bad;
  }
  EXPECT_EQ(bad, 0) << bad << " wrong comparisons; first: " << first;
}

TEST(CompareDouble, Exact) {
  expect_comparisons<6, 3, true>();
  expect_comparisons<6, 3, false>();
  expect_comparisons<5, -2, true>();
  expect_comparisons<5, 9, false>();
  expect_comparisons<1, 1, true>();
  expect_comparisons<64, 64, false>();
  expect_comparisons<70, 10, true>();
  expect_comparisons<130, 64, true>();
}

TEST(CompareDouble, Examples) {
  static_assert(fixed<8, 4>(1.25) == 1.25);
  static_assert(fixed<8, 4>(1.25) < 1.2500000000000002);
  static_assert(0.1 > fixed<8, 4>(0.0625) && 0.1 < fixed<8, 4>(0.125));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE((fixed<8, 4>(0) != nan));
  EXPECT_FALSE((fixed<8, 4>(0) == nan || fixed<8, 4>(0) < nan || fixed<8, 4>(0) >= nan));
  EXPECT_TRUE((integer<8>(-3) < -2.5));
  EXPECT_TRUE((integer<8>(100) > 99.5f));
}

}  // namespace
}  // namespace navion
