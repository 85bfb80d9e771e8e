// fixed<W, I, S, Q, O>: a W-bit two's-complement (S) or unsigned number
// with I integer bits and W - I fraction bits, with the meaning of
// ac_fixed. Include <navion/types/fixed.h>, not this file.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <utility>
#if defined(__cpp_exceptions)
#include <stdexcept>
#endif

#include "navion/types/modes.h"
#include "navion/types/quantize.h"
#include "navion/types/raw.h"
#include "navion/types/result.h"

namespace navion {

template <int W, bool S>
class integer;

template <int W, int I, bool S = true, q_mode Q = TRN, o_mode O = WRAP>
class fixed;

// A writable view of bits [Lsb, Msb] of a value (range<Msb, Lsb>() on a
// non-const value); defined in bit_ops.h.
template <class Fx, int Msb, int Lsb>
class range_ref;

namespace detail {

// The fixed-point format a C++ integer type converts to.
template <class T>
struct int_format {
  static_assert(std::is_integral_v<T>, "only integral types convert implicitly");
  static constexpr int w = std::is_same_v<T, bool> ? 1 : static_cast<int>(8 * sizeof(T));
  static constexpr bool s = std::is_signed_v<T>;
};

template <class T>
constexpr bool is_cpp_int = std::is_integral_v<T>;

template <class T>
constexpr bool is_cpp_float = std::is_same_v<T, double> || std::is_same_v<T, float>;

template <class T>
struct is_integer_type : std::false_type {};
template <int W, bool S>
struct is_integer_type<integer<W, S>> : std::true_type {};

// A shift count or a bit index: a C++ integer (or enumeration) or an
// integer<W, S>.
template <class T>
constexpr bool is_index = is_cpp_int<T> || std::is_enum_v<T> || is_integer_type<T>::value;

// The exact value of a count or index n, clamped to [lo, hi] (lo <= 0 <=
// hi): an unsigned count stays unsigned however large.
template <class T>
constexpr int clamp_index(const T& n, int lo, int hi) {
  if constexpr (is_integer_type<T>::value) {
    return clamp_int<T::width, T::sign>(n.raw(), lo, hi);
  } else if constexpr (std::is_enum_v<T>) {
    return clamp_index(static_cast<std::underlying_type_t<T>>(n), lo, hi);
  } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, char> ||
                       std::is_same_v<T, wchar_t> || std::is_same_v<T, char8_t> ||
                       std::is_same_v<T, char16_t> || std::is_same_v<T, char32_t>) {
    return clamp_index(static_cast<std::int64_t>(n), lo, hi);  // std::cmp_* refuse these
  } else {
    if (std::cmp_greater(n, hi)) return hi;
    if (std::cmp_less(n, lo)) return lo;
    return static_cast<int>(n);
  }
}

template <class T>
struct is_fixed : std::false_type {};
template <int W, int I, bool S, q_mode Q, o_mode O>
struct is_fixed<fixed<W, I, S, Q, O>> : std::true_type {};
template <int W, bool S>
struct is_fixed<integer<W, S>> : std::true_type {};

// Bounds of range<Msb, Lsb>() on a W-bit value, checked where it is used.
template <int W, int Msb, int Lsb>
struct range_check {
  static_assert(Msb >= Lsb, "range<Msb, Lsb>: Msb < Lsb");
  static_assert(Lsb >= 0, "range<Msb, Lsb>: Lsb is negative");
  static_assert(Msb < W, "range<Msb, Lsb>: Msb is not below the width");
  static constexpr int width = imax(Msb - Lsb + 1, 1);
};

// The value of hex digit c, or -1.
constexpr int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// A character of bit_fill_hex's string that is not a hex digit: an
// exception where the build has them (std::invalid_argument naming the
// character and its position), std::abort() where it does not (rtl_gen's
// front end: abort ends the kernel with its status). Not constexpr, so a
// call evaluated at compile time with such a string does not compile.
[[noreturn]] inline void bad_hex_digit(const char* s, long pos) {
#if defined(__cpp_exceptions)
  throw std::invalid_argument("bit_fill_hex: character '" + std::string(1, s[pos]) +
                              "' at position " + std::to_string(pos) + " of \"" + s +
                              "\" is not a hex digit");
#else
  (void)s;
  (void)pos;
  std::abort();
#endif
}

}  // namespace detail

template <int W, int I, bool S, q_mode Q, o_mode O>
class fixed {
  static_assert(W >= 1, "fixed needs at least one bit");

