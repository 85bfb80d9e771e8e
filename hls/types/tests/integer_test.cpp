// integer<W, S>: exhaustive operator sweeps against exact integers, the
// ac_int result widths, remainder, shifts and bit slices.
#include <gtest/gtest.h>

#include <vector>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::from_raw_mpz;
using testref::pow2;
using testref::raw_of;

template <class A>
mpz_class lowest() {
  return A::sign ? mpz_class(-pow2(A::width - 1)) : mpz_class(0);
}

template <class A, class B>
long check_pairs(std::string& first) {
  long bad = 0;
  auto fail = [&](const std::string& s) {
    if (bad++ == 0) first = s;
  };
  for (mpz_class ra = lowest<A>(); ra < lowest<A>() + pow2(A::width); ++ra) {
    const A a = from_raw_mpz<A>(ra);
    for (mpz_class rb = lowest<B>(); rb < lowest<B>() + pow2(B::width); ++rb) {
      const B b = from_raw_mpz<B>(rb);
      auto expect = [&](const char* op, const mpz_class& got, const mpz_class& want) {
        if (got != want)
          fail(ra.get_str() + " " + op + " " + rb.get_str() + ": got " + got.get_str() + ", want " +
               want.get_str());
      };
      expect("+", raw_of(a + b), ra + rb);
      expect("-", raw_of(a - b), ra - rb);
      expect("*", raw_of(a * b), ra * rb);
      expect("&", raw_of(a & b), ra & rb);
      expect("|", raw_of(a | b), ra | rb);
      expect("^", raw_of(a ^ b), ra ^ rb);
      if (rb != 0) {
        mpz_class q, r;
        mpz_tdiv_qr(q.get_mpz_t(), r.get_mpz_t(), ra.get_mpz_t(), rb.get_mpz_t());
        expect("/", raw_of(a / b), q);
        expect("%", raw_of(a % b), r);
      } else {
        // The dividend, wrapped into the remainder's width.
        using R = decltype(a % b);
        expect("% 0", raw_of(a % b), raw_of(from_raw_mpz<R>(ra)));
      }
    }
  }
  return bad;
}

template <class A, class B>
void expect_pairs() {
  // ac_int result widths.
  constexpr int W1 = A::width, W2 = B::width;
  constexpr bool S1 = A::sign, S2 = B::sign;
  constexpr int plus = std::max(W1 + (S2 && !S1), W2 + (S1 && !S2)) + 1;
  static_assert(std::is_same_v<decltype(A{} * B{}), integer<W1 + W2, S1 || S2>>);
  static_assert(std::is_same_v<decltype(A{} + B{}), integer<plus, S1 || S2>>);
  static_assert(std::is_same_v<decltype(A{} - B{}), integer<plus, true>>);
  static_assert(std::is_same_v<decltype(A{} / B{}), integer<W1 + S2, S1 || S2>>);
  static_assert(std::is_same_v<decltype(A{} % B{}), integer<std::min(W1, W2 + (!S2 && S1)), S1>>);
  std::string first;
  const long bad = check_pairs<A, B>(first);
  EXPECT_EQ(bad, 0) << bad << " wrong results; first: " << first;
}

TEST(Integer, Exhaustive) {
  expect_pairs<integer<6, true>, integer<5, true>>();
  expect_pairs<integer<6, false>, integer<5, true>>();
  expect_pairs<integer<5, true>, integer<6, false>>();
  expect_pairs<integer<6, false>, integer<4, false>>();
  expect_pairs<integer<1, true>, integer<3, true>>();
}

TEST(Integer, ConversionsWrapAndFloor) {
  EXPECT_EQ(integer<4>(9).to_int(), -7);
  EXPECT_EQ((integer<4, false>(-1).to_int()), 15);
  EXPECT_EQ(integer<8>(fixed<8, 4>(-2.5)).to_int(), -3);  // floor
  EXPECT_EQ(integer<8>(-2.5).to_int(), -3);
  EXPECT_EQ((integer<64, false>(~0ull).to_uint64()), ~0ull);
}

