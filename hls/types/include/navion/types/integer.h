// integer<W, S>: a W-bit integer with the meaning of ac_int. It is a
// fixed<W, W, S, TRN, WRAP> (so it mixes with fixed values and converts like
// one: floor, then wrap) whose operations among integers give integers,
// with the full-precision widths of ac_int, and which adds % .
#pragma once

#include "navion/types/fixed_core.h"

namespace navion {

namespace detail {

template <class T>
struct is_plain_fixed : std::false_type {};
template <int W, int I, bool S, q_mode Q, o_mode O>
struct is_plain_fixed<fixed<W, I, S, Q, O>> : std::true_type {};

// The right operand of `integer op= b`: a fixed value is floored to an
// integer first, as ac_int does (b.to_ac_int()); that conversion is exact.
template <class T>
constexpr auto int_operand(const T& b) {
  if constexpr (is_plain_fixed<T>::value) {
    return integer<imax(T::i_width, 1), T::sign>(b);
  } else {
    return b;
  }
}

}  // namespace detail

template <int W, bool S = true>
class integer : public fixed<W, W, S, TRN, WRAP> {
  using base = fixed<W, W, S, TRN, WRAP>;

 public:
  using typename base::raw_type;

  integer() = default;
  template <int W2, int I2, bool S2, q_mode Q2, o_mode O2>
  constexpr integer(const fixed<W2, I2, S2, Q2, O2>& o) : base(o) {}  // NOLINT
  template <class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0>
  constexpr integer(T x) : base(x) {}       // NOLINT
  constexpr integer(double x) : base(x) {}  // NOLINT
  constexpr integer(float x) : base(x) {}   // NOLINT

  static constexpr integer from_raw(const raw_type& r) {
    integer i;
    i.set_raw(r);
    return i;
  }
  // The value wrapped into 64 bits (exact when it fits); to_uint64() is the
  // same bits, so a negative value is sign-extended, as in ac_int.
  constexpr std::int64_t to_int64() const { return base::to_int64(); }
  // Up to 64 bits, implicit conversion to the C++ type of that signedness,
  // as ac_int has it: the value, exact.
  constexpr operator long long() const  // NOLINT: implicit like ac_int
    requires(W <= 64 && S)
  {
    return base::to_int64();
  }
  constexpr operator unsigned long long() const  // NOLINT: implicit like ac_int
    requires(W <= 64 && !S)
  {
    return base::to_uint64();
  }

  // The value times 2^N at compile time, in integer<max(W + N, 1), S>: exact
  // for N >= 0, floor(value / 2^-N) for N < 0 (ac_int has no shiftl;
  // ac_fixed's rule on the bits, read as an integer). shiftr<N>() is
  // shiftl<-N>().
  template <int N>
  constexpr integer<detail::imax(W + N, 1), S> shiftl() const {
    return integer<detail::imax(W + N, 1), S>::from_raw(base::template shiftl<N>().raw());
  }
  template <int N>
  constexpr integer<detail::imax(W - N, 1), S> shiftr() const {
    return shiftl<-N>();
  }

  // "integer<W,S>": "integer<8,true>".
  static std::string type_name() {
    return "integer<" + std::to_string(W) + "," + (S ? "true" : "false") + ">";
  }

  // Shifts as fixed's, keeping this type.
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr integer operator<<(const T& n) const {
    return from_raw(base::operator<<(n).raw());
  }
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr integer operator>>(const T& n) const {
    return from_raw(base::operator>>(n).raw());
  }
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr integer& operator<<=(const T& n) {
    return *this = *this << n;
  }
  template <class T, std::enable_if_t<detail::is_index<T>, int> = 0>
  constexpr integer& operator>>=(const T& n) {
    return *this = *this >> n;
  }

  constexpr integer<W + 1, true> operator-() const { return base::operator-(); }
  constexpr integer operator+() const { return *this; }
  constexpr integer<W + !S, true> operator~() const { return base::operator~(); }
  constexpr integer<W, false> bit_complement() const { return base::bit_complement(); }
  // Bit k of the result is bit W - 1 - k of this value.
  constexpr integer reverse() const {
    using U = detail::raw_t<W, false>;
    const U u = detail::cast<W, false>(this->raw());
    U r = detail::zero<W, false>();
    for (int k = 0; k < W; ++k) {
      if (detail::bit<W, false>(u, k))
        r = r | detail::shl<W, false>(detail::one<W, false>(), W - 1 - k);
    }
    return from_raw(detail::cast<W, S>(r));
  }

  // Compound assignment: a fixed right operand is floored first (ac_int).
  template <class T>
  constexpr integer& operator+=(const T& b) {
    return *this = *this + detail::int_operand(b);
  }
  template <class T>
  constexpr integer& operator-=(const T& b) {
    return *this = *this - detail::int_operand(b);
  }
  template <class T>
  constexpr integer& operator*=(const T& b) {
    return *this = *this * detail::int_operand(b);
  }
  template <class T>
  constexpr integer& operator/=(const T& b) {
    return *this = *this / detail::int_operand(b);
  }
  template <class T>
  constexpr integer& operator%=(const T& b) {
    return *this = *this % b;
  }
  template <class T>
  constexpr integer& operator&=(const T& b) {
    return *this = *this & detail::int_operand(b);
  }
  template <class T>
  constexpr integer& operator|=(const T& b) {
    return *this = *this | detail::int_operand(b);
  }
  template <class T>
  constexpr integer& operator^=(const T& b) {
    return *this = *this ^ detail::int_operand(b);
  }
  constexpr integer& operator++() { return *this += 1; }
  constexpr integer& operator--() { return *this -= 1; }
  constexpr integer operator++(int) {
    integer t = *this;
    ++*this;
    return t;
  }
  constexpr integer operator--(int) {
    integer t = *this;
    --*this;
    return t;
  }