 public:
  static constexpr int width = W;
  static constexpr int i_width = I;
  static constexpr int f_width = W - I;
  static constexpr bool sign = S;
  static constexpr q_mode q_mode_v = Q;
  static constexpr o_mode o_mode_v = O;
  using raw_type = detail::raw_t<W, S>;

  // Uninitialized, like a hardware register (and like ac_fixed); `fixed x{}`
  // is zero.
  fixed() = default;

  template <int W2, int I2, bool S2, q_mode Q2, o_mode O2>
  constexpr fixed(const fixed<W2, I2, S2, Q2, O2>& o)  // NOLINT: implicit like ac_fixed
      : v_(detail::requantize<W, I, S, Q, O, W2, I2, S2>(o.raw())) {}

  template <class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0>
  constexpr fixed(T x)  // NOLINT
      : v_(detail::requantize<W, I, S, Q, O, detail::int_format<T>::w, detail::int_format<T>::w,
                              detail::int_format<T>::s>(
            detail::cast<detail::int_format<T>::w, detail::int_format<T>::s>(x))) {}

  constexpr fixed(double x) : v_(detail::from_double<W, I, S, Q, O>(x)) {}  // NOLINT
  constexpr fixed(float x) : fixed(static_cast<double>(x)) {}               // NOLINT

  static constexpr fixed from_raw(const raw_type& r) {
    fixed f;
    f.v_ = r;
    return f;
  }
  // The raw bits as an integer of the same width (value * 2^F).
  constexpr const raw_type& raw() const { return v_; }
  constexpr void set_raw(const raw_type& r) { v_ = r; }

  double to_double() const { return detail::to_double<W, W - I, S>(v_); }
  float to_float() const { return static_cast<float>(to_double()); }
  // floor(value), low 64 bits; the other conversions keep the low bits of
  // that (a negative value is sign-extended into an unsigned result).
  constexpr std::int64_t to_int64() const {
    constexpr int F = W - I;
    constexpr int K = detail::imax(W + detail::imax(-F, 0), 64) + 1;
    const auto v = detail::cast<K, true>(v_);
    const auto t = F >= 0 ? detail::shr<K, true>(v, F) : detail::shl<K, true>(v, -F);
    return static_cast<std::int64_t>(detail::low64<K, true>(t));
  }
  constexpr int to_int() const { return static_cast<int>(to_int64()); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(to_int64()); }
  constexpr long to_long() const { return static_cast<long>(to_int64()); }
  constexpr unsigned long to_ulong() const { return static_cast<unsigned long>(to_int64()); }
  constexpr std::uint64_t to_uint64() const { return static_cast<std::uint64_t>(to_int64()); }

  static constexpr int length() { return W; }

  // Bit indices and slice positions are C++ integers or integer<W2, S2>,
  // taken at their exact value. Bits above the width read the sign fill,
  // bits below bit 0 read 0; writes outside the width are dropped.
  //
  // Bits [lsb, lsb + WS) as an integer of this signedness. Defined in
  // integer.h.
  template <int WS, class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr integer<WS, S> slc(const T& lsb) const;
  // Overwrite bits [lsb, lsb + W2) with the bits of v.
  template <class T, int W2, bool S2, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr void set_slc(const T& lsb, const integer<W2, S2>& v);

  // Bits [Lsb, Msb] with bounds checked at compile time (ac_int's
  // range<Msb, Lsb>()): of a const value, integer<Msb - Lsb + 1, S> (the
  // bits of slc<Msb - Lsb + 1>(Lsb)); of a non-const value a range_ref that
  // reads the same and is written by an integer of that width (either
  // signedness) or by another range of it (a temporary gives the value).
  // Defined in bit_ops.h.
  template <int Msb, int Lsb>
  constexpr integer<detail::range_check<W, Msb, Lsb>::width, S> range() const&;
  template <int Msb, int Lsb>
  constexpr range_ref<fixed, Msb, Lsb> range() &;
  // Overwrite bits [Lsb, Msb] with v, an integer of Msb - Lsb + 1 bits or
  // a range of that width.
  template <int Msb, int Lsb, class V>
  constexpr void set_range(const V& v);