TEST(Integer, ShiftsKeepTheType) {
  const integer<8> a = -96;  // 0xa0
  static_assert(std::is_same_v<decltype(a << 1), integer<8>>);
  EXPECT_EQ((a << 1).to_int(), 64);   // 0x140 wrapped to 8 bits
  EXPECT_EQ((a >> 2).to_int(), -24);  // arithmetic
  EXPECT_EQ((a >> 9).to_int(), -1);   // sign fill
  EXPECT_EQ((a << 8).to_int(), 0);
  EXPECT_EQ((a << -2).to_int(), -24);  // negative count shifts the other way
  const integer<8, false> u = 0xa0;
  EXPECT_EQ((u >> 2).to_int(), 0x28);  // logical
  EXPECT_EQ((u << integer<3, false>(3)).to_int(), 0);
}

TEST(Integer, BitSlices) {
  integer<16, false> x = 0xabcd;
  EXPECT_EQ(x.slc<4>(4).to_int(), 0xc);
  EXPECT_EQ(x.slc<8>(12).to_int(), 0x0a);  // above the width reads zeros
  x.set_slc(8, integer<4, false>(0x5));
  EXPECT_EQ(x.to_int(), 0xa5cd);
  x[0] = false;
  x[15] = false;
  EXPECT_EQ(x.to_int(), 0x25cc);
  EXPECT_TRUE(x[2]);
  const integer<8> s = -2;              // 0xfe
  EXPECT_EQ(s.slc<4>(4).to_int(), -1);  // signed slice
  EXPECT_EQ(s.slc<4>(6).to_int(), -1);  // sign fill above the width
}

// `integer op= fixed` floors the fixed operand first, as ac_int does
// (op.operator op=(b.to_ac_int())), then wraps into the integer: for -=,
// *= and /= that differs from flooring the exact result.
mpz_class wrap_to(const mpz_class& v, int W, bool S) {
  mpz_class m;
  mpz_fdiv_r_2exp(m.get_mpz_t(), v.get_mpz_t(), static_cast<unsigned>(W));
  if (S && m >= pow2(W - 1)) m -= pow2(W);
  return m;
}

template <class A, class B>
long check_compound_with_fixed(std::string& first) {
  constexpr int W = A::width;
  constexpr bool S = A::sign;
  long bad = 0;
  for (mpz_class ra = lowest<A>(); ra < lowest<A>() + pow2(W); ++ra) {
    for (mpz_class rb = lowest<B>(); rb < lowest<B>() + pow2(B::width); ++rb) {
      const B b = from_raw_mpz<B>(rb);
      const mpz_class fb = testref::floor_q(testref::value_of(b));
      auto expect = [&](const char* op, const A& got, const mpz_class& want) {
        if (raw_of(got) != wrap_to(want, W, S) && bad++ == 0)
          first = ra.get_str() + " " + op + " " + testref::value_of(b).get_str() + ": got " +
                  raw_of(got).get_str() + ", want " + wrap_to(want, W, S).get_str();
      };
      A x = from_raw_mpz<A>(ra);
      x += b;
      expect("+=", x, ra + fb);
      x = from_raw_mpz<A>(ra);
      x -= b;
      expect("-=", x, ra - fb);
      x = from_raw_mpz<A>(ra);
      x *= b;
      expect("*=", x, ra * fb);
      x = from_raw_mpz<A>(ra);
      x /= b;
      if (fb != 0) {
        mpz_class q;
        mpz_tdiv_q(q.get_mpz_t(), ra.get_mpz_t(), fb.get_mpz_t());
        expect("/=", x, q);
      } else {
        // Division by zero: the limit of the quotient's format
        // integer<W + S2, S || S2>, wrapped into A.
        constexpr int Wq = W + B::sign;
        constexpr bool Sq = S || B::sign;
        const mpz_class hi = Sq ? pow2(Wq - 1) - 1 : pow2(Wq) - 1;
        const mpz_class lo = Sq ? mpz_class(-pow2(Wq - 1)) : mpz_class(0);
        expect("/= 0", x, ra < 0 ? lo : hi);
      }
      x = from_raw_mpz<A>(ra);
      x &= b;
      expect("&=", x, ra & fb);
      x = from_raw_mpz<A>(ra);
      x |= b;
      expect("|=", x, ra | fb);
      x = from_raw_mpz<A>(ra);
      x ^= b;
      expect("^=", x, ra ^ fb);
    }
  }
  return bad;
}

template <class A, class B>
void expect_compound_with_fixed() {
  std::string first;
  const long bad = check_compound_with_fixed<A, B>(first);
  EXPECT_EQ(bad, 0) << testref::describe<A>() << " op= " << testref::describe<B>() << ": " << bad
                    << " wrong results; first: " << first;
}

