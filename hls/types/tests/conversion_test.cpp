// Exhaustive: every raw value of several small source formats converted to
// several target formats under all 8 quantization x 4 overflow modes,
// against exact rational arithmetic (reference.h).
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
using testref::value_of;

template <class Src, int W, int I, bool S>
int check_all(std::string& first_failure) {
  int failures = 0;
  for_all_modes([&](auto qc, auto oc) {
    using Dst = fixed<W, I, S, decltype(qc)::value, decltype(oc)::value>;
    const mpz_class lo = Src::sign ? mpz_class(-pow2(Src::width - 1)) : mpz_class(0);
    const mpz_class n = pow2(Src::width);
    for (mpz_class r = lo; r < lo + n; ++r) {
      const Src a = from_raw_mpz<Src>(r);
      const Dst b = a;
      const mpz_class want = convert_ref(value_of(a), W, I, S, qc.value, oc.value);
      const mpz_class got = raw_of(b);
      if (got != want) {
        if (failures++ == 0) {
          first_failure = testref::describe<Src>() + " raw " + r.get_str() + " -> " +
                          testref::describe<Dst>() + ": got raw " + got.get_str() + ", want " +
                          want.get_str();
        }
      }
    }
  });
  return failures;
}

template <class Src, int W, int I, bool S>
void expect_conversions() {
  std::string msg;
  const int bad = check_all<Src, W, I, S>(msg);
  EXPECT_EQ(bad, 0) << bad << " wrong conversions; first: " << msg;
}

TEST(Conversion, SignedToNarrowerFraction) {
  using Src = fixed<7, 3, true>;
  expect_conversions<Src, 4, 2, true>();
  expect_conversions<Src, 4, 2, false>();
  expect_conversions<Src, 1, 1, true>();
}

TEST(Conversion, UnsignedSource) {
  using Src = fixed<7, 2, false>;
  expect_conversions<Src, 4, 1, true>();
  expect_conversions<Src, 3, 0, false>();
}

TEST(Conversion, NegativeAndLargeIntegerBits) {
  // I < 0: all bits are fraction bits below 2^I; I > W: the LSB weighs
  // more than 1.
  expect_conversions<fixed<6, -2, true>, 4, -3, true>();
  expect_conversions<fixed<6, 9, true>, 4, 7, true>();
  expect_conversions<fixed<6, 9, false>, 4, 11, false>();
  expect_conversions<fixed<6, 3, true>, 4, -1, false>();
}

TEST(Conversion, WideningIsExact) {
  // More fraction and integer bits: every mode must give the same value.
  expect_conversions<fixed<6, 3, false>, 10, 5, true>();
}

TEST(Conversion, IntegerTypes) { expect_conversions<integer<7, false>, 5, 3, true>(); }

// The reference figures measured with ac_types (TOOLCHAIN.md).
TEST(Conversion, MatchesAcTypesReferenceFigures) {
  const fixed<8, 4> x25 = 2.5, xm25 = -2.5, x35 = 3.5;
  auto to_int = [](auto v) { return v.to_int(); };
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN>(x25)), 2);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN>(xm25)), -3);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND>(xm25)), -2);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND>(x35)), 4);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN_ZERO>(xm25)), -2);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND_ZERO>(x25)), 2);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND_INF>(xm25)), -3);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND_MIN_INF>(x25)), 2);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND_CONV>(x25)), 2);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND_CONV>(x35)), 4);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND_CONV_ODD>(x25)), 3);
  EXPECT_EQ(to_int(fixed<4, 4, true, RND_CONV_ODD>(x35)), 3);
  EXPECT_EQ(to_int(integer<4>(fixed<4, 4, true, TRN, WRAP>(9))), -7);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN, WRAP>(-10)), 6);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN, SAT>(9)), 7);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN, SAT>(-10)), -8);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN, SAT_ZERO>(9)), 0);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN, SAT_ZERO>(-8)), -8);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN, SAT_SYM>(-8)), -7);
  EXPECT_EQ(to_int(fixed<4, 4, true, TRN, SAT_SYM>(-10)), -7);
}

// Two places where ac_fixed breaks SAT_SYM's own rule (a symmetric range)
// and this library keeps it (docs/types.md): a signed 1-bit SAT_SYM type
// holds only 0 (ac_fixed gives -1 for a negative source), and a SAT_SYM
// value holding its own minimum (written through its bits) converts to
// -max (ac_fixed copies the minimum into a SAT_SYM target of as many
// integer bits when no fraction bit is deleted).
TEST(Conversion, SatSymKeepsItsRuleWhereAcFixedDoesNot) {
  using One = fixed<1, 1, true, TRN, SAT_SYM>;
  EXPECT_EQ(One(-1).to_int(), 0);
  EXPECT_EQ(One(-5.5).to_int(), 0);
  EXPECT_EQ(One(fixed<4, 4>(-8)).to_int(), 0);
  using Sym = fixed<4, 4, true, TRN, SAT_SYM>;
  Sym m{};
  m[3] = true;
  EXPECT_EQ(m.to_int(), -8);
  EXPECT_EQ((fixed<4, 4, true, RND, SAT_SYM>(m).to_int()), -7);
  EXPECT_EQ((fixed<8, 4, true, TRN, SAT_SYM>(m).to_double()), -7.9375);
  EXPECT_EQ((fixed<5, 5, true, TRN, SAT_SYM>(m).to_int()), -8);  // inside the range
}

}  // namespace
}  // namespace navion
