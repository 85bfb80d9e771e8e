// Compile-time bit views and format changes: range<Msb, Lsb>() (read, and
// written through range_ref), set_range, shiftl<N>() / shiftr<N>() of fixed
// and integer values, to_integer() and type_name(), against the
// two's-complement bits and exact values of GMP integers.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <type_traits>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::Failures;
using testref::floor_q;
using testref::from_raw_mpz;
using testref::pow2;
using testref::raw_of;
using testref::value_of;
using testref::wrap_raw;

// Bits [lsb, lsb + n) of raw as an n-bit integer of signedness S.
mpz_class field_of(const mpz_class& raw, int lsb, int n, bool S) {
  mpz_class q;
  mpz_fdiv_q_2exp(q.get_mpz_t(), raw.get_mpz_t(), static_cast<mp_bitcnt_t>(lsb));
  return wrap_raw(q, n, S);
}

// raw with bits [lsb, lsb + n) replaced by the low n bits of v, in W bits.
mpz_class with_field(const mpz_class& raw, int lsb, int n, const mpz_class& v, int W, bool S) {
  const mpz_class mask = (pow2(n) - 1) * pow2(lsb);
  mpz_class low = wrap_raw(v, n, false) * pow2(lsb);
  mpz_class kept = wrap_raw(raw, W, false);
  mpz_class cleared;
  mpz_class inv = ~mask;
  mpz_and(cleared.get_mpz_t(), kept.get_mpz_t(), inv.get_mpz_t());
  return wrap_raw(cleared + low, W, S);
}

template <class Fx, int Msb, int Lsb>
void check_range(Failures& f) {
  constexpr int W = Fx::width, N = Msb - Lsb + 1;
  constexpr bool S = Fx::sign;
  const Fx c{};
  static_assert(std::is_same_v<decltype(c.template range<Msb, Lsb>()), integer<N, S>>);
  Fx m{};
  using Ref = decltype(m.template range<Msb, Lsb>());
  static_assert(std::is_same_v<typename Ref::value_type, integer<N, S>>);
  static_assert(!std::is_same_v<Ref, integer<N, S>>);
  static_assert(std::is_same_v<decltype(Fx{}.template range<Msb, Lsb>()), integer<N, S>>);
  const std::string fmt =
      testref::describe<Fx>() + " range<" + std::to_string(Msb) + "," + std::to_string(Lsb) + ">";
  std::mt19937_64 rng(W * 100 + Msb * 10 + Lsb);
  for (const mpz_class& r : testref::sample_raws<Fx>(6)) {
    const Fx a = from_raw_mpz<Fx>(r);
    const mpz_class want = field_of(r, Lsb, N, S);
    Fx b = a;
    const integer<N, S> via_ref = b.template range<Msb, Lsb>();
    if (raw_of(a.template range<Msb, Lsb>()) != want || raw_of(via_ref) != want)
      f.add(fmt + " of raw " + r.get_str() + ": got " + raw_of(via_ref).get_str() + ", want " +
            want.get_str());
    // Writes: through the reference (both signednesses) and set_range.
    const mpz_class v = raw_of(testref::random_fixed<integer<N, S>>(rng));
    const mpz_class wx = with_field(r, Lsb, N, v, W, S);
    Fx x = a, y = a, z = a;
    x.template range<Msb, Lsb>() = from_raw_mpz<integer<N, S>>(v);
    y.template range<Msb, Lsb>() = from_raw_mpz<integer<N, !S>>(v);
    z.template set_range<Msb, Lsb>(from_raw_mpz<integer<N, false>>(v));
    if (raw_of(x) != wx || raw_of(y) != wx || raw_of(z) != wx)
      f.add(fmt + " of raw " + r.get_str() + " written with " + v.get_str() + ": got " +
            raw_of(x).get_str() + " / " + raw_of(y).get_str() + " / " + raw_of(z).get_str() +
            ", want " + wx.get_str());
  }
}

// Every (Msb, Lsb) of a 6-bit format, and a few of wide ones.
template <class Fx, int Msb, int Lsb>
void check_ranges_from(Failures& f) {
  if constexpr (Msb < Fx::width) {
    check_range<Fx, Msb, Lsb>(f);
    if constexpr (Lsb < Msb) {
      check_ranges_from<Fx, Msb, Lsb + 1>(f);
    } else {
      check_ranges_from<Fx, Msb + 1, 0>(f);
    }
  }
}

TEST(Range, EveryFieldOfSmallFormatsReadsAndWritesItsBits) {
  Failures f;
  check_ranges_from<integer<6, true>, 0, 0>(f);
  check_ranges_from<integer<5, false>, 0, 0>(f);
  check_ranges_from<fixed<6, 2, true, RND, SAT>, 0, 0>(f);
  check_ranges_from<fixed<4, -3, false>, 0, 0>(f);
  check_ranges_from<integer<1, true>, 0, 0>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong ranges; first: " << f.first;
}

