// Exhaustive: every pair of representable operands of small formats, for
// every binary operator, against exact rational arithmetic; the result
// formats against the ac_fixed rules; and the full-precision results
// assigned back under all 8 x 4 modes.
#include <gtest/gtest.h>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::convert_ref;
using testref::for_all_modes;
using testref::from_raw_mpz;
using testref::pow2;
using testref::raw_of;
using testref::scale2;
using testref::value_of;

template <class Fx>
mpz_class lowest() {
  return Fx::sign ? mpz_class(-pow2(Fx::width - 1)) : mpz_class(0);
}

// Truncating rational quotient at F fraction bits, as an exact value.
inline mpq_class div_ref(const mpq_class& a, const mpq_class& b, int f) {
  const mpq_class y = scale2(a / b, f);
  mpz_class t;
  mpz_tdiv_q(t.get_mpz_t(), y.get_num_mpz_t(), y.get_den_mpz_t());
  return scale2(mpq_class(t), -f);
}

// Bitwise ops on the two's-complement integers at a common scale.
template <class Op>
mpq_class logic_ref(const mpq_class& a, const mpq_class& b, int f, Op op) {
  const mpz_class ia = scale2(a, f).get_num(), ib = scale2(b, f).get_num();
  return scale2(mpq_class(op(ia, ib)), -f);
}

using testref::Failures;

template <class A, class B>
void check_pairs(Failures& fail) {
  constexpr int Fmax = std::max(A::f_width, B::f_width);
  for (mpz_class ra = lowest<A>(); ra < lowest<A>() + pow2(A::width); ++ra) {
    const A a = from_raw_mpz<A>(ra);
    const mpq_class va = value_of(a);
    for (mpz_class rb = lowest<B>(); rb < lowest<B>() + pow2(B::width); ++rb) {
      const B b = from_raw_mpz<B>(rb);
      const mpq_class vb = value_of(b);
      auto expect = [&](const char* op, const mpq_class& got, const mpq_class& want) {
        if (got != want) {
          fail.add(testref::describe<A>() + " " + va.get_str() + " " + op + " " +
                   testref::describe<B>() + " " + vb.get_str() + ": got " + got.get_str() +
                   ", want " + want.get_str());
        }
      };
      expect("+", value_of(a + b), va + vb);
      expect("-", value_of(a - b), va - vb);
      expect("*", value_of(a * b), va * vb);
      if (vb != 0) {
        using Q = decltype(a / b);
        expect("/", value_of(a / b), div_ref(va, vb, Q::f_width));
      }
      expect("&", value_of(a & b),
             logic_ref(va, vb, Fmax, [](auto x, auto y) { return mpz_class(x & y); }));
      expect("|", value_of(a | b),
             logic_ref(va, vb, Fmax, [](auto x, auto y) { return mpz_class(x | y); }));
      expect("^", value_of(a ^ b),
             logic_ref(va, vb, Fmax, [](auto x, auto y) { return mpz_class(x ^ y); }));
      const bool cmp_ok = (a == b) == (va == vb) && (a != b) == (va != vb) &&
                          (a < b) == (va < vb) && (a <= b) == (va <= vb) && (a > b) == (va > vb) &&
                          (a >= b) == (va >= vb);
      if (!cmp_ok) fail.add("comparison " + va.get_str() + " vs " + vb.get_str());
    }
  }
}

template <class A, class B>
void check_result_formats() {
  using R = result<A::width, A::i_width, A::sign, B::width, B::i_width, B::sign>;
  using Mul = decltype(A{} * B{});
  using Add = decltype(A{} + B{});
  using Sub = decltype(A{} - B{});
  using Div = decltype(A{} / B{});
  using And = decltype(A{} & B{});
  static_assert(Mul::width == A::width + B::width && Mul::i_width == A::i_width + B::i_width);
  static_assert(Mul::sign == (A::sign || B::sign));
  static_assert(Add::width == R::plus_w && Add::i_width == R::plus_i && Add::sign == R::plus_s);
  static_assert(Sub::width == R::minus_w && Sub::i_width == R::minus_i && Sub::sign);
  static_assert(Div::width == R::div_w && Div::i_width == R::div_i && Div::sign == R::div_s);
  static_assert(And::width == R::logic_w && And::i_width == R::logic_i);
}

