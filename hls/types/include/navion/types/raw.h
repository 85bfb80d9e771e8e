// Raw N-bit integers: the storage of every fixed-point value.
//
// Under clang `raw_t<N, S>` is `_BitInt(N)` / `unsigned _BitInt(N)`, so the
// LLVM IR rtl_gen compiles carries exactly the declared widths. Elsewhere
// (g++) it is the emulation `detail::wide<N, S>`, which gives identical bits.
// Define NAVION_TYPES_EMULATE to force the emulation under clang as well.
//
// All width changes go through `cast<N, S>()` (sign- or zero-extension by
// the source's signedness, then truncation to N bits), and all left shifts
// through `shl()` (done on the unsigned pattern), so no operation here has
// undefined behaviour for any operand.
#pragma once

#include <cstdint>
#include <type_traits>

#include "navion/types/wide.h"

#if defined(__clang__) && defined(__BITINT_MAXWIDTH__) && !defined(NAVION_TYPES_EMULATE)
#define NAVION_TYPES_BITINT 1
#else
#define NAVION_TYPES_BITINT 0
#endif

namespace navion::detail {

constexpr int imax(int a, int b) { return a > b ? a : b; }
constexpr int imin(int a, int b) { return a < b ? a : b; }
// The smallest k with 2^k >= n (n >= 1).
constexpr int log2_ceil(int n) {
  int k = 0;
  while ((1LL << k) < n) ++k;
  return k;
}

#if NAVION_TYPES_BITINT
// A signed _BitInt needs two bits; a signed 1-bit value (-1 or 0) is kept
// sign-extended in two.
template <int N, bool S>
struct raw_select {
  using type = std::conditional_t<S, _BitInt(N < 2 ? 2 : N), unsigned _BitInt(N)>;
};
#else
template <int N, bool S>
struct raw_select {
  using type = wide<N, S>;
};
#endif

template <int N, bool S>
using raw_t = typename raw_select<N, S>::type;

// Conversion between raw widths: value-preserving when it fits, modulo 2^N
// otherwise (the bits of the two's-complement pattern are kept).
template <int N, bool S, class From>
constexpr raw_t<N, S> cast(const From& x) {
#if NAVION_TYPES_BITINT
  if constexpr (S && N == 1) {
    // Keep bit 0 and sign-extend it.
    const unsigned _BitInt(1) b = static_cast<unsigned _BitInt(1)>(x);
    return b ? raw_t<1, true>(-1) : raw_t<1, true>(0);
  } else if constexpr (S) {
    // Going through the unsigned pattern makes the narrowing well defined.
    return static_cast<raw_t<N, S>>(static_cast<unsigned _BitInt(N)>(x));
  } else {
    return static_cast<raw_t<N, S>>(x);
  }
#else
  return raw_t<N, S>(x);
#endif
}

template <int N, bool S>
constexpr raw_t<N, S> zero() {
  return cast<N, S>(0);
}

template <int N, bool S>
constexpr raw_t<N, S> one() {
  return cast<N, S>(1);
}

// x << n for 0 <= n, on the bit pattern; n >= N gives 0.
template <int N, bool S>
constexpr raw_t<N, S> shl(const raw_t<N, S>& x, int n) {
  if (n >= N) return zero<N, S>();
#if NAVION_TYPES_BITINT
  if constexpr (S && N == 1) {
    return n == 0 ? x : zero<N, S>();
  } else {
    using U = unsigned _BitInt(N);
    return cast<N, S>(static_cast<U>(static_cast<U>(x) << n));
  }
#else
  return x << n;
#endif
}

// x >> n for 0 <= n: arithmetic for signed, logical for unsigned; n >= N
// gives the sign fill.
template <int N, bool S>
constexpr raw_t<N, S> shr(const raw_t<N, S>& x, int n) {
  if (n >= N) return (S && x < zero<N, S>()) ? cast<N, S>(-1) : zero<N, S>();
  return x >> n;
}

// x shifted left by c (c in [-N, N]; a negative c shifts right).
template <int N, bool S>
constexpr raw_t<N, S> shift(const raw_t<N, S>& x, int c) {
  return c >= 0 ? shl<N, S>(x, c) : shr<N, S>(x, -c);
}

// Bit k of x (k >= N reads the sign fill, k < 0 reads 0).
template <int N, bool S>
constexpr bool bit(const raw_t<N, S>& x, int k) {
  if (k < 0) return false;
  if (k >= N) return S && x < zero<N, S>();
  return (shr<N, S>(x, k) & one<N, S>()) != zero<N, S>();
}

// The constant 2^k - 1 (k ones) in N bits, 0 <= k <= N.
template <int N, bool S>
constexpr raw_t<N, S> ones(int k) {
  if (k <= 0) return zero<N, S>();
  if (k >= N) return cast<N, S>(-1);
  // On the unsigned pattern: 2^(N-1) - 1 must not pass through a signed
  // overflow.
  return cast<N, S>(shl<N, false>(one<N, false>(), k) - one<N, false>());
}

// Largest and smallest value of an N-bit integer of signedness S, as a
// K-bit signed raw (K > N).
template <int K, int N, bool S>
constexpr raw_t<K, true> max_value() {
  return ones<K, true>(S ? N - 1 : N);
}
template <int K, int N, bool S>
constexpr raw_t<K, true> min_value() {
  return S ? -shl<K, true>(one<K, true>(), N - 1) : zero<K, true>();
}

// Low 64 bits of the pattern.
template <int N, bool S>
constexpr std::uint64_t low64(const raw_t<N, S>& x) {
  return static_cast<std::uint64_t>(cast<(N > 64 ? 64 : N), false>(x));
}

// The value of x clamped to [lo, hi] (lo <= 0 <= hi), as an int.
template <int N, bool S>
constexpr int clamp_int(const raw_t<N, S>& x, int lo, int hi) {
  constexpr int K = imax(N, 32) + 2;
  const raw_t<K, true> v = cast<K, true>(x);
  if (v > cast<K, true>(hi)) return hi;
  if (v < cast<K, true>(lo)) return lo;
  return static_cast<int>(static_cast<std::int64_t>(low64<K, true>(v)));
}

template <int N, bool S>
constexpr bool is_negative(const raw_t<N, S>& x) {
  if constexpr (S) {
    return x < zero<N, S>();
  } else {
    return false;
  }
}

// Position of the highest set bit of a non-negative value, -1 for zero.
template <int N, bool S>
constexpr int top_bit(const raw_t<N, S>& x) {
  int lo = -1;
  for (int k = N - 1; k >= 0; --k) {
    if (bit<N, S>(x, k)) {
      lo = k;
      break;
    }
  }
  return lo;
}

}  // namespace navion::detail