  // The W bits from hex digits (ac_int's bit_fill_hex): the string read as
  // an unsigned number, an optional "0x" first, its low W bits kept
  // (missing high bits are 0). A character that is not a hex digit is
  // rejected (detail::bad_hex_digit).
  constexpr void bit_fill_hex(const char* s) {
    using U = detail::raw_t<W, false>;
    U r = detail::zero<W, false>();
    const long start = (s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) ? 2 : 0;
    for (long k = start; s[k] != '\0'; ++k) {
      const int h = detail::hex_digit(s[k]);
      if (h < 0) detail::bad_hex_digit(s, k);
      r = detail::shl<W, false>(r, 4) | detail::cast<W, false>(h);
    }
    v_ = detail::cast<W, S>(r);
  }
  // The W bits from 32-bit words (ac_int's bit_fill): the first
  // M = min(ceil(W / 32), N) words, v[0] the most significant when
  // bigendian, v[M - 1] otherwise; missing high bits are 0. Defined in
  // bit_ops.h.
  template <int N>
  constexpr void bit_fill(const int (&v)[N], bool bigendian = true);

  // Shift left until the sign bit and the next differ (unsigned: until the
  // MSB is 1) and lower exp by the shift (ac_fixed's normalize): the shift
  // is leading_sign(), or exp - min(exp's type) when that is smaller, and
  // then normalize returns false (the value stays denormal at the smallest
  // exponent). A zero value sets exp to 0 and returns true. Defined in
  // bit_ops.h.
  template <int WE, bool SE>
  constexpr bool normalize(integer<WE, SE>& exp);

  // The raw bits moved N places at compile time (ac_fixed's shiftl<N>()):
  // W + N bits (at least 1) with the same I, so the value is unchanged for
  // N >= 0 and loses -N fraction bits (floor) for N < 0. shiftr<N>() is
  // shiftl<-N>().
  template <int N>
  constexpr fixed<detail::imax(W + N, 1), I, S> shiftl() const {
    constexpr int Wr = detail::imax(W + N, 1);
    using R = fixed<Wr, I, S>;
    if constexpr (N >= 0) {
      return R::from_raw(detail::shl<Wr, S>(detail::cast<Wr, S>(v_), N));
    } else {
      return R::from_raw(detail::cast<Wr, S>(detail::shr<W, S>(v_, -N)));
    }
  }
  template <int N>
  constexpr fixed<detail::imax(W - N, 1), I, S> shiftr() const {
    return shiftl<-N>();
  }

  // floor(value) as integer<max(I, 1), S>, where it is exact (ac_fixed's
  // to_ac_int()). Defined in bit_ops.h.
  constexpr integer<detail::imax(I, 1), S> to_integer() const;

  // "fixed<W,I,S,Q,O>" with the numbers in decimal, S as true / false and
  // the modes by their names: "fixed<8,4,true,TRN,WRAP>".
  static std::string type_name() {
    return "fixed<" + std::to_string(W) + "," + std::to_string(I) + "," + (S ? "true" : "false") +
           "," + name(Q) + "," + name(O) + ">";
  }

  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr bool operator[](const T& k) const {
    return detail::bit<W, S>(v_, detail::clamp_index(k, -1, W));
  }
  class bit_ref {
   public:
    constexpr bit_ref(fixed& f, int k) : f_(f), k_(k) {}
    constexpr operator bool() const { return detail::bit<W, S>(f_.v_, k_); }  // NOLINT
    constexpr bit_ref& operator=(bool b) {
      f_.set_bit(k_, b);
      return *this;
    }
    constexpr bit_ref& operator=(const bit_ref& o) {
      *this = static_cast<bool>(o);
      return *this;
    }

   private:
    fixed& f_;
    int k_;
  };
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr bit_ref operator[](const T& k) {
    return bit_ref(*this, detail::clamp_index(k, -1, W));
  }
  constexpr void set_bit(int k, bool b) {
    if (k < 0 || k >= W) return;
    using U = detail::raw_t<W, false>;
    const U m = detail::shl<W, false>(detail::one<W, false>(), k);
    const U u = detail::cast<W, false>(v_);
    v_ = detail::cast<W, S>(b ? (u | m) : (u & ~m));
  }

  // Shifts keep this type: bits move, nothing is quantized or saturated.
  // The count is a C++ integer or an integer<W2, S2> at its exact value
  // (unsigned counts stay unsigned): a negative count shifts the other way,
  // a count of W or more moves every bit out (>> then gives the sign fill).
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr fixed operator<<(const T& n) const {
    return from_raw(detail::shift<W, S>(v_, detail::clamp_index(n, -W, W)));
  }
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr fixed operator>>(const T& n) const {
    return from_raw(detail::shift<W, S>(v_, -detail::clamp_index(n, -W, W)));
  }
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr fixed& operator<<=(const T& n) {
    return *this = *this << n;
  }
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr fixed& operator>>=(const T& n) {
    return *this = *this >> n;
  }

