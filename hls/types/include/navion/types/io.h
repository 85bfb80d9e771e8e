// Printing of fixed-point values: the exact decimal value (every binary
// fraction has a finite decimal expansion), e.g. "-2.375", or the bit
// pattern in base 2, 8 or 16. Simulation only: kernels do not include this
// header.
#pragma once

#include <ios>
#include <ostream>
#include <string>

#include "navion/types/fixed.h"

namespace navion {

enum base_mode { BIN = 2, OCT = 8, DEC = 10, HEX = 16 };

template <int W, int I, bool S, q_mode Q, o_mode O>
std::string to_string(const fixed<W, I, S, Q, O>& x) {
  constexpr int F = W - I;
  // |value| * 2^max(F,0) as an exact integer of K bits.
  constexpr int K = W + detail::imax(-F, 0) + 2;
  using R = detail::raw_t<K, true>;
  R v = detail::shl<K, true>(detail::cast<K, true>(x.raw()), detail::imax(-F, 0));
  const bool neg = v < detail::zero<K, true>();
  if (neg) v = -v;
  constexpr int Fp = detail::imax(F, 0);
  R ip = detail::shr<K, true>(v, Fp);
  R fp = v & detail::ones<K, true>(Fp);
  std::string digits;
  const R ten = detail::cast<K, true>(10);
  do {
    digits.insert(digits.begin(), static_cast<char>('0' + detail::low64<K, true>(ip % ten)));
    ip = ip / ten;
  } while (ip != detail::zero<K, true>());
  std::string s = neg ? "-" + digits : digits;
  if (fp != detail::zero<K, true>()) {
    // fp / 2^Fp: multiply by 10 digit by digit; fp * 10 stays below 2^(Fp+4).
    constexpr int K2 = Fp + 5;
    using R2 = detail::raw_t<K2, true>;
    R2 f = detail::cast<K2, true>(fp);
    const R2 ten2 = detail::cast<K2, true>(10);
    s += '.';
    while (f != detail::zero<K2, true>()) {
      f = f * ten2;
      s += static_cast<char>('0' + detail::low64<K2, true>(detail::shr<K2, true>(f, Fp)));
      f = f & detail::ones<K2, true>(Fp);
    }
  }
  return s;
}

// DEC: the exact decimal value, as to_string(x). BIN, OCT, HEX: "0b", "0o"
// or "0x", then the W-bit pattern read as unsigned, in digits of 1, 3 or 4
// bits aligned on the binary point: max(I, 1) integer bits, then "." and the
// W - I fraction bits if there are any (bits outside the W read 0), as
// ac_fixed's to_string(base, false, true): -2.375 as fixed<8, 4> is
// "0xD.A", -2 as integer<8> "0xFE".
template <int W, int I, bool S, q_mode Q, o_mode O>
std::string to_string(const fixed<W, I, S, Q, O>& x, base_mode base) {
  if (base == DEC) return to_string(x);
  const int b = base == BIN ? 1 : (base == OCT ? 3 : 4);
  constexpr int F = W - I, Ii = detail::imax(I, 1);
  auto digit = [&](int top) {  // bits [top - b + 1, top] of the pattern
    int v = 0;
    for (int k = top; k > top - b; --k) v = 2 * v + ((k >= 0 && k < W && x[k]) ? 1 : 0);
    return "0123456789ABCDEF"[v];
  };
  std::string s = base == BIN ? "0b" : (base == OCT ? "0o" : "0x");
  const int nd = (Ii + b - 1) / b;
  for (int j = nd - 1; j >= 0; --j) s += digit(F + b * j + b - 1);
  if (F > 0) {
    s += '.';
    for (int j = 0; j < (F + b - 1) / b; ++j) s += digit(F - 1 - b * j);
  }
  return s;
}

// std::hex and std::oct on the stream select HEX and OCT.
template <int W, int I, bool S, q_mode Q, o_mode O>
std::ostream& operator<<(std::ostream& os, const fixed<W, I, S, Q, O>& x) {
  const auto basefield = os.flags() & std::ios::basefield;
  return os << to_string(x, basefield == std::ios::hex   ? HEX
                            : basefield == std::ios::oct ? OCT
                                                         : DEC);
}

template <int W, bool S>
std::ostream& operator<<(std::ostream& os, const integer<W, S>& x) {
  return os << static_cast<const fixed<W, W, S, TRN, WRAP>&>(x);
}

}  // namespace navion
