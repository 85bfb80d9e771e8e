// Printing and reading of fixed-point values: the exact decimal value
// (every binary fraction has a finite decimal expansion), e.g. "-2.375", or
// the bit pattern in base 2, 8 or 16. Simulation only: kernels do not
// include this header.
#pragma once

#include <ios>
#include <istream>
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

namespace detail {

// Doubles the decimal fraction 0.d0d1d2... held as digits; returns the
// integer part that moves out (0 or 1).
inline int double_decimal_fraction(std::string& digits) {
  int carry = 0;
  for (auto it = digits.rbegin(); it != digits.rend(); ++it) {
    const int d = 2 * (*it - '0') + carry;
    *it = static_cast<char>('0' + d % 10);
    carry = d / 10;
  }
  return carry;
}

// The value +-int_digits.frac_digits (decimal) converted to the type with
// its Q and O, as the exact rational would be. The value is first held
// exactly enough in a signed source format of max(I, 1) + 4 integer bits
// and max(F, 0) + 2 fraction bits: the integer part modulo 2^(max(I,1)+2)
// (which fixes the result modulo 2^W) or, beyond that and not under WRAP, a
// value that overflows in the same direction; max(F, 0) + 1 fraction bits
// and a sticky bit for the rest, which decide every rounding mode as the
// exact value would.
template <int W, int I, bool S, q_mode Q, o_mode O>
fixed<W, I, S, Q, O> from_decimal(bool negative, const std::string& int_digits,
                                  std::string frac_digits) {
  constexpr int Fx = imax(W - I, 0);
  constexpr int Im = imax(I, 1) + 4;
  constexpr int Wm = Im + Fx + 2;
  constexpr int Ka = Im + 2;  // the integer part below 2^(Im-2), times 10, plus 9
  using A = raw_t<Ka, false>;
  using R = raw_t<Wm, true>;
  const A limit = shl<Ka, false>(one<Ka, false>(), Im - 2);
  A acc = zero<Ka, false>();
  bool beyond = false;
  for (const char c : int_digits) {
    acc = acc * cast<Ka, false>(10) + cast<Ka, false>(c - '0');
    if (acc >= limit) {
      beyond = true;
      acc = acc & ones<Ka, false>(Im - 2);
    }
  }
  if (beyond && O != WRAP) acc = shl<Ka, false>(one<Ka, false>(), Im - 3);
  R m = shl<Wm, true>(cast<Wm, true>(acc), Fx + 2);
  for (int k = 0; k <= Fx; ++k) {
    if (double_decimal_fraction(frac_digits) != 0)
      m = m | shl<Wm, true>(one<Wm, true>(), Fx + 1 - k);
  }
  if (frac_digits.find_first_not_of('0') != std::string::npos) m = m | one<Wm, true>();
  if (negative) m = -m;
  return fixed<W, I, S, Q, O>(fixed<Wm, Im, true>::from_raw(m));
}

inline int digit_value(int c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'z') return c - 'a' + 10;
  if (c >= 'A' && c <= 'Z') return c - 'A' + 10;
  return 99;
}

// The characters of one number, taken from the stream buffer directly (as
// num_get does): peek() past the end would set failbit.
class char_source {
 public:
  explicit char_source(std::istream& is) : buf_(is.rdbuf()) {}
  int peek() const { return buf_ == nullptr ? std::char_traits<char>::eof() : buf_->sgetc(); }
  int get() { return buf_->sbumpc(); }
  bool at_end() const { return peek() == std::char_traits<char>::eof(); }

 private:
  std::streambuf* buf_;
};

// The digits of base `base` that follow.
inline std::string read_digits(char_source& in, int base) {
  std::string d;
  while (digit_value(in.peek()) < base) d += static_cast<char>(in.get());
  return d;
}

// A bit pattern of digits of b bits each, aligned on the binary point as
// to_string(x, base) writes it, into x; false when a set bit falls outside
// the W bits.
template <int W, int I, bool S, q_mode Q, o_mode O>
bool from_pattern(int b, const std::string& int_digits, const std::string& frac_digits,
                  fixed<W, I, S, Q, O>& x) {
  constexpr int F = W - I;
  fixed<W, I, S, Q, O> y{};
  auto put = [&](int value, int lsb) {
    for (int k = 0; k < b; ++k) {
      if (((value >> k) & 1) == 0) continue;
      const long p = static_cast<long>(lsb) + k;
      if (p < 0 || p >= W) return false;
      y.set_bit(static_cast<int>(p), true);
    }
    return true;
  };
  const long ni = static_cast<long>(int_digits.size());
  for (long j = 0; j < ni; ++j) {
    // Far above the width only zeros fit.
    const long lsb = F + b * (ni - 1 - j);
    const int v = digit_value(int_digits[static_cast<std::size_t>(j)]);
    if (lsb >= W) {
      if (v != 0) return false;
      continue;
    }
    if (!put(v, static_cast<int>(lsb))) return false;
  }
  for (std::size_t j = 0; j < frac_digits.size(); ++j) {
    const long lsb = F - b * static_cast<long>(j + 1);
    const int v = digit_value(frac_digits[j]);
    if (lsb + b <= 0) {
      if (v != 0) return false;
      continue;
    }
    if (!put(v, static_cast<int>(lsb))) return false;
  }
  x = y;
  return true;
}

// Reads what to_string writes: a decimal value ("-2.375", "7", ".5"; an
// optional + or -) converted with the type's Q and O, or an unsigned bit
// pattern "0x" / "0o" / "0b" followed by digits and optionally "." and
// fraction digits, aligned on the binary point. Bad input (no digit, a set
// bit outside the width) sets failbit and leaves x unchanged.
template <int W, int I, bool S, q_mode Q, o_mode O>
std::istream& read_fixed(std::istream& is, fixed<W, I, S, Q, O>& x) {
  const std::istream::sentry ok(is);
  if (!ok) return is;
  char_source in(is);
  bool negative = false, sign = false;
  if (in.peek() == '+' || in.peek() == '-') {
    negative = in.get() == '-';
    sign = true;
  }
  int base = 10;
  std::string int_digits;
  if (in.peek() == '0') {
    in.get();
    const int c = in.peek();
    const int b = (c == 'x' || c == 'X')   ? 16
                  : (c == 'o' || c == 'O') ? 8
                  : (c == 'b' || c == 'B') ? 2
                                           : 10;
    if (b != 10 && !sign) {
      in.get();
      base = b;
    } else {
      int_digits = "0";
    }
  }
  int_digits += read_digits(in, base);
  std::string frac_digits;
  if (in.peek() == '.') {
    in.get();
    frac_digits = read_digits(in, base);
  }
  if (in.at_end()) is.setstate(std::ios::eofbit);
  if (int_digits.empty() && frac_digits.empty()) {
    is.setstate(std::ios::failbit);
    return is;
  }
  if (base == 10) {
    x = from_decimal<W, I, S, Q, O>(negative, int_digits, frac_digits);
    return is;
  }
  if (!from_pattern(base == 16 ? 4 : (base == 8 ? 3 : 1), int_digits, frac_digits, x))
    is.setstate(std::ios::failbit);
  return is;
}

}  // namespace detail

template <int W, int I, bool S, q_mode Q, o_mode O>
std::istream& operator>>(std::istream& is, fixed<W, I, S, Q, O>& x) {
  return detail::read_fixed(is, x);
}

template <int W, bool S>
std::istream& operator>>(std::istream& is, integer<W, S>& x) {
  return detail::read_fixed(is, static_cast<fixed<W, W, S, TRN, WRAP>&>(x));
}

}  // namespace navion