  constexpr fixed<W + 1, I + 1, true> operator-() const {
    using N = fixed<W + 1, I + 1, true>;
    return N::from_raw(-detail::cast<W + 1, true>(v_));
  }
  constexpr fixed operator+() const { return *this; }
  constexpr fixed<W + !S, I + !S, true> operator~() const {
    using N = fixed<W + !S, I + !S, true>;
    return N::from_raw(~detail::cast<W + !S, true>(v_));
  }
  constexpr bool operator!() const { return v_ == detail::zero<W, S>(); }

  // The W bits inverted, read as unsigned (ac_fixed's bit_complement).
  constexpr fixed<W, I, false> bit_complement() const {
    return fixed<W, I, false>::from_raw(~detail::cast<W, false>(v_));
  }
  // Leading bits equal to the sign bit, not counting the sign bit itself
  // (signed); leading zeros (unsigned). all_sign: every bit is the sign.
  using leading_sign_type = integer<detail::imax(detail::log2_ceil(W + !S), 1), false>;
  constexpr leading_sign_type leading_sign(bool& all_sign) const {
    auto u = detail::cast<W, false>(v_);
    if (detail::is_negative<W, S>(v_)) u = ~u;
    const int n = W - 1 - detail::top_bit<W, false>(u) - (S ? 1 : 0);
    all_sign = n == W - S;
    return leading_sign_type(n);
  }
  constexpr leading_sign_type leading_sign() const {
    bool all_sign = false;
    return leading_sign(all_sign);
  }
  constexpr bool and_reduce() const {
    return detail::cast<W, false>(v_) == detail::ones<W, false>(W);
  }
  constexpr bool or_reduce() const { return v_ != detail::zero<W, S>(); }
  constexpr bool xor_reduce() const {
    bool p = false;
    for (int k = 0; k < W; ++k) p = p != detail::bit<W, S>(v_, k);
    return p;
  }

  // Compound assignment: the full-precision result is quantized back into
  // this type with its own Q and O.
  template <class T>
  constexpr fixed& operator+=(const T& b) {
    return *this = *this + b;
  }
  template <class T>
  constexpr fixed& operator-=(const T& b) {
    return *this = *this - b;
  }
  template <class T>
  constexpr fixed& operator*=(const T& b) {
    return *this = *this * b;
  }
  template <class T>
  constexpr fixed& operator/=(const T& b) {
    return *this = *this / b;
  }
  template <class T>
  constexpr fixed& operator&=(const T& b) {
    return *this = *this & b;
  }
  template <class T>
  constexpr fixed& operator|=(const T& b) {
    return *this = *this | b;
  }
  template <class T>
  constexpr fixed& operator^=(const T& b) {
    return *this = *this ^ b;
  }
  // One LSB (ac_fixed's quantum), with this type's overflow mode.
  constexpr fixed& operator++() { return *this += quantum(); }
  constexpr fixed& operator--() { return *this -= quantum(); }
  constexpr fixed operator++(int) {
    fixed t = *this;
    ++*this;
    return t;
  }
  constexpr fixed operator--(int) {
    fixed t = *this;
    --*this;
    return t;
  }

  // Largest and smallest representable values.
  static constexpr fixed max() {
    return from_raw(detail::cast<W, S>(detail::max_value<W + 1, W, S>()));
  }
  static constexpr fixed min() {
    return from_raw(detail::cast<W, S>(detail::min_value<W + 1, W, S>()));
  }
  // ac_types' special values (modes.h): value<VAL_MIN>() is min() except
  // under SAT_SYM, where it is -max.
  template <special_val V>
  static constexpr fixed value() {
    if constexpr (V == VAL_0) {
      return from_raw(detail::zero<W, S>());
    } else if constexpr (V == VAL_QUANTUM) {
      return from_raw(detail::one<W, S>());
    } else if constexpr (V == VAL_MAX) {
      return max();
    } else if constexpr (O == SAT_SYM && S) {
      return from_raw(-max().raw());
    } else {
      return min();
    }
  }
  template <special_val V>
  constexpr fixed& set_val() {
    return *this = value<V>();
  }