TEST(Range, WideFormats) {
  Failures f;
  check_range<integer<130, true>, 129, 0>(f);
  check_range<integer<130, true>, 129, 67>(f);
  check_range<integer<130, false>, 100, 37>(f);
  check_range<fixed<70, 10, true>, 69, 64>(f);
  check_range<fixed<70, 10, false>, 31, 31>(f);
  check_range<integer<64, true>, 63, 1>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong ranges; first: " << f.first;
}

TEST(Range, RangeToRangeAndExamples) {
  integer<16, false> w = 0xabcd;
  integer<16, false> s{};
  s.range<15, 8>() = w.range<7, 0>();  // range_ref to range_ref
  s.set_range<7, 0>(w.range<15, 8>());
  EXPECT_EQ(s.to_int(), 0xcdab);
  const integer<16, false>& cw = w;
  EXPECT_EQ((cw.range<11, 8>().to_int()), 0xb);
  EXPECT_EQ((integer<8>(-128).range<7, 6>().to_int()), -2);  // signed like slc
  fixed<8, 4> x = -2.375;
  x.range<7, 4>() = integer<4, false>(3);  // integer bits of fixed<8, 4>
  EXPECT_EQ(x.to_double(), 3.625);
  static_assert(integer<8, false>(0xf0).range<7, 4>().to_int() == 0xf);
}

// shiftl<N>() of fixed: the pattern moved N places into max(W + N, 1) bits,
// same I; shiftr<N>() is shiftl<-N>().
template <class Fx, int N>
void check_shiftl(Failures& f) {
  constexpr int W = Fx::width, I = Fx::i_width, Wr = W + N > 1 ? W + N : 1;
  constexpr bool S = Fx::sign;
  const Fx c{};
  static_assert(std::is_same_v<decltype(c.template shiftl<N>()), fixed<Wr, I, S>>);
  static_assert(std::is_same_v<decltype(c.template shiftr<-N>()), fixed<Wr, I, S>>);
  for (const mpz_class& r : testref::sample_raws<Fx>(8)) {
    const Fx a = from_raw_mpz<Fx>(r);
    mpz_class moved;
    if (N >= 0) {
      mpz_mul_2exp(moved.get_mpz_t(), r.get_mpz_t(), static_cast<mp_bitcnt_t>(N));
    } else {
      mpz_fdiv_q_2exp(moved.get_mpz_t(), r.get_mpz_t(), static_cast<mp_bitcnt_t>(-N));
    }
    const mpz_class want = wrap_raw(moved, Wr, S);
    const auto got = a.template shiftl<N>();
    if (raw_of(got) != want || raw_of(a.template shiftr<-N>()) != want)
      f.add(testref::describe<Fx>() + " raw " + r.get_str() + " shiftl<" + std::to_string(N) +
            ">: got " + raw_of(got).get_str() + ", want " + want.get_str());
    // The value: unchanged for N >= 0, floored to F + N fraction bits below.
    if (W + N >= 1) {
      const mpq_class v = value_of(a);
      const mpq_class wv =
          N >= 0 ? v
                 : testref::scale2(mpq_class(floor_q(testref::scale2(v, W - I + N))), -(W - I + N));
      if (value_of(got) != wv)
        f.add(testref::describe<Fx>() + " raw " + r.get_str() + " shiftl<" + std::to_string(N) +
              "> value " + value_of(got).get_str() + ", want " + wv.get_str());
    }
  }
}

// integer's shiftl<N>(): the value times 2^N in integer<max(W + N, 1), S>.
template <int W, bool S, int N>
void check_integer_shiftl(Failures& f) {
  using T = integer<W, S>;
  constexpr int Wr = W + N > 1 ? W + N : 1;
  static_assert(std::is_same_v<decltype(T{}.template shiftl<N>()), integer<Wr, S>>);
  static_assert(std::is_same_v<decltype(T{}.template shiftr<-N>()), integer<Wr, S>>);
  for (const mpz_class& r : testref::sample_raws<T>(8)) {
    const T a = from_raw_mpz<T>(r);
    const mpq_class exact = testref::scale2(mpq_class(r), N);
    const mpz_class want = wrap_raw(floor_q(exact), Wr, S);
    if (raw_of(a.template shiftl<N>()) != want || raw_of(a.template shiftr<-N>()) != want)
      f.add("integer<" + std::to_string(W) + "," + std::to_string(S) + "> " + r.get_str() +
            " shiftl<" + std::to_string(N) + ">: got " + raw_of(a.template shiftl<N>()).get_str() +
            ", want " + want.get_str());
    // Exact whenever the result has room: always for N >= 0 and W + N >= 1.
    if (W + N >= 1 && want != floor_q(exact))
      f.add("integer shiftl<" + std::to_string(N) + "> of " + r.get_str() + " is not exact");
  }
}

