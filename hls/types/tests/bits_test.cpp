// Bit-level interface: bit reads and writes, slc and set_slc at C++ and
// integer<W, S> positions (inside, above and below the width),
// bit_complement, leading_sign, the reductions and reverse, against the
// two's-complement bits of GMP integers.
#include <gtest/gtest.h>

#include <bit>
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

// Bit k of the infinite two's-complement pattern of raw (GMP's own
// convention), with zeros below bit 0.
bool ref_bit(const mpz_class& raw, long k) {
  return k >= 0 && mpz_tstbit(raw.get_mpz_t(), static_cast<mp_bitcnt_t>(k)) != 0;
}

// The integer of W bits and signedness S whose bit i is bits(i).
template <class Bits>
mpz_class from_bits(int W, bool S, Bits bits) {
  mpz_class r = 0;
  for (int i = W - 1; i >= 0; --i) r = 2 * r + (bits(i) ? 1 : 0);
  if (S && bits(W - 1)) r -= pow2(W);
  return r;
}

template <class Fx>
std::vector<mpz_class> probe_raws() {
  std::vector<mpz_class> v;
  const mpz_class lo = Fx::sign ? mpz_class(-pow2(Fx::width - 1)) : mpz_class(0);
  if (Fx::width <= 7) {
    for (mpz_class r = lo; r < lo + pow2(Fx::width); ++r) v.push_back(r);
  } else {
    std::mt19937_64 rng(Fx::width + 7);
    v = {lo, lo + pow2(Fx::width) - 1, mpz_class(0), mpz_class(1)};
    for (int k = 0; k < 30; ++k) v.push_back(raw_of(testref::random_fixed<Fx>(rng)));
  }
  for (mpz_class& r : v) r = raw_of(from_raw_mpz<Fx>(r));  // into the format's range
  return v;
}

// Reads and writes of single bits at index n (value nv).
template <class Fx, class Ix>
void check_bit_index(const Ix& n, long nv, Failures& fail) {
  constexpr int W = Fx::width;
  for (const mpz_class& r : probe_raws<Fx>()) {
    const Fx a = from_raw_mpz<Fx>(r);
    const bool want = nv >= W ? (Fx::sign && r < 0) : ref_bit(r, nv);
    if (a[n] != want)
      fail.add(testref::describe<Fx>() + " raw " + r.get_str() + " bit " + std::to_string(nv) +
               " read " + std::to_string(a[n]));
    Fx x = a;
    x[n] = !want;
    Fx y = a;
    y[n] = x[n];  // bit_ref to bit_ref
    const mpz_class wx =
        from_bits(W, Fx::sign, [&](int i) { return i == nv ? !want : ref_bit(r, i); });
    if (raw_of(x) != wx || raw_of(y) != wx)
      fail.add(testref::describe<Fx>() + " raw " + r.get_str() + " bit " + std::to_string(nv) +
               " written: got " + raw_of(x).get_str() + ", want " + wx.get_str());
  }
}

// slc<WS>(n) and set_slc(n, v) at position n (value nv).
template <class Fx, int WS, class Ix>
void check_slices_at(const Ix& n, long nv, Failures& fail) {
  constexpr int W = Fx::width;
  constexpr bool S = Fx::sign;
  static_assert(std::is_same_v<decltype(Fx{}.template slc<WS>(n)), integer<WS, S>>);
  for (const mpz_class& r : probe_raws<Fx>()) {
    const Fx a = from_raw_mpz<Fx>(r);
    // Above the width the sign fill, below bit 0 zeros.
    auto src = [&](long k) { return k >= W ? (S && r < 0) : ref_bit(r, k); };
    const mpz_class ws = from_bits(WS, S, [&](int i) { return src(nv + i); });
    if (raw_of(a.template slc<WS>(n)) != ws)
      fail.add(testref::describe<Fx>() + " raw " + r.get_str() + " slc<" + std::to_string(WS) +
               ">(" + std::to_string(nv) + "): got " + raw_of(a.template slc<WS>(n)).get_str() +
               ", want " + ws.get_str());
    for (int p = -4; p < 4; ++p) {
      const integer<3, true> v(p);
      Fx x = a;
      x.set_slc(n, v);
      const mpz_class wx = from_bits(W, S, [&](int i) {
        const long j = i - nv;
        return (j >= 0 && j < 3) ? ref_bit(p, j) : ref_bit(r, i);
      });
      if (raw_of(x) != wx)
        fail.add(testref::describe<Fx>() + " raw " + r.get_str() + " set_slc(" +
                 std::to_string(nv) + ", " + std::to_string(p) + "): got " + raw_of(x).get_str() +
                 ", want " + wx.get_str());
    }
  }
}