TEST(Integer, CompoundAssignmentFloorsAFixedOperandFirst) {
  expect_compound_with_fixed<integer<5, true>, fixed<5, 2, true>>();
  expect_compound_with_fixed<integer<5, true>, fixed<5, 3, false>>();
  expect_compound_with_fixed<integer<5, false>, fixed<5, 2, true>>();
  expect_compound_with_fixed<integer<4, false>, fixed<4, 1, false>>();
  expect_compound_with_fixed<integer<5, true>, fixed<4, -1, true>>();  // floor is 0 or -1
  expect_compound_with_fixed<integer<6, true>, fixed<3, 5, true>>();   // LSB 4: exact
  integer<8> a = 10;
  a -= fixed<8, 4>(2.5);  // 10 - 2, not floor(7.5)
  EXPECT_EQ(a.to_int(), 8);
  a *= fixed<8, 4>(1.5);  // 8 * 1, not 12
  EXPECT_EQ(a.to_int(), 8);
  a /= fixed<8, 4>(-2.5);  // 8 / -3, not trunc(-3.2)
  EXPECT_EQ(a.to_int(), -2);
}

// to_uint64, to_uint, to_long, to_ulong: the low bits of the value, so a
// negative value is sign-extended (ac_int), for every width.
template <int W, bool S>
void expect_unsigned_conversions(const std::vector<mpz_class>& raws) {
  for (const mpz_class& r : raws) {
    const integer<W, S> x = from_raw_mpz<integer<W, S>>(r);
    const mpz_class m64 = wrap_to(r, 64, false), m32 = wrap_to(r, 32, false);
    EXPECT_EQ(mpz_class(static_cast<unsigned long>(x.to_uint64())), m64)
        << testref::describe<integer<W, S>>() << " " << r.get_str();
    EXPECT_EQ(mpz_class(static_cast<unsigned long>(x.to_ulong())), m64) << r.get_str();
    EXPECT_EQ(mpz_class(x.to_uint()), m32) << r.get_str();
    EXPECT_EQ(mpz_class(x.to_long()), wrap_to(r, 64, true)) << r.get_str();
  }
}

template <int W, bool S>
void expect_unsigned_conversions() {
  std::vector<mpz_class> raws;
  const mpz_class lo = S ? mpz_class(-pow2(W - 1)) : mpz_class(0);
  if (W <= 8) {
    for (mpz_class r = lo; r < lo + pow2(W); ++r) raws.push_back(r);
  } else {
    raws = {lo, lo + 1, lo + pow2(W) - 1, mpz_class(0), mpz_class(1), mpz_class(-1) + (S ? 0 : 1)};
  }
  expect_unsigned_conversions<W, S>(raws);
}

TEST(Integer, UnsignedConversionsSignExtendLikeAcInt) {
  expect_unsigned_conversions<1, true>();
  expect_unsigned_conversions<5, true>();
  expect_unsigned_conversions<8, true>();
  expect_unsigned_conversions<6, false>();
  expect_unsigned_conversions<31, true>();
  expect_unsigned_conversions<32, true>();
  expect_unsigned_conversions<33, true>();
  expect_unsigned_conversions<63, true>();
  expect_unsigned_conversions<64, true>();
  expect_unsigned_conversions<64, false>();
  expect_unsigned_conversions<65, true>();
  expect_unsigned_conversions<100, false>();
  EXPECT_EQ(integer<8>(-1).to_uint64(), ~0ull);
  EXPECT_EQ(integer<8>(-2).to_uint(), 0xfffffffeu);
}

TEST(Integer, MixedWithCppIntegers) {
  const integer<8, false> a = 200;
  static_assert(std::is_same_v<decltype(a + 1), integer<33, true>>);  // max(8 + 1, 32) + 1
  EXPECT_EQ((a + 1).to_int(), 201);
  EXPECT_EQ((a % 7).to_int(), 200 % 7);
  EXPECT_EQ((1000 / integer<8>(-7)).to_int(), 1000 / -7);
  integer<8, false> c = 250;
  c += 10;  // wraps into 8 bits
  EXPECT_EQ(c.to_int(), 4);
  ++c;
  EXPECT_EQ(c.to_int(), 5);
}

}  // namespace
}  // namespace navion
