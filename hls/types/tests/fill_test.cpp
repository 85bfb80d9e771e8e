// bit_fill_hex and bit_fill against patterns built another way (GMP from
// the hex string, GMP from the words), and the error on a character that is
// not a hex digit.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "navion/types/fixed.h"
#include "reference.h"

namespace navion {
namespace {

using testref::Failures;
using testref::raw_of;
using testref::wrap_raw;

std::string random_hex(std::mt19937_64& rng, int digits) {
  static const char kDigits[] = "0123456789abcdefABCDEF";
  std::string s;
  for (int k = 0; k < digits; ++k) s += kDigits[rng() % 22];
  return s;
}

template <class Fx>
void check_fill_hex(Failures& f) {
  std::mt19937_64 rng(Fx::width * 7 + Fx::i_width);
  for (int t = 0; t < 200; ++t) {
    const std::string digits = random_hex(rng, static_cast<int>(rng() % 45));
    const std::string s = (t % 3 == 0 ? (t % 2 ? "0x" : "0X") : "") + digits;
    mpz_class want = 0;
    if (!digits.empty()) want.set_str(digits, 16);
    want = wrap_raw(want, Fx::width, Fx::sign);
    Fx x = Fx::max();
    x.bit_fill_hex(s.c_str());
    if (raw_of(x) != want)
      f.add(testref::describe<Fx>() + " \"" + s + "\": got " + raw_of(x).get_str() + ", want " +
            want.get_str());
  }
}

TEST(BitFillHex, LowBitsOfTheHexNumber) {
  Failures f;
  check_fill_hex<integer<1, false>>(f);
  check_fill_hex<integer<1, true>>(f);
  check_fill_hex<integer<3, true>>(f);
  check_fill_hex<integer<8, false>>(f);
  check_fill_hex<integer<13, true>>(f);
  check_fill_hex<integer<64, true>>(f);
  check_fill_hex<integer<65, false>>(f);
  check_fill_hex<integer<130, true>>(f);
  check_fill_hex<fixed<12, 4, true, RND, SAT>>(f);
  check_fill_hex<fixed<70, -5, false>>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong fills; first: " << f.first;
  integer<16, false> w;
  w.bit_fill_hex("abCD");
  EXPECT_EQ(w.to_int(), 0xabcd);
  fixed<8, 4> x;
  x.bit_fill_hex("0xDA");
  EXPECT_EQ(x.to_double(), -2.375);
  constexpr integer<12, false> kC = [] {
    integer<12, false> c{};
    c.bit_fill_hex("12345");  // high digits dropped
    return c;
  }();
  static_assert(kC.to_int() == 0x345);
}

TEST(BitFillHex, RejectsACharacterThatIsNotAHexDigit) {
  for (const std::string bad : {"g", "12 3", "0x1.8", "-1", "0xx1", "1_000", "x12"}) {
    integer<16, false> w = 7;
    try {
      w.bit_fill_hex(bad.c_str());
      ADD_FAILURE() << "\"" << bad << "\" was accepted as " << w.to_int();
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const std::size_t at =
          bad.find_first_not_of("0123456789abcdefABCDEF", bad.rfind("0x", 0) == 0 ? 2 : 0);
      EXPECT_NE(what.find("position " + std::to_string(at)), std::string::npos) << what;
      EXPECT_NE(what.find(std::string("'") + bad[at] + "'"), std::string::npos) << what;
      EXPECT_EQ(w.to_int(), 7) << "the value changed on a rejected string";
    }
  }
}

// bit_fill: M = min(ceil(W / 32), N) words, the first one most significant
// when bigendian, the last one otherwise.
template <class Fx, int N>
void check_fill_words(Failures& f) {
  constexpr int M = (Fx::width + 31) / 32 < N ? (Fx::width + 31) / 32 : N;
  std::mt19937_64 rng(Fx::width * 13 + N);
  for (int t = 0; t < 50; ++t) {
    int v[N];
    for (int& w : v) w = static_cast<int>(static_cast<std::uint32_t>(rng()));
    for (const bool big : {true, false}) {
      mpz_class want = 0;
      for (int k = 0; k < M; ++k) {  // from the most significant word
        const int idx = big ? k : M - 1 - k;
        want = want * testref::pow2(32) +
               mpz_class(static_cast<unsigned long>(static_cast<std::uint32_t>(v[idx])));
      }
      want = wrap_raw(want, Fx::width, Fx::sign);
      Fx x = Fx::min();
      x.bit_fill(v, big);
      if (raw_of(x) != want)
        f.add(testref::describe<Fx>() + " N " + std::to_string(N) + " big " + std::to_string(big) +
              ": got " + raw_of(x).get_str() + ", want " + want.get_str());
    }
  }
}

TEST(BitFill, WordsInEitherOrder) {
  Failures f;
  check_fill_words<integer<80, false>, 3>(f);
  check_fill_words<integer<80, true>, 5>(f);  // more words than needed
  check_fill_words<integer<80, true>, 2>(f);  // fewer: high bits 0
  check_fill_words<integer<32, true>, 1>(f);
  check_fill_words<integer<5, false>, 2>(f);
  check_fill_words<fixed<70, 3, true, RND_CONV, SAT_SYM>, 3>(f);
  check_fill_words<integer<130, false>, 4>(f);
  check_fill_words<integer<130, true>, 5>(f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong fills; first: " << f.first;
  integer<80, false> x;
  const int vec[] = {static_cast<int>(0xffffa987u), 0x6543210f, static_cast<int>(0xedcba987u)};
  x.bit_fill(vec);
  EXPECT_EQ(x.slc<16>(64).to_int(), 0xa987);
  EXPECT_EQ(x.slc<32>(32).to_int64(), 0x6543210f);
  EXPECT_EQ(x.slc<32>(0).to_int64(), 0xedcba987);
}

}  // namespace
}  // namespace navion
