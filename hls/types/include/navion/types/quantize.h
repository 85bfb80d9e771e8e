// Conversion of raw values between fixed-point formats and from/to double:
// align the binary point, quantize with the target's Q, then apply the
// target's O (see modes.h). Everything here is exact integer arithmetic on
// raw_t, identical under both storages.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include "navion/types/modes.h"
#include "navion/types/raw.h"

namespace navion::detail {

// Whether the floor value must be incremented by one LSB.
template <q_mode Q>
constexpr bool round_up(bool qb, bool r, bool s, bool lsb) {
  if constexpr (Q == TRN) return false;
  if constexpr (Q == RND) return qb;
  if constexpr (Q == TRN_ZERO) return s && (qb || r);
  if constexpr (Q == RND_ZERO) return qb && (s || r);
  if constexpr (Q == RND_INF) return qb && (!s || r);
  if constexpr (Q == RND_MIN_INF) return qb && r;
  if constexpr (Q == RND_CONV) return qb && (lsb || r);
  if constexpr (Q == RND_CONV_ODD) return qb && (!lsb || r);
  return false;
}

// Fit an exact integer v (a K-bit signed raw) into W bits of signedness S
// with overflow mode O.
template <int W, bool S, o_mode O, int K>
constexpr raw_t<W, S> fit(const raw_t<K, true>& v) {
  static_assert(K > W, "working width must exceed the target width");
  if constexpr (O == WRAP) {
    return cast<W, S>(v);
  } else {
    const raw_t<K, true> hi = max_value<K, W, S>();
    const raw_t<K, true> lo = min_value<K, W, S>();
    const bool over = v > hi;
    const bool under = v < lo || (O == SAT_SYM && S && v == lo);
    if constexpr (O == SAT_ZERO) {
      return (over || under) ? zero<W, S>() : cast<W, S>(v);
    } else {
      const raw_t<K, true> low_limit = (O == SAT_SYM && S) ? lo + one<K, true>() : lo;
      return cast<W, S>(over ? hi : (under ? low_limit : v));
    }
  }
}

// The source format's range maps into the target's without overflow (so the
// check can be left out). Rounding up by one LSB may need one more bit.
template <int W, int I, bool S, q_mode Q, o_mode O, int W1, int I1, bool S1>
constexpr bool always_fits() {
  const bool deletes = (W1 - I1) > (W - I);
  const int need = I1 + ((S && !S1) ? 1 : 0) + ((deletes && Q != TRN && Q != TRN_ZERO) ? 1 : 0);
  if (!S && S1) return false;
  if (O == SAT_SYM && S) return I > need;  // the minimum itself must be unreachable
  return I >= need;
}

// Raw of format (W1, I1, S1) to raw of format (W, I, S) with Q and O.
template <int W, int I, bool S, q_mode Q, o_mode O, int W1, int I1, bool S1>
constexpr raw_t<W, S> requantize(const raw_t<W1, S1>& x) {
  constexpr int F = W - I, F1 = W1 - I1;
  constexpr int d = F1 - F;  // fraction bits deleted (> 0) or added (< 0)
  constexpr int K = imax(imax(W1 + imax(-d, 0), d + 1), W) + 2;
  using R = raw_t<K, true>;
  R v;
  if constexpr (d > 0) {
    const R sx = cast<K, true>(x);
    v = shr<K, true>(sx, d);
    if constexpr (Q != TRN) {
      const bool qb = bit<K, true>(sx, d - 1);
      const bool r = (sx & ones<K, true>(d - 1)) != zero<K, true>();
      const bool s = sx < zero<K, true>();
      const bool lsb = bit<K, true>(v, 0);
      v = v + cast<K, true>(round_up<Q>(qb, r, s, lsb));
    }
  } else {
    v = shl<K, true>(cast<K, true>(x), -d);
  }
  if constexpr (always_fits<W, I, S, Q, O, W1, I1, S1>()) {
    return cast<W, S>(v);
  } else {
    return fit<W, S, O, K>(v);
  }
}

// --- double ---------------------------------------------------------------
//
// A finite double is m * 2^e with m a 54-bit signed integer; it converts
// exactly as a fixed-point value with -e fraction bits would. NaN gives 0.
// +-infinity gives the largest / smallest value for WRAP and SAT, +-max for
// SAT_SYM and 0 for SAT_ZERO.
template <int W, int I, bool S, q_mode Q, o_mode O>
constexpr raw_t<W, S> from_double(double x) {
  constexpr int K = imax(W, 64) + 2;
  using R = raw_t<K, true>;
  const std::uint64_t b = std::bit_cast<std::uint64_t>(x);
  const bool neg = (b >> 63) != 0;
  const int biased = static_cast<int>((b >> 52) & 0x7ff);
  const std::uint64_t frac = b & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0x7ff) {
    if (frac != 0) return zero<W, S>();  // NaN
    if constexpr (O == SAT_ZERO) return zero<W, S>();
    const R huge = shl<K, true>(one<K, true>(), K - 2);
    return fit<W, S, (O == SAT_SYM ? SAT_SYM : SAT), K>(neg ? -huge : huge);
  }
  if (biased == 0 && frac == 0) return zero<W, S>();
  // x = mant * 2^exp2 exactly.
  const std::int64_t mag =
      static_cast<std::int64_t>(biased == 0 ? frac : (frac | (std::uint64_t{1} << 52)));
  const std::int64_t mant = neg ? -mag : mag;
  const int exp2 = (biased == 0 ? 1 : biased) - 1075;
  const int d = -exp2 - (W - I);  // bits of mant below the target LSB
  if (d > 0) {
    std::int64_t t;
    bool qb, r;
    if (d >= 56) {  // every mantissa bit is deleted, with sign bits above them
      t = neg ? -1 : 0;
      qb = neg;
      r = true;
    } else {
      t = mant >> d;
      qb = ((mant >> (d - 1)) & 1) != 0;
      r = (mant & ((std::int64_t{1} << (d - 1)) - 1)) != 0;
    }
    t += round_up<Q>(qb, r, neg, (t & 1) != 0) ? 1 : 0;
    return fit<W, S, O, K>(cast<K, true>(t));
  }
  const int s = -d;  // left shift
  if (s > K - 54) {
    // Only normal doubles get here (|mant| >= 2^52), so |x| >= 2^(K-1):
    // beyond W bits (K - 2 >= W) in every mode; WRAP keeps the low W bits,
    // which are all zero once s >= W.
    if constexpr (O == WRAP) {
      return s >= W ? zero<W, S>() : cast<W, S>(shl<K, true>(cast<K, true>(mant), s));
    } else {
      const R huge = shl<K, true>(one<K, true>(), K - 2);
      return fit<W, S, O, K>(neg ? -huge : huge);
    }
  }
  return fit<W, S, O, K>(shl<K, true>(cast<K, true>(mant), s));
}