TEST(Shiftl, FixedEveryValueOfSmallFormats) {
  Failures f;
  check_shiftl<fixed<6, 3, true>, 3>(f);
  check_shiftl<fixed<6, 3, true>, 0>(f);
  check_shiftl<fixed<6, 3, true>, -2>(f);
  check_shiftl<fixed<6, 3, true>, -5>(f);
  check_shiftl<fixed<6, 3, true>, -6>(f);  // one bit left: max(W + N, 1)
  check_shiftl<fixed<6, 3, true>, -9>(f);
  check_shiftl<fixed<7, -2, false>, 5>(f);
  check_shiftl<fixed<7, -2, false>, -3>(f);
  check_shiftl<fixed<5, 9, true, RND, SAT>, 2>(f);
  check_shiftl<fixed<1, 1, true>, 4>(f);
  check_shiftl<fixed<70, 20, true>, 70>(f);
  check_shiftl<fixed<70, 20, true>, -33>(f);
  check_shiftl<fixed<130, 64, false>, -129>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong shifts; first: " << f.first;
}

TEST(Shiftl, IntegerScalesByPowersOfTwo) {
  Failures f;
  check_integer_shiftl<6, true, 3>(f);
  check_integer_shiftl<6, true, -2>(f);
  check_integer_shiftl<6, true, -6>(f);
  check_integer_shiftl<7, false, 1>(f);
  check_integer_shiftl<7, false, -4>(f);
  check_integer_shiftl<64, true, 64>(f);
  check_integer_shiftl<64, false, -63>(f);
  check_integer_shiftl<100, true, -37>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong shifts; first: " << f.first;
  EXPECT_EQ((integer<8>(-3).shiftl<4>().to_int()), -48);
  EXPECT_EQ((integer<8>(-3).shiftr<1>().to_int()), -2);
  EXPECT_EQ((fixed<8, 4>(1.25).shiftl<2>().to_double()), 1.25);
  EXPECT_EQ((fixed<8, 4>(-1.3125).shiftr<3>().to_double()), -1.5);
}

// to_integer(): floor(value) in integer<max(I, 1), S>, for every mode.
template <class Fx>
void check_to_integer(Failures& f) {
  using T = integer<(Fx::i_width > 1 ? Fx::i_width : 1), Fx::sign>;
  static_assert(std::is_same_v<decltype(Fx{}.to_integer()), T>);
  for (const mpz_class& r : testref::sample_raws<Fx>(8)) {
    const Fx a = from_raw_mpz<Fx>(r);
    const mpz_class want = floor_q(value_of(a));
    if (raw_of(a.to_integer()) != want)
      f.add(testref::describe<Fx>() + " raw " + r.get_str() + " to_integer " +
            raw_of(a.to_integer()).get_str() + ", want " + want.get_str());
  }
}

TEST(ToInteger, FloorsIntoMaxIOneBits) {
  Failures f;
  testref::for_all_modes([&](auto q, auto o) {
    check_to_integer<fixed<7, 3, true, q.value, o.value>>(f);
    check_to_integer<fixed<6, 0, true, q.value, o.value>>(f);
    check_to_integer<fixed<6, -2, true, q.value, o.value>>(f);
    check_to_integer<fixed<6, 8, false, q.value, o.value>>(f);
    check_to_integer<fixed<5, 1, false, q.value, o.value>>(f);
  });
  check_to_integer<fixed<100, 70, true>>(f);
  check_to_integer<integer<9, true>>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong conversions; first: " << f.first;
  EXPECT_EQ((fixed<8, 4>(-2.5).to_integer().to_int()), -3);
}

TEST(TypeName, NamesTheParameters) {
  EXPECT_EQ((fixed<8, 4>::type_name()), "fixed<8,4,true,TRN,WRAP>");
  EXPECT_EQ((fixed<20, -3, false, RND_CONV_ODD, SAT_SYM>::type_name()),
            "fixed<20,-3,false,RND_CONV_ODD,SAT_SYM>");
  EXPECT_EQ((integer<8>::type_name()), "integer<8,true>");
  EXPECT_EQ((integer<130, false>::type_name()), "integer<130,false>");
  using P = decltype(integer<8>(1) * integer<8>(1));
  EXPECT_EQ(P::type_name(), "integer<16,true>");
  // Every mode by its name.
  testref::for_all_modes([&](auto q, auto o) {
    using Fx = fixed<5, 2, false, q.value, o.value>;
    EXPECT_EQ(Fx::type_name(), "fixed" + testref::describe<Fx>());
  });
}

}  // namespace
}  // namespace navion
