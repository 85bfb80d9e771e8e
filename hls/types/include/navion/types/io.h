// Printing of fixed-point values: the exact decimal value (every binary
// fraction has a finite decimal expansion), e.g. "-2.375". Simulation only:
// kernels do not include this header.
#pragma once

#include <ostream>
#include <string>

#include "navion/types/fixed.h"

namespace navion {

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

template <int W, int I, bool S, q_mode Q, o_mode O>
std::ostream& operator<<(std::ostream& os, const fixed<W, I, S, Q, O>& x) {
  return os << to_string(x);
}

template <int W, bool S>
std::ostream& operator<<(std::ostream& os, const integer<W, S>& x) {
  return os << to_string(x);
}

}  // namespace navion