// The sign of x * 2^-F - d (-1, 0 or 1), exactly, for a raw x of W bits with
// F fraction bits; 2 when d is NaN (unordered). d is split as from_double
// splits it: mag * 2^s LSBs of x, floored to t LSBs with `inexact` when
// bits below the LSB were dropped; x < t, x > t or x == t then decides.
template <int W, int F, bool S>
constexpr int compare_double(const raw_t<W, S>& x, double d) {
  constexpr int K = imax(W, 64) + 2;
  using R = raw_t<K, true>;
  const std::uint64_t b = std::bit_cast<std::uint64_t>(d);
  const bool neg = (b >> 63) != 0;
  const int biased = static_cast<int>((b >> 52) & 0x7ff);
  const std::uint64_t frac = b & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0x7ff) return frac != 0 ? 2 : (neg ? 1 : -1);
  const R xv = cast<K, true>(x);
  R t = zero<K, true>();
  bool inexact = false;
  if (biased != 0 || frac != 0) {
    const std::uint64_t mag = biased == 0 ? frac : (frac | (std::uint64_t{1} << 52));
    const int s = (biased == 0 ? 1 : biased) - 1075 + F;  // |d| = mag * 2^s LSBs
    if (s >= 0) {
      // |d| >= 2^(bit_width(mag) - 1 + s) LSBs; from 2^W up it is beyond
      // every value of x.
      if (static_cast<int>(std::bit_width(mag)) - 1 + s >= W) return neg ? 1 : -1;
      t = shl<K, true>(cast<K, true>(mag), s);
      if (neg) t = -t;
    } else if (-s >= 64) {  // 0 < |d| < 2^-11 LSB
      t = neg ? cast<K, true>(-1) : zero<K, true>();
      inexact = true;
    } else {
      const R q = cast<K, true>(mag >> -s);
      inexact = (mag & ((std::uint64_t{1} << -s) - 1)) != 0;
      t = neg ? -(q + cast<K, true>(inexact)) : q;
    }
  }
  if (xv < t) return -1;
  if (xv > t) return 1;
  return inexact ? -1 : 0;
}

// Raw of W bits with F fraction bits to the nearest double (ties to even).
// Exact when the value has at most 53 significant bits; correctly rounded
// otherwise, except for results below 2^-1022 (subnormal), which may round
// twice.
template <int W, int F, bool S>
double to_double(const raw_t<W, S>& x) {
  if constexpr (W <= 63 || (W == 64 && S)) {
    const double d = static_cast<double>(static_cast<std::int64_t>(cast<64, true>(x)));
    return std::ldexp(d, -F);
  } else if constexpr (W == 64 && !S) {
    const double d = static_cast<double>(static_cast<std::uint64_t>(x));
    return std::ldexp(d, -F);
  } else {
    constexpr int K = W + 1;
    const raw_t<K, true> v = cast<K, true>(x);
    const bool neg = v < zero<K, true>();
    const raw_t<K, true> m = neg ? -v : v;
    const int p = top_bit<K, true>(m);
    if (p < 0) return 0.0;
    int shift = 0;
    std::uint64_t bits;
    if (p < 64) {
      bits = low64<K, true>(m);
    } else {
      shift = p - 63;
      bits = low64<K, true>(shr<K, true>(m, shift));
      // Sticky bit: below the rounding position of a 64-bit significand, so
      // the host's conversion of `bits` rounds as the full value would.
      if ((m & ones<K, true>(shift)) != zero<K, true>()) bits |= 1;
    }
    const double d = std::ldexp(static_cast<double>(bits), shift - F);
    return neg ? -d : d;
  }
}

}  // namespace navion::detail