  static constexpr integer max() { return base::max(); }
  static constexpr integer min() { return base::min(); }
  template <special_val V>
  static constexpr integer value() {
    return base::template value<V>();
  }
  template <special_val V>
  constexpr integer& set_val() {
    return *this = value<V>();
  }
};

// The integer view of a C++ integer type.
template <class T>
using integer_of_int = integer<detail::int_format<T>::w, detail::int_format<T>::s>;

// Among integers the results are integers of the same widths fixed gives.
#define NAVION_INT_OP(op)                                                               \
  template <int W1, bool S1, int W2, bool S2>                                           \
  constexpr auto operator op(const integer<W1, S1>& a, const integer<W2, S2>& b) {      \
    using F = decltype(fixed<W1, W1, S1>(a) op fixed<W2, W2, S2>(b));                   \
    return integer<F::width, F::sign>(fixed<W1, W1, S1>(a) op fixed<W2, W2, S2>(b));    \
  }                                                                                     \
  template <int W1, bool S1, class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0> \
  constexpr auto operator op(const integer<W1, S1>& a, T b) {                           \
    return a op integer_of_int<T>(b);                                                   \
  }                                                                                     \
  template <int W1, bool S1, class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0> \
  constexpr auto operator op(T b, const integer<W1, S1>& a) {                           \
    return integer_of_int<T>(b) op a;                                                   \
  }
NAVION_INT_OP(+)
NAVION_INT_OP(-)
NAVION_INT_OP(*)
NAVION_INT_OP(/)
NAVION_INT_OP(&)
NAVION_INT_OP(|)
NAVION_INT_OP(^)
#undef NAVION_INT_OP

// Remainder, truncating division: the sign of a, |a % b| < |b|; its width is
// min(W1, W2 + (!S2 && S1)) with the signedness of a. a % 0 is a wrapped
// into that width (the dividend, as a restoring divider leaves it).
template <int W1, bool S1, int W2, bool S2>
constexpr integer<detail::imin(W1, W2 + (!S2 && S1)), S1> operator%(const integer<W1, S1>& a,
                                                                    const integer<W2, S2>& b) {
  constexpr int Wr = detail::imin(W1, W2 + (!S2 && S1));
  constexpr int K = detail::imax(W1, W2) + 2;
  using R = detail::raw_t<K, true>;
  const R n = detail::cast<K, true>(a.raw());
  const R d = detail::cast<K, true>(b.raw());
  const bool by_zero = d == detail::zero<K, true>();
  const R r = n % (by_zero ? detail::one<K, true>() : d);
  return integer<Wr, S1>::from_raw(detail::cast<Wr, S1>(by_zero ? n : r));
}
template <int W1, bool S1, class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0>
constexpr auto operator%(const integer<W1, S1>& a, T b) {
  return a % integer_of_int<T>(b);
}
template <int W1, bool S1, class T, std::enable_if_t<detail::is_cpp_int<T>, int> = 0>
constexpr auto operator%(T b, const integer<W1, S1>& a) {
  return integer_of_int<T>(b) % a;
}

// --- bit slices of fixed (declared in fixed_core.h) -------------------------

template <int W, int I, bool S, q_mode Q, o_mode O>
template <int WS, class T, std::enable_if_t<detail::is_index<T>, int>>
constexpr integer<WS, S> fixed<W, I, S, Q, O>::slc(const T& at) const {
  const int lsb = detail::clamp_index(at, -WS, W);
  if (lsb >= 0) return integer<WS, S>::from_raw(detail::cast<WS, S>(detail::shr<W, S>(v_, lsb)));
  constexpr int K = W + WS;  // zeros below bit 0
  return integer<WS, S>::from_raw(
      detail::cast<WS, S>(detail::shl<K, S>(detail::cast<K, S>(v_), -lsb)));
}

template <int W, int I, bool S, q_mode Q, o_mode O>
template <class T, int W2, bool S2, std::enable_if_t<detail::is_index<T>, int>>
constexpr void fixed<W, I, S, Q, O>::set_slc(const T& at, const integer<W2, S2>& v) {
  using U = detail::raw_t<W, false>;
  const int lsb = detail::clamp_index(at, -W2, W);
  const auto p = detail::cast<W2, false>(v.raw());
  // The bits of v that land in [0, W), at their place.
  const U field = lsb >= 0 ? detail::shl<W, false>(detail::ones<W, false>(W2), lsb)
                           : detail::ones<W, false>(W2 + lsb);
  const U bits = lsb >= 0 ? detail::shl<W, false>(detail::cast<W, false>(p), lsb)
                          : detail::cast<W, false>(detail::shr<W2, false>(p, -lsb));
  const U u = detail::cast<W, false>(v_);
  v_ = detail::cast<W, S>((u & ~field) | (bits & field));
}

}  // namespace navion

#include "navion/types/bit_ops.h"
