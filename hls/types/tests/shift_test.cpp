// Shifts by every kind of count: C++ integers of every width and
// signedness, enumerations, integer<W, S> counts, negative counts and counts far beyond
// the width (2^31, 2^32, 2^63, ...), against exact shifts on GMP integers.
#include <gtest/gtest.h>

#include <climits>
#include <cstdint>
#include <random>
#include <vector>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::from_raw_mpz;
using testref::pow2;
using testref::raw_of;

using testref::Failures;

// raw shifted left by c (right when c < 0) in W bits of signedness S: the
// exact product or floor quotient, then wrapped into W bits.
mpz_class shift_ref(const mpz_class& raw, const mpz_class& c, int W, bool S) {
  mpz_class r;
  if (c >= 0) {
    const unsigned k = c > W ? static_cast<unsigned>(W) : static_cast<unsigned>(c.get_ui());
    mpz_mul_2exp(r.get_mpz_t(), raw.get_mpz_t(), k);
  } else {
    const mpz_class m = -c;
    const unsigned k = m > W ? static_cast<unsigned>(W) : static_cast<unsigned>(m.get_ui());
    mpz_fdiv_q_2exp(r.get_mpz_t(), raw.get_mpz_t(), k);  // floor: arithmetic for signed
  }
  mpz_fdiv_r_2exp(r.get_mpz_t(), r.get_mpz_t(), static_cast<unsigned>(W));
  if (S && r >= pow2(W - 1)) r -= pow2(W);
  return r;
}

// The raw values a format is checked on: all of them up to 8 bits, else
// the extremes and random ones.
template <class Fx>
std::vector<mpz_class> probe_raws() {
  std::vector<mpz_class> v;
  const mpz_class lo = Fx::sign ? mpz_class(-pow2(Fx::width - 1)) : mpz_class(0);
  if (Fx::width <= 8) {
    for (mpz_class r = lo; r < lo + pow2(Fx::width); ++r) v.push_back(r);
  } else {
    std::mt19937_64 rng(Fx::width);
    v = {lo, lo + pow2(Fx::width) - 1, mpz_class(0), mpz_class(1), mpz_class(-1)};
    for (int k = 0; k < 40; ++k) v.push_back(raw_of(testref::random_fixed<Fx>(rng)));
  }
  for (mpz_class& r : v) r = raw_of(from_raw_mpz<Fx>(r));  // into the format's range
  return v;
}

mpz_class mpz_of(long long x) { return mpz_class(static_cast<long>(x)); }
mpz_class mpz_of(unsigned long long x) { return mpz_class(static_cast<unsigned long>(x)); }

template <class Fx, class C>
void check_count(const C& n, const mpz_class& nv, Failures& fail) {
  constexpr int W = Fx::width;
  constexpr bool S = Fx::sign;
  static_assert(std::is_same_v<decltype(Fx{} << n), Fx>);
  static_assert(std::is_same_v<decltype(Fx{} >> n), Fx>);
  for (const mpz_class& r : probe_raws<Fx>()) {
    const Fx a = from_raw_mpz<Fx>(r);
    Fx la = a, ra = a;
    la <<= n;
    ra >>= n;
    const mpz_class wl = shift_ref(r, nv, W, S), wr = shift_ref(r, -nv, W, S);
    const mpz_class gl = raw_of(a << n), gr = raw_of(a >> n);
    if (gl != wl || gr != wr || raw_of(la) != wl || raw_of(ra) != wr) {
      fail.add(testref::describe<Fx>() + " raw " + r.get_str() + " by " + nv.get_str() +
               ": << gave " + gl.get_str() + " (want " + wl.get_str() + "), >> gave " +
               gr.get_str() + " (want " + wr.get_str() + ")");
    }
  }
}

enum Count { kThree = 3 };
enum class Wide : long long { kHuge = 1LL << 40 };

