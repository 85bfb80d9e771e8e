// Exact reference arithmetic for the fixed-point type tests, on GMP
// rationals. Quantization is defined here from its meaning (nearest value
// with a tie rule, or a direction), not from the qb/r bit formulas the
// library uses, so the two are independent.
#pragma once

#include <gmpxx.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "navion/types/fixed.h"

namespace navion::testref {

inline mpz_class pow2(int k) {
  mpz_class r = 1;
  mpz_mul_2exp(r.get_mpz_t(), r.get_mpz_t(), static_cast<unsigned>(k));
  return r;
}

// x * 2^k for any integer k, exactly.
inline mpq_class scale2(const mpq_class& x, int k) {
  mpq_class r = x;
  if (k >= 0) {
    mpq_mul_2exp(r.get_mpq_t(), x.get_mpq_t(), static_cast<unsigned>(k));
  } else {
    mpq_div_2exp(r.get_mpq_t(), x.get_mpq_t(), static_cast<unsigned>(-k));
  }
  return r;
}

inline mpz_class floor_q(const mpq_class& y) {
  mpz_class r;
  mpz_fdiv_q(r.get_mpz_t(), y.get_num_mpz_t(), y.get_den_mpz_t());
  return r;
}

// The raw integer of a fixed value, read bit by bit through the public API.
template <class Fx>
mpz_class raw_of(const Fx& x) {
  mpz_class r = 0;
  for (int k = Fx::width - 1; k >= 0; --k) {
    r *= 2;
    if (x[k]) r += 1;
  }
  if (Fx::sign && x[Fx::width - 1]) r -= pow2(Fx::width);
  return r;
}

template <class Fx>
mpq_class value_of(const Fx& x) {
  return scale2(mpq_class(raw_of(x)), -Fx::f_width);
}

// A fixed value with the given raw integer (taken modulo 2^W).
template <class Fx>
Fx from_raw_mpz(const mpz_class& raw) {
  mpz_class m;
  mpz_fdiv_r_2exp(m.get_mpz_t(), raw.get_mpz_t(), Fx::width);
  Fx x{};
  for (int k = 0; k < Fx::width; ++k) x[k] = mpz_tstbit(m.get_mpz_t(), k) != 0;
  return x;
}

// Quantize y = value * 2^F (an exact rational) to an integer with mode Q.
inline mpz_class quantize_ref(const mpq_class& y, bool negative, q_mode q) {
  mpz_class fl = floor_q(y);  // not const: returned by move
  const mpq_class frac = y - mpq_class(fl);
  const mpq_class half(1, 2);
  const bool above = frac > half, tie = frac == half, any = frac > 0;
  const bool even = mpz_even_p(fl.get_mpz_t()) != 0;
  switch (q) {
    case TRN:
      return fl;
    case RND:
      return (above || tie) ? fl + 1 : fl;
    case TRN_ZERO:
      return (negative && any) ? fl + 1 : fl;
    case RND_ZERO:
      return (above || (tie && negative)) ? fl + 1 : fl;
    case RND_INF:
      return (above || (tie && !negative)) ? fl + 1 : fl;
    case RND_MIN_INF:
      return above ? fl + 1 : fl;
    case RND_CONV:
      return (above || (tie && !even)) ? fl + 1 : fl;
    case RND_CONV_ODD:
      return (above || (tie && even)) ? fl + 1 : fl;
  }
  return fl;
}

// The raw integer of value x stored into <W, I, S> with Q and O.
inline mpz_class convert_ref(const mpq_class& x, int W, int I, bool S, q_mode q, o_mode o) {
  mpz_class r = quantize_ref(scale2(x, W - I), x < 0, q);  // not const: returned by move
  const mpz_class hi = S ? pow2(W - 1) - 1 : pow2(W) - 1;
  const mpz_class lo = S ? mpz_class(-pow2(W - 1)) : mpz_class(0);
  switch (o) {
    case WRAP: {
      mpz_class m;
      mpz_fdiv_r_2exp(m.get_mpz_t(), r.get_mpz_t(), W);
      if (S && m > hi) m -= pow2(W);
      return m;
    }
    case SAT:
      return r > hi ? hi : (r < lo ? lo : r);
    case SAT_ZERO:
      return (r > hi || r < lo) ? mpz_class(0) : r;
    case SAT_SYM: {
      const mpz_class l = S ? mpz_class(-hi) : lo;
      return r > hi ? hi : (r < l ? l : r);
    }
  }
  return r;
}

[[gnu::noinline]] inline std::string describe_format(int w, int i, bool s, q_mode q, o_mode o) {
  return "<" + std::to_string(w) + "," + std::to_string(i) + "," + (s ? "true" : "false") + "," +
         name(q) + "," + name(o) + ">";
}

template <class Fx>
std::string describe() {
  return describe_format(Fx::width, Fx::i_width, Fx::sign, Fx::q_mode_v, Fx::o_mode_v);
}

// Compile-time iteration over all quantization and overflow modes.
template <class F, int... Qs, int... Os>
void for_modes_impl(F&& f, std::integer_sequence<int, Qs...>, std::integer_sequence<int, Os...>) {
  auto per_q = [&](auto qc) {
    (f(qc, std::integral_constant<o_mode, static_cast<o_mode>(Os)>{}), ...);
  };
  (per_q(std::integral_constant<q_mode, static_cast<q_mode>(Qs)>{}), ...);
}
template <class F>
void for_all_modes(F&& f) {
  for_modes_impl(f, std::make_integer_sequence<int, 8>{}, std::make_integer_sequence<int, 4>{});
}

// A random raw pattern of Fx's width.
template <class Fx>
Fx random_fixed(std::mt19937_64& rng) {
  Fx x{};
  for (int k = 0; k < Fx::width; k += 32) {
    x.set_slc(k, integer<32, false>(static_cast<std::uint32_t>(rng())));
  }
  return x;
}

// The raw values a format is checked on: every one up to `all_up_to` bits,
// else the extremes, 0, +-1 and random ones; each in the format's range.
template <class Fx>
std::vector<mpz_class> sample_raws(int all_up_to = 8) {
  std::vector<mpz_class> v;
  const mpz_class lo = Fx::sign ? mpz_class(-pow2(Fx::width - 1)) : mpz_class(0);
  if (Fx::width <= all_up_to) {
    for (mpz_class r = lo; r < lo + pow2(Fx::width); ++r) v.push_back(r);
  } else {
    std::mt19937_64 rng(static_cast<std::uint64_t>(Fx::width) * 31 + Fx::i_width + 1000);
    v = {lo, lo + pow2(Fx::width) - 1, mpz_class(0), mpz_class(1), mpz_class(-1)};
    for (int k = 0; k < 60; ++k) v.push_back(raw_of(random_fixed<Fx>(rng)));
  }
  for (mpz_class& r : v) r = raw_of(from_raw_mpz<Fx>(r));
  return v;
}

// raw read as a W-bit pattern of signedness S: raw modulo 2^W, then signed.
inline mpz_class wrap_raw(const mpz_class& raw, int W, bool S) {
  mpz_class m;
  mpz_fdiv_r_2exp(m.get_mpz_t(), raw.get_mpz_t(), static_cast<mp_bitcnt_t>(W));
  if (S && m >= pow2(W - 1)) m -= pow2(W);
  return m;
}

// Failed cases of a sweep: how many and the first, for one message.
struct Failures {
  long count = 0;
  std::string first;
  void add(const std::string& what) {
    if (count++ == 0) first = what;
  }
};

}  // namespace navion::testref