template <class Fx>
void expect_indices() {
  constexpr int W = Fx::width;
  Failures f;
  for (int k = -3; k <= W + 3; ++k) {
    check_bit_index<Fx>(k, k, f);
    check_slices_at<Fx, 3>(k, k, f);
    check_slices_at<Fx, W + 2>(k, k, f);
    check_bit_index<Fx>(integer<10, true>(k), k, f);
    check_slices_at<Fx, 3>(integer<10, true>(k), k, f);
    check_slices_at<Fx, 3>(static_cast<long long>(k), k, f);
    if (k >= 0) {
      check_bit_index<Fx>(static_cast<unsigned>(k), k, f);
      check_bit_index<Fx>(integer<10, false>(k), k, f);
      check_slices_at<Fx, 3>(integer<10, false>(k), k, f);
      check_slices_at<Fx, 3>(static_cast<unsigned char>(k), k, f);
    }
  }
  // Far outside: a huge unsigned position is above the width, INT_MIN below.
  check_bit_index<Fx>(0x80000000u, 1L << 31, f);
  check_bit_index<Fx>(~0ULL, 1L << 40, f);
  check_bit_index<Fx>(integer<70, false>::max(), 1L << 40, f);
  check_bit_index<Fx>(-2147483647 - 1, -(1L << 31), f);
  check_slices_at<Fx, 3>(0x80000000u, 1L << 31, f);
  check_slices_at<Fx, 3>(-2147483647 - 1, -(1L << 31), f);
  check_slices_at<Fx, 3>(integer<70, true>::min(), -(1L << 40), f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong bit accesses; first: " << f.first;
}

TEST(Bits, IndicesOfEveryKind) {
  expect_indices<fixed<6, 3, true>>();
  expect_indices<fixed<5, -2, false>>();
  expect_indices<integer<6, true>>();
  expect_indices<integer<5, false>>();
  expect_indices<fixed<1, 1, true>>();
  expect_indices<integer<1, false>>();
}

TEST(Bits, IndicesOfWideFormats) {
  expect_indices<fixed<70, 30, true>>();
  expect_indices<integer<130, false>>();
}

// bit_complement, leading_sign, and_/or_/xor_reduce (and reverse for
// integers) of every probed value.
template <class Fx>
void expect_bit_functions() {
  constexpr int W = Fx::width;
  constexpr bool S = Fx::sign;
  static_assert(Fx::length() == W);
  using Lz = decltype(Fx{}.leading_sign());
  // ac_fixed's width: enough for the largest count (W - 1 signed, W
  // unsigned).
  constexpr int lz_w = std::max(1, static_cast<int>(std::bit_width(static_cast<unsigned>(W - S))));
  static_assert(std::is_same_v<Lz, integer<lz_w, false>>);
  Failures f;
  for (const mpz_class& r : probe_raws<Fx>()) {
    const Fx a = from_raw_mpz<Fx>(r);
    const std::string at = testref::describe<Fx>() + " raw " + r.get_str() + ": ";
    const auto c = a.bit_complement();
    using C = std::remove_const_t<decltype(c)>;
    static_assert(C::width == W && C::i_width == Fx::i_width && !C::sign);
    if (raw_of(c) != from_bits(W, false, [&](int i) { return !ref_bit(r, i); }))
      f.add(at + "bit_complement " + raw_of(c).get_str());
    // Leading sign bits below the sign bit (signed) or leading zeros.
    const bool top = ref_bit(r, W - 1);
    int n = 0;
    for (int i = S ? W - 2 : W - 1; i >= 0 && ref_bit(r, i) == (S && top); --i) ++n;
    bool all = false;
    const auto ls = a.leading_sign(all);
    if (raw_of(ls) != n || raw_of(a.leading_sign()) != n || all != (n == W - S))
      f.add(at + "leading_sign " + raw_of(ls).get_str() + " all " + std::to_string(all) +
            ", want " + std::to_string(n));
    int ones = 0;
    for (int i = 0; i < W; ++i) ones += ref_bit(r, i);
    if (a.and_reduce() != (ones == W) || a.or_reduce() != (ones > 0) ||
        a.xor_reduce() != (ones % 2 == 1))
      f.add(at + "reductions with " + std::to_string(ones) + " ones");
    if constexpr (W == Fx::i_width) {
      const integer<W, S> i = a;
      static_assert(std::is_same_v<decltype(i.reverse()), integer<W, S>>);
      static_assert(std::is_same_v<decltype(i.bit_complement()), integer<W, false>>);
      if (raw_of(i.reverse()) != from_bits(W, S, [&](int k) { return ref_bit(r, W - 1 - k); }))
        f.add(at + "reverse " + raw_of(i.reverse()).get_str());
    }
  }
  EXPECT_EQ(f.count, 0) << f.count << " wrong results; first: " << f.first;
}

TEST(Bits, ComplementLeadingSignReductionsReverse) {
  expect_bit_functions<fixed<6, 3, true>>();
  expect_bit_functions<fixed<7, 9, false>>();
  expect_bit_functions<integer<7, true>>();
  expect_bit_functions<integer<6, false>>();
  expect_bit_functions<integer<1, true>>();
  expect_bit_functions<integer<1, false>>();
  expect_bit_functions<integer<8, false>>();
  expect_bit_functions<integer<9, true>>();
  expect_bit_functions<fixed<100, 20, true>>();
  expect_bit_functions<integer<64, false>>();
  expect_bit_functions<integer<130, true>>();
}

TEST(Bits, Examples) {
  EXPECT_EQ(integer<8>(1).leading_sign().to_int(), 6);
  EXPECT_EQ((integer<8, false>(1).leading_sign().to_int()), 7);
  EXPECT_EQ(integer<8>(-1).leading_sign().to_int(), 7);
  EXPECT_EQ((integer<8, false>(0x81).reverse().to_int()), 0x81);
  EXPECT_EQ((integer<8, false>(0x01).reverse().to_int()), 0x80);
  EXPECT_EQ((fixed<8, 4>(1.25).bit_complement().to_double()), 14.6875);
  EXPECT_TRUE(integer<4>(-1).and_reduce());
  EXPECT_TRUE((fixed<4, 2>(0.25).xor_reduce()));
}

}  // namespace
}  // namespace navion
