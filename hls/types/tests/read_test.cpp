// Reading from a stream (navion/types/io.h): every value of small formats
// read back from each form to_string writes, decimal text converted with
// every rounding and overflow mode against the exact rational (GMP), and
// bad input setting failbit.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

#include "navion/types/fixed.h"
#include "navion/types/io.h"
#include "reference.h"

namespace navion {
namespace {

using testref::Failures;
using testref::from_raw_mpz;
using testref::raw_of;

template <class Fx>
void check_round_trip(Failures& f) {
  for (const mpz_class& r : testref::sample_raws<Fx>(8)) {
    const Fx a = from_raw_mpz<Fx>(r);
    for (const base_mode b : {DEC, HEX, OCT, BIN}) {
      const std::string text = to_string(a, b);
      std::istringstream is(text + " tail");
      Fx x{};
      is >> x;
      std::string rest;
      is >> rest;
      if (is.fail() || raw_of(x) != r || rest != "tail")
        f.add(testref::describe<Fx>() + " \"" + text + "\": read raw " + raw_of(x).get_str() +
              " fail " + std::to_string(is.fail()) + " rest \"" + rest + "\", want " + r.get_str());
    }
  }
}

TEST(Read, EveryValueFromEachWrittenForm) {
  Failures f;
  check_round_trip<fixed<8, 4, true>>(f);
  check_round_trip<fixed<7, -2, false>>(f);
  check_round_trip<fixed<6, 9, true, RND, SAT>>(f);
  check_round_trip<fixed<5, 0, true>>(f);
  check_round_trip<integer<8, true>>(f);
  check_round_trip<integer<7, false>>(f);
  check_round_trip<integer<1, true>>(f);
  check_round_trip<fixed<70, 20, true>>(f);
  check_round_trip<fixed<130, 129, false>>(f);
  check_round_trip<integer<130, true>>(f);
  EXPECT_EQ(f.count, 0) << f.count << " values not read back; first: " << f.first;
}

// A random decimal: sign, up to `id` integer digits, up to `fd` fraction
// digits.
std::string random_decimal(std::mt19937_64& rng, int id, int fd) {
  std::string s = (rng() % 2) ? "-" : (rng() % 4 == 0 ? "+" : "");
  const int ni = static_cast<int>(rng() % (id + 1)), nf = static_cast<int>(rng() % (fd + 1));
  for (int k = 0; k < ni; ++k) s += static_cast<char>('0' + rng() % 10);
  if (nf > 0 || ni == 0) {
    s += '.';
    for (int k = 0; k < (nf > 0 ? nf : 1); ++k) s += static_cast<char>('0' + rng() % 10);
  }
  return s;
}

mpq_class exact_decimal(const std::string& s) {
  const bool neg = s[0] == '-';
  const std::string body = (s[0] == '-' || s[0] == '+') ? s.substr(1) : s;
  const std::size_t dot = body.find('.');
  const std::string ip = body.substr(0, dot);
  const std::string fp = dot == std::string::npos ? "" : body.substr(dot + 1);
  mpz_class num = 0, den = 1;
  for (const char c : ip + fp) num = num * 10 + (c - '0');
  for (std::size_t k = 0; k < fp.size(); ++k) den *= 10;
  mpq_class q(num, den);
  q.canonicalize();
  return neg ? mpq_class(-q) : q;
}

template <class Fx>
void check_decimal(std::mt19937_64& rng, Failures& f) {
  constexpr int W = Fx::width, I = Fx::i_width;
  for (int t = 0; t < 150; ++t) {
    // Around the format's range and precision, and far beyond both.
    const int id = (t % 10 == 0) ? 45 : (I > 0 ? I / 3 + 2 : 1);
    const int fd = (t % 7 == 0) ? 60 : ((W - I) > 0 ? (W - I) / 3 + 2 : 1);
    const std::string s = random_decimal(rng, id, fd);
    const mpq_class v = exact_decimal(s);
    const mpz_class want = testref::convert_ref(v, W, I, Fx::sign, Fx::q_mode_v, Fx::o_mode_v);
    std::istringstream is(s);
    Fx x{};
    is >> x;
    if (is.fail() || raw_of(x) != want)
      f.add(testref::describe<Fx>() + " \"" + s + "\": got raw " + raw_of(x).get_str() + " fail " +
            std::to_string(is.fail()) + ", want " + want.get_str());
  }
}

TEST(Read, DecimalTextConvertsWithEveryMode) {
  Failures f;
  std::mt19937_64 rng(11);
  testref::for_all_modes([&](auto q, auto o) {
    check_decimal<fixed<8, 4, true, q.value, o.value>>(rng, f);
    check_decimal<fixed<7, 7, false, q.value, o.value>>(rng, f);
    check_decimal<fixed<6, -3, true, q.value, o.value>>(rng, f);
    check_decimal<fixed<5, 9, true, q.value, o.value>>(rng, f);
    check_decimal<fixed<40, 12, false, q.value, o.value>>(rng, f);
  });
  check_decimal<integer<64, true>>(rng, f);
  check_decimal<integer<100, false>>(rng, f);
  EXPECT_EQ(f.count, 0) << f.count << " wrong conversions; first: " << f.first;
}

TEST(Read, Examples) {
  std::istringstream is("-2.375 0xD.A 0xFE 0.1 12.5,");
  fixed<8, 4> a, b;
  integer<8> c;
  fixed<8, 4, true, RND, SAT> d;
  integer<8> e;
  is >> a >> b >> c >> d >> e;
  EXPECT_FALSE(is.fail());
  EXPECT_EQ(a.to_double(), -2.375);
  EXPECT_EQ(b.to_double(), -2.375);
  EXPECT_EQ(c.to_int(), -2);
  EXPECT_EQ(d.to_double(), 0.125);  // 1.6 LSB rounds to 2
  EXPECT_EQ(e.to_int(), 12);        // floor, as integer<8>(12.5)
  EXPECT_EQ(is.peek(), ',');        // reading stops at the first other character
}

TEST(Read, BadInputSetsFailbitAndKeepsTheValue) {
  for (const std::string bad :
       {"", "-", "+.", ".", "0x", "0x.", "abc", "0x1FE", "0b2", "0o9", "0x.08", "- 1", "0b.1001"}) {
    std::istringstream is(bad);
    integer<8> x = 5;
    is >> x;
    EXPECT_TRUE(is.fail()) << "\"" << bad << "\" read as " << x.to_int();
    EXPECT_EQ(x.to_int(), 5) << "\"" << bad << "\" changed the value";
  }
  // Fraction bits below the LSB of fixed<8, 4> in a pattern.
  std::istringstream is("0x1.08");
  fixed<8, 4> y = 1;
  is >> y;
  EXPECT_TRUE(is.fail());
  EXPECT_EQ(y.to_double(), 1.0);
}

}  // namespace
}  // namespace navion