template <class A, class B>
void expect_pairs() {
  check_result_formats<A, B>();
  Failures f;
  check_pairs<A, B>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong results; first: " << f.first;
}

TEST(Arith, ResultFormatsOfTheAcReference) {
  // Q4.4 figures measured with ac_types (TOOLCHAIN.md).
  using Q44 = fixed<8, 4>;
  using U44 = fixed<8, 4, false>;
  static_assert(decltype(Q44{} * Q44{})::width == 16 && decltype(Q44{} * Q44{})::i_width == 8);
  static_assert(decltype(Q44{} + Q44{})::width == 9 && decltype(Q44{} + Q44{})::i_width == 5);
  static_assert(decltype(Q44{} / Q44{})::width == 13 && decltype(Q44{} / Q44{})::i_width == 9);
  static_assert(decltype(Q44{} - U44{})::width == 10 && decltype(Q44{} - U44{})::i_width == 6);
  EXPECT_EQ((Q44(-1) / Q44(3)).to_double(), -0.3125);
}

TEST(Arith, SignedSigned) {
  expect_pairs<fixed<6, 3, true>, fixed<5, 1, true>>();
  expect_pairs<fixed<5, 5, true>, fixed<6, 2, true>>();
}
TEST(Arith, MixedSignedness) {
  expect_pairs<fixed<6, 3, true>, fixed<5, 2, false>>();
  expect_pairs<fixed<5, 2, false>, fixed<6, 4, true>>();
  expect_pairs<fixed<5, 3, false>, fixed<5, 1, false>>();
}
TEST(Arith, NegativeAndLargeIntegerBits) {
  expect_pairs<fixed<5, -2, true>, fixed<5, 7, true>>();
  expect_pairs<fixed<5, 7, false>, fixed<4, -1, true>>();
  expect_pairs<fixed<1, 1, true>, fixed<6, 3, true>>();
  expect_pairs<fixed<6, 3, false>, fixed<1, 0, false>>();
}

TEST(Arith, DivisionByZeroSaturates) {
  using A = fixed<6, 3, true>;
  using Q = decltype(A{} / A{});
  EXPECT_EQ(A(2.5) / A(0), Q::max());
  EXPECT_EQ(A(-2.5) / A(0), Q::min());
  EXPECT_EQ(A(0) / A(0), Q::max());
  using U = fixed<6, 3, false>;
  using QU = decltype(U{} / U{});
  EXPECT_EQ(U(1) / U(0), QU::max());
}

// a op b assigned into small targets under every mode: the full-precision
// result is quantized once, as the reference quantizes the exact value.
template <class A, class B, int W, int I, bool S>
void check_assign(Failures& fail) {
  for_all_modes([&](auto qc, auto oc) {
    using T = fixed<W, I, S, decltype(qc)::value, decltype(oc)::value>;
    for (mpz_class ra = lowest<A>(); ra < lowest<A>() + pow2(A::width); ++ra) {
      const A a = from_raw_mpz<A>(ra);
      for (mpz_class rb = lowest<B>(); rb < lowest<B>() + pow2(B::width); ++rb) {
        const B b = from_raw_mpz<B>(rb);
        const mpq_class va = value_of(a), vb = value_of(b);
        const T s = a + b, p = a * b, d = a - b;
        const mpz_class ws = convert_ref(va + vb, W, I, S, qc.value, oc.value);
        const mpz_class wp = convert_ref(va * vb, W, I, S, qc.value, oc.value);
        const mpz_class wd = convert_ref(va - vb, W, I, S, qc.value, oc.value);
        // Compound assignment: the left side is first a T, then the exact
        // result of T op b is quantized into T.
        T c = a;
        const mpq_class vc = value_of(c);
        c += b;
        const mpz_class wc = convert_ref(vc + vb, W, I, S, qc.value, oc.value);
        if (raw_of(s) != ws || raw_of(p) != wp || raw_of(d) != wd || raw_of(c) != wc) {
          fail.add(testref::describe<T>() + " from " + va.get_str() + " and " + vb.get_str());
        }
      }
    }
  });
}

TEST(Arith, CompoundAssignmentEveryMode) {
  Failures f;
  check_assign<fixed<5, 2, true>, fixed<5, 3, true>, 4, 2, true>(f);
  check_assign<fixed<5, 2, true>, fixed<4, 1, false>, 4, 3, false>(f);
  check_assign<fixed<5, 2, false>, fixed<5, 0, true>, 3, 1, true>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong results; first: " << f.first;
}