template <class Fx>
void check_all_counts(Failures& f) {
  for (int c = -12; c <= 12; ++c) check_count<Fx>(c, c, f);
  for (unsigned c = 0; c <= 12; ++c) check_count<Fx>(c, c, f);
  for (int c : {INT_MIN, INT_MIN + 1, INT_MAX, -200, 200}) check_count<Fx>(c, c, f);
  for (unsigned c : {0x7fffffffu, 0x80000000u, 0x80000001u, 0xfffffffeu, 0xffffffffu})
    check_count<Fx>(c, mpz_of(static_cast<unsigned long long>(c)), f);
  for (long long c : {LLONG_MIN, LLONG_MIN + 1, LLONG_MAX, -(1LL << 31), 1LL << 31, -(1LL << 32),
                      (1LL << 32) + 1, -3LL, 3LL})
    check_count<Fx>(c, mpz_of(c), f);
  for (unsigned long long c : {1ULL << 31, 1ULL << 32, (1ULL << 32) + 1, 1ULL << 63, ~0ULL, 5ULL})
    check_count<Fx>(c, mpz_of(c), f);
  check_count<Fx>(static_cast<unsigned char>(200), 200, f);
  check_count<Fx>(static_cast<unsigned char>(2), 2, f);
  check_count<Fx>(static_cast<short>(-300), -300, f);
  check_count<Fx>(static_cast<short>(-2), -2, f);
  check_count<Fx>(true, 1, f);
  check_count<Fx>(false, 0, f);
  check_count<Fx>('\x03', 3, f);
  check_count<Fx>(kThree, 3, f);
  check_count<Fx>(Wide::kHuge, mpz_of(1LL << 40), f);
  for (int c = -16; c < 16; ++c) check_count<Fx>(integer<5, true>(c), c, f);
  for (int c = 0; c < 16; ++c) check_count<Fx>(integer<4, false>(c), c, f);
  check_count<Fx>(integer<1, true>(-1), -1, f);
  check_count<Fx>(integer<40, false>((1LL << 32) + 1), mpz_of((1LL << 32) + 1), f);
  check_count<Fx>(integer<40, true>(-(1LL << 32) - 1), mpz_of(-(1LL << 32) - 1), f);
  check_count<Fx>(integer<64, false>(1ULL << 63), mpz_of(1ULL << 63), f);
  check_count<Fx>(integer<70, true>::min(), -pow2(69), f);
  check_count<Fx>(integer<70, true>::max(), pow2(69) - 1, f);
}

template <class Fx>
void expect_all_counts() {
  Failures f;
  check_all_counts<Fx>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong shifts; first: " << f.first;
}

TEST(Shift, FixedEveryCountType) {
  expect_all_counts<fixed<6, 3, true>>();
  expect_all_counts<fixed<6, 3, false>>();
  expect_all_counts<fixed<5, -2, true>>();
  expect_all_counts<fixed<1, 1, true>>();
  expect_all_counts<fixed<1, 0, false>>();
}

TEST(Shift, IntegerEveryCountType) {
  expect_all_counts<integer<6, true>>();
  expect_all_counts<integer<5, false>>();
}

TEST(Shift, WideFormatsEveryCountType) {
  expect_all_counts<fixed<130, 60, true>>();
  expect_all_counts<integer<64, false>>();
  expect_all_counts<integer<65, true>>();
}

// The cases the old int-only interface got wrong: an unsigned count of 2^31
// or more became a negative int and shifted the other way (at exactly 2^31
// it negated INT_MIN).
TEST(Shift, UnsignedCountsFrom2To31ShiftEveryBitOut) {
  const fixed<8, 4> a = -1.5;
  const unsigned c31 = 0x80000000u;
  EXPECT_EQ((a << c31).to_double(), 0.0);
  EXPECT_EQ((a >> c31).to_double(), -0.0625);  // sign fill
  EXPECT_EQ((a << 0xffffffffu).to_double(), 0.0);
  EXPECT_EQ((a >> (1ULL << 63)).to_double(), -0.0625);
  EXPECT_EQ((a >> (1ULL << 32)).to_double(), -0.0625);
  EXPECT_EQ((a << INT_MIN).to_double(), -0.0625);  // a negative count shifts right
  EXPECT_EQ((a >> INT_MIN).to_double(), 0.0);
  EXPECT_EQ((integer<8, false>(200) >> c31).to_int(), 0);
  EXPECT_EQ((integer<8>(-3) >> c31).to_int(), -1);
  EXPECT_EQ((integer<8>(-3) << integer<40, false>(1LL << 32)).to_int(), 0);
  integer<8> x = 5;
  x <<= c31;
  EXPECT_EQ(x.to_int(), 0);
}

}  // namespace
}  // namespace navion
