// normalize(exp) of fixed and integer values against its definition on GMP
// integers (the largest left shift that keeps the value in range, bounded
// by the exponent's room above its minimum), and its agreement with
// leading_sign(): every value and every exponent of small formats.
#include <gtest/gtest.h>

#include <string>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::Failures;
using testref::from_raw_mpz;
using testref::pow2;
using testref::raw_of;

// The most times raw can be doubled and stay in [lo, hi] (raw != 0).
int max_doublings(mpz_class raw, const mpz_class& lo, const mpz_class& hi) {
  int k = 0;
  while (2 * raw >= lo && 2 * raw <= hi) {
    raw *= 2;
    ++k;
  }
  return k;
}

template <class Fx, class E>
void check_normalize(Failures& f) {
  constexpr int W = Fx::width;
  constexpr bool S = Fx::sign;
  const mpz_class lo = S ? mpz_class(-pow2(W - 1)) : mpz_class(0);
  const mpz_class hi = S ? pow2(W - 1) - 1 : pow2(W) - 1;
  const mpz_class e_lo = E::sign ? mpz_class(-pow2(E::width - 1)) : mpz_class(0);
  for (const mpz_class& r : testref::sample_raws<Fx>(7)) {
    for (const mpz_class& e0 : testref::sample_raws<E>(6)) {
      Fx x = from_raw_mpz<Fx>(r);
      E e = from_raw_mpz<E>(e0);
      const bool full = x.normalize(e);
      mpz_class want_raw = r, want_e = 0;
      bool want_full = true;
      if (r != 0) {
        const int k_max = max_doublings(r, lo, hi);
        // leading_sign() is that shift.
        const mpz_class ls = raw_of(from_raw_mpz<Fx>(r).leading_sign());
        if (ls != k_max)
          f.add(testref::describe<Fx>() + " raw " + r.get_str() + ": leading_sign " + ls.get_str() +
                ", shift room " + std::to_string(k_max));
        const mpz_class room = e0 - e_lo;
        const mpz_class k = room < k_max ? room : mpz_class(k_max);
        want_full = room >= k_max;
        want_raw = r * pow2(static_cast<int>(k.get_si()));
        want_e = e0 - k;
      }
      if (raw_of(x) != want_raw || raw_of(e) != want_e || full != want_full)
        f.add(testref::describe<Fx>() + " raw " + r.get_str() + " exp " + e0.get_str() +
              ": got raw " + raw_of(x).get_str() + " exp " + raw_of(e).get_str() + " " +
              std::to_string(full) + ", want " + want_raw.get_str() + " " + want_e.get_str() + " " +
              std::to_string(want_full));
      // Fully normalized nonzero values have no leading sign bits left.
      if (full && r != 0 && x.leading_sign().to_int() != 0)
        f.add(testref::describe<Fx>() + " raw " + r.get_str() + " exp " + e0.get_str() +
              ": leading_sign " + std::to_string(x.leading_sign().to_int()) + " after normalize");
    }
  }
}

template <class Fx>
void check_with_exponents(Failures& f) {
  check_normalize<Fx, integer<3, true>>(f);
  check_normalize<Fx, integer<3, false>>(f);
  check_normalize<Fx, integer<6, true>>(f);
  check_normalize<Fx, integer<1, true>>(f);
  check_normalize<Fx, integer<40, true>>(f);
}

TEST(Normalize, EveryValueAndExponentOfSmallFormats) {
  Failures f;
  check_with_exponents<fixed<7, 3, true>>(f);
  check_with_exponents<fixed<6, -2, false>>(f);
  check_with_exponents<fixed<5, 8, true, RND, SAT>>(f);
  check_with_exponents<integer<6, true>>(f);
  check_with_exponents<integer<5, false>>(f);
  check_with_exponents<integer<2, true>>(f);
  check_with_exponents<integer<1, true>>(f);
  check_with_exponents<integer<1, false>>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong results; first: " << f.first;
}

TEST(Normalize, WideFormats) {
  Failures f;
  check_normalize<fixed<70, 10, true>, integer<8, true>>(f);
  check_normalize<integer<130, false>, integer<9, true>>(f);
  check_normalize<fixed<100, 0, true>, integer<70, true>>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong results; first: " << f.first;
}

TEST(Normalize, Examples) {
  fixed<8, 4> x = 0.25;
  integer<5> e = 3;
  EXPECT_TRUE(x.normalize(e));
  EXPECT_EQ(x.to_double(), 4.0);  // 0000.0100 -> 0100.0000
  EXPECT_EQ(e.to_int(), -1);
  fixed<8, 4> y = 0.0625;
  integer<3> e2 = -3;  // one step of room
  EXPECT_FALSE(y.normalize(e2));
  EXPECT_EQ(y.to_double(), 0.125);
  EXPECT_EQ(e2.to_int(), -4);
  fixed<8, 4> z = 0;
  integer<5> e3 = 7;
  EXPECT_TRUE(z.normalize(e3));
  EXPECT_EQ(e3.to_int(), 0);
}

}  // namespace
}  // namespace navion