// ++ and -- step one LSB (ac_fixed's quantum), not 1.0, under every mode:
// the exact value +- 2^-F converted with the type's own Q and O. Prefix
// forms give the new value, postfix forms the old one.
template <int W, int I, bool S>
void check_increments(Failures& fail) {
  for_all_modes([&](auto qc, auto oc) {
    using T = fixed<W, I, S, decltype(qc)::value, decltype(oc)::value>;
    const mpq_class lsb = scale2(mpq_class(1), I - W);
    const mpz_class lo = S ? mpz_class(-pow2(W - 1)) : mpz_class(0);
    for (mpz_class r = lo; r < lo + pow2(W); ++r) {
      const T a = from_raw_mpz<T>(r);
      const mpq_class va = value_of(a);
      const mpz_class up = convert_ref(va + lsb, W, I, S, qc.value, oc.value);
      const mpz_class down = convert_ref(va - lsb, W, I, S, qc.value, oc.value);
      T pre_inc = a, post_inc = a, pre_dec = a, post_dec = a;
      const T r1 = ++pre_inc, r2 = post_inc++, r3 = --pre_dec, r4 = post_dec--;
      if (raw_of(pre_inc) != up || raw_of(r1) != up || raw_of(post_inc) != up || raw_of(r2) != r ||
          raw_of(pre_dec) != down || raw_of(r3) != down || raw_of(post_dec) != down ||
          raw_of(r4) != r) {
        fail.add(testref::describe<T>() + " " + va.get_str() + ": ++ gave " +
                 value_of(pre_inc).get_str() + ", -- gave " + value_of(pre_dec).get_str() +
                 " (want raw " + up.get_str() + " / " + down.get_str() + ")");
      }
    }
  });
}

TEST(Arith, IncrementAndDecrementStepOneLsb) {
  Failures f;
  check_increments<5, 2, true>(f);
  check_increments<4, 1, false>(f);
  check_increments<4, 4, true>(f);
  check_increments<4, 6, false>(f);  // LSB 4
  check_increments<4, -1, true>(f);  // LSB 1/32
  check_increments<1, 1, true>(f);
  check_increments<1, -3, false>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong results; first: " << f.first;
  fixed<8, 4> x = 1.0;
  ++x;
  EXPECT_EQ(x.to_double(), 1.0625);
  fixed<8, 4, false, TRN, SAT> m = fixed<8, 4, false>::max();
  m++;
  EXPECT_EQ(m.to_double(), 15.9375);  // saturates
  integer<4, false> i = 15;
  ++i;
  EXPECT_EQ(i.to_int(), 0);  // wraps
}

TEST(Arith, MixedWithCppIntegers) {
  const fixed<8, 4> a = 1.25;
  static_assert(decltype(a + 3)::width == 37);  // int is fixed<32, 32, true>
  EXPECT_EQ((a + 3).to_double(), 4.25);
  EXPECT_EQ((3 - a).to_double(), 1.75);
  EXPECT_EQ((a * 2u).to_double(), 2.5);
  EXPECT_EQ((a * static_cast<unsigned char>(200)).to_double(), 250.0);
  EXPECT_TRUE(a > 1);
  EXPECT_TRUE(2 > a);
  EXPECT_TRUE((a == fixed<16, 2>(1.25)));
}

TEST(Arith, UnaryOperators) {
  using A = fixed<4, 2, true>;
  for (int r = -8; r < 8; ++r) {
    const A a = A::from_raw(detail::cast<4, true>(r));
    static_assert(decltype(-a)::width == 5 && decltype(-a)::i_width == 3);
    EXPECT_EQ(raw_of(-a), mpz_class(-r));
    EXPECT_EQ(raw_of(~a), mpz_class(~r));
  }
  using U = fixed<4, 2, false>;
  for (int r = 0; r < 16; ++r) {
    const U u = U::from_raw(detail::cast<4, false>(r));
    static_assert(decltype(-u)::sign && decltype(-u)::width == 5);
    EXPECT_EQ(raw_of(-u), mpz_class(-r));
    EXPECT_EQ(raw_of(~u), mpz_class(~r));  // widened to signed first, as ac_fixed
  }
}

}  // namespace
}  // namespace navion
