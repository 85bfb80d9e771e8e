// Random sweeps over wide formats (up to 200 bits, 64x64 and 100x100
// products), every operator and a conversion under every mode, against
// exact rational arithmetic.
#include <gtest/gtest.h>

#include <random>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::convert_ref;
using testref::for_all_modes;
using testref::random_fixed;
using testref::raw_of;
using testref::scale2;
using testref::value_of;

mpq_class trunc_div(const mpq_class& a, const mpq_class& b, int f) {
  const mpq_class y = scale2(a / b, f);
  mpz_class t;
  mpz_tdiv_q(t.get_mpz_t(), y.get_num_mpz_t(), y.get_den_mpz_t());
  return scale2(mpq_class(t), -f);
}

template <class A, class B>
void expect_random_ops(int samples) {
  std::mt19937_64 rng(A::width * 131 + B::width);
  long bad = 0;
  std::string first;
  auto check = [&](const char* op, const mpq_class& got, const mpq_class& want, const mpq_class& va,
                   const mpq_class& vb) {
    if (got != want && bad++ == 0)
      first = va.get_str() + " " + op + " " + vb.get_str() + ": got " + got.get_str() + ", want " +
              want.get_str();
  };
  constexpr int Fm = std::max(A::f_width, B::f_width);
  for (int k = 0; k < samples; ++k) {
    A a = random_fixed<A>(rng);
    B b = random_fixed<B>(rng);
    if (k % 4 == 1) b = b >> static_cast<int>(rng() % B::width);  // small divisors
    const mpq_class va = value_of(a), vb = value_of(b);
    check("+", value_of(a + b), va + vb, va, vb);
    check("-", value_of(a - b), va - vb, va, vb);
    check("*", value_of(a * b), va * vb, va, vb);
    if (vb != 0) check("/", value_of(a / b), trunc_div(va, vb, decltype(a / b)::f_width), va, vb);
    const mpz_class ia = scale2(va, Fm).get_num(), ib = scale2(vb, Fm).get_num();
    check("&", value_of(a & b), scale2(mpq_class(mpz_class(ia & ib)), -Fm), va, vb);
    check("^", value_of(a ^ b), scale2(mpq_class(mpz_class(ia ^ ib)), -Fm), va, vb);
    if ((a < b) != (va < vb) || (a == b) != (va == vb)) check("<", 0, 1, va, vb);
  }
  EXPECT_EQ(bad, 0) << bad << " wrong results of " << testref::describe<A>() << " op "
                    << testref::describe<B>() << "; first: " << first;
}

TEST(WideRandom, Operators) {
  expect_random_ops<fixed<64, 32, true>, fixed<64, 32, true>>(3000);
  expect_random_ops<fixed<64, 0, false>, fixed<64, 64, true>>(3000);
  expect_random_ops<fixed<100, 40, true>, fixed<100, 70, false>>(2000);
  expect_random_ops<fixed<128, 64, true>, fixed<37, -5, true>>(2000);
  expect_random_ops<fixed<130, 130, true>, fixed<65, 3, true>>(2000);
  expect_random_ops<integer<200, true>, integer<120, false>>(1000);
}

template <class A, int W, int I, bool S>
void expect_random_conversions(int samples) {
  std::mt19937_64 rng(A::width * 7 + W);
  long bad = 0;
  std::string first;
  for_all_modes([&](auto qc, auto oc) {
    using T = fixed<W, I, S, decltype(qc)::value, decltype(oc)::value>;
    for (int k = 0; k < samples; ++k) {
      A a = random_fixed<A>(rng);
      if (k % 2) a = a >> static_cast<int>(rng() % A::width);  // in range more often
      const T t = a;
      const mpz_class want = convert_ref(value_of(a), W, I, S, qc.value, oc.value);
      if (raw_of(t) != want && bad++ == 0)
        first = testref::describe<T>() + " from " + value_of(a).get_str();
    }
  });
  EXPECT_EQ(bad, 0) << bad << " wrong conversions; first: " << first;
}

TEST(WideRandom, ConversionsEveryMode) {
  expect_random_conversions<fixed<128, 64, true>, 64, 32, true>(300);
  expect_random_conversions<fixed<128, 64, true>, 40, 50, false>(300);
  expect_random_conversions<fixed<90, 10, false>, 70, 3, true>(300);
  expect_random_conversions<fixed<64, 32, true>, 100, 60, true>(100);
}

}  // namespace
}  // namespace navion