 private:
  // +1 LSB, unsigned, so that it is +1 LSB for a signed 1-bit type too.
  static constexpr fixed<1, I - W + 1, false> quantum() {
    return fixed<1, I - W + 1, false>::from_raw(detail::one<1, false>());
  }

  raw_type v_;
};

// The fixed-point view of a C++ integer.
template <class T>
using fixed_of_int =
    fixed<detail::int_format<T>::w, detail::int_format<T>::w, detail::int_format<T>::s>;

namespace detail {

template <int W, int I, bool S, int Wt, int It, bool St, q_mode Q, o_mode O>
constexpr raw_t<Wt, St> align(const fixed<W, I, S, Q, O>& a) {
  return requantize<Wt, It, St, TRN, WRAP, W, I, S>(a.raw());
}

}  // namespace detail

#define NAVION_FIXED_PARAMS1 int W1, int I1, bool S1, q_mode Q1, o_mode O1
#define NAVION_FIXED_PARAMS2 int W2, int I2, bool S2, q_mode Q2, o_mode O2
#define NAVION_FIXED_A const fixed<W1, I1, S1, Q1, O1>& a
#define NAVION_FIXED_B const fixed<W2, I2, S2, Q2, O2>& b
#define NAVION_RT result<W1, I1, S1, W2, I2, S2>

// Sum, difference and bitwise results: both operands are aligned exactly to
// the result format, where the operation cannot overflow.
#define NAVION_FIXED_ALIGNED_OP(op, kind)                                                     \
  template <NAVION_FIXED_PARAMS1, NAVION_FIXED_PARAMS2>                                       \
  constexpr fixed<NAVION_RT::kind##_w, NAVION_RT::kind##_i, NAVION_RT::kind##_s> operator op( \
      NAVION_FIXED_A, NAVION_FIXED_B) {                                                       \
    constexpr int Wr = NAVION_RT::kind##_w, Ir = NAVION_RT::kind##_i;                         \
    constexpr bool Sr = NAVION_RT::kind##_s;                                                  \
    using Rt = fixed<Wr, Ir, Sr>;                                                             \
    return Rt::from_raw(detail::align<W1, I1, S1, Wr, Ir, Sr>(a)                              \
                            op detail::align<W2, I2, S2, Wr, Ir, Sr>(b));                     \
  }

NAVION_FIXED_ALIGNED_OP(+, plus)
NAVION_FIXED_ALIGNED_OP(-, minus)
NAVION_FIXED_ALIGNED_OP(&, logic)
NAVION_FIXED_ALIGNED_OP(|, logic)
NAVION_FIXED_ALIGNED_OP(^, logic)
#undef NAVION_FIXED_ALIGNED_OP

// Product: both raws extended to W1+W2 bits, where the product is exact.
template <NAVION_FIXED_PARAMS1, NAVION_FIXED_PARAMS2>
constexpr fixed<NAVION_RT::mult_w, NAVION_RT::mult_i, NAVION_RT::mult_s> operator*(NAVION_FIXED_A,
                                                                                   NAVION_FIXED_B) {
  constexpr int Wr = NAVION_RT::mult_w;
  constexpr bool Sr = NAVION_RT::mult_s;
  using Rt = fixed<Wr, NAVION_RT::mult_i, Sr>;
  return Rt::from_raw(detail::cast<Wr, Sr>(a.raw()) * detail::cast<Wr, Sr>(b.raw()));
}

// Quotient truncated toward zero: raw(a) << max(F2, 0), divided by raw(b).
// Division by zero gives the largest value of the result format when a >= 0
// and the smallest when a < 0.
template <NAVION_FIXED_PARAMS1, NAVION_FIXED_PARAMS2>
constexpr fixed<NAVION_RT::div_w, NAVION_RT::div_i, NAVION_RT::div_s> operator/(NAVION_FIXED_A,
                                                                                NAVION_FIXED_B) {
  constexpr int Wr = NAVION_RT::div_w;
  constexpr bool Sr = NAVION_RT::div_s;
  constexpr int F2 = W2 - I2;
  constexpr int Nw = W1 + detail::imax(F2, 0);
  constexpr int K = detail::imax(detail::imax(Nw, W2), Wr) + 2;
  using R = detail::raw_t<K, true>;
  using Rt = fixed<Wr, NAVION_RT::div_i, Sr>;
  const R n = detail::shl<K, true>(detail::cast<K, true>(a.raw()), detail::imax(F2, 0));
  const R d = detail::cast<K, true>(b.raw());
  const bool by_zero = d == detail::zero<K, true>();
  // A divisor of 1 in place of 0 keeps the divider defined; the select
  // below replaces its quotient.
  const R q = n / (by_zero ? detail::one<K, true>() : d);
  const R sat =
      n < detail::zero<K, true>() ? detail::min_value<K, Wr, Sr>() : detail::max_value<K, Wr, Sr>();
  return Rt::from_raw(detail::cast<Wr, Sr>(by_zero ? sat : q));
}

// Comparisons in the common (sum) format, where both values are exact.
#define NAVION_FIXED_CMP(op)                                      \
  template <NAVION_FIXED_PARAMS1, NAVION_FIXED_PARAMS2>           \
  constexpr bool operator op(NAVION_FIXED_A, NAVION_FIXED_B) {    \
    constexpr int Wr = NAVION_RT::plus_w, Ir = NAVION_RT::plus_i; \
    return detail::align<W1, I1, S1, Wr, Ir, true>(a)             \
        op detail::align<W2, I2, S2, Wr, Ir, true>(b);            \
  }
NAVION_FIXED_CMP(==)
NAVION_FIXED_CMP(!=)
NAVION_FIXED_CMP(<)
NAVION_FIXED_CMP(<=)
NAVION_FIXED_CMP(>)
NAVION_FIXED_CMP(>=)
#undef NAVION_FIXED_CMP

// Comparisons with double (and float): exact, against the double's own
// value; NaN is unordered (only != is true).
#define NAVION_FIXED_DOUBLE_CMP(op, test, rtest)                                               \
  template <NAVION_FIXED_PARAMS1, class T, std::enable_if_t<detail::is_cpp_float<T>, int> = 0> \
  constexpr bool operator op(NAVION_FIXED_A, T d) {                                            \
    const int c = detail::compare_double<W1, W1 - I1, S1>(a.raw(), static_cast<double>(d));    \
    return test;                                                                               \
  }                                                                                            \
  template <NAVION_FIXED_PARAMS1, class T, std::enable_if_t<detail::is_cpp_float<T>, int> = 0> \
  constexpr bool operator op(T d, NAVION_FIXED_A) {                                            \
    const int c = detail::compare_double<W1, W1 - I1, S1>(a.raw(), static_cast<double>(d));    \
    return rtest;                                                                              \
  }
NAVION_FIXED_DOUBLE_CMP(==, c == 0, c == 0)
NAVION_FIXED_DOUBLE_CMP(!=, c != 0, c != 0)
NAVION_FIXED_DOUBLE_CMP(<, c == -1, c == 1)
NAVION_FIXED_DOUBLE_CMP(<=, c == -1 || c == 0, c == 1 || c == 0)
NAVION_FIXED_DOUBLE_CMP(>, c == 1, c == -1)
NAVION_FIXED_DOUBLE_CMP(>=, c == 1 || c == 0, c == -1 || c == 0)
#undef NAVION_FIXED_DOUBLE_CMP

// Mixed operation with C++ integers: the integer takes its own format
// (int is fixed<32, 32, true>, unsigned char fixed<8, 8, false>, ...).
#define NAVION_FIXED_INT_OP(op)                                                              \
  template <NAVION_FIXED_PARAMS1, class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0> \
  constexpr auto operator op(NAVION_FIXED_A, T b) {                                          \
    return a op fixed_of_int<T>(b);                                                          \
  }                                                                                          \
  template <NAVION_FIXED_PARAMS1, class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0> \
  constexpr auto operator op(T b, NAVION_FIXED_A) {                                          \
    return fixed_of_int<T>(b) op a;                                                          \
  }
NAVION_FIXED_INT_OP(+)
NAVION_FIXED_INT_OP(-)
NAVION_FIXED_INT_OP(*)
NAVION_FIXED_INT_OP(/)
NAVION_FIXED_INT_OP(&)
NAVION_FIXED_INT_OP(|)
NAVION_FIXED_INT_OP(^)
NAVION_FIXED_INT_OP(==)
NAVION_FIXED_INT_OP(!=)
NAVION_FIXED_INT_OP(<)
NAVION_FIXED_INT_OP(<=)
NAVION_FIXED_INT_OP(>)
NAVION_FIXED_INT_OP(>=)
#undef NAVION_FIXED_INT_OP

#undef NAVION_FIXED_PARAMS1
#undef NAVION_FIXED_PARAMS2
#undef NAVION_FIXED_A
#undef NAVION_FIXED_B
#undef NAVION_RT

}  // namespace navion
