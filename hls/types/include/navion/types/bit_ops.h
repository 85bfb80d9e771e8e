// The members of fixed that need integer complete: range<Msb, Lsb>() and
// its writable view range_ref, set_range, bit_fill, normalize and
// to_integer. Included by integer.h.
#pragma once

#include "navion/types/fixed_core.h"

namespace navion {

// Bits [Lsb, Msb] of a fixed value: reads as integer<Msb - Lsb + 1, S>,
// written by an integer of exactly that width (either signedness) or by
// another range of that width; the other bits of the value are kept.
template <class Fx, int Msb, int Lsb>
class range_ref {
 public:
  static constexpr int width = detail::range_check<Fx::width, Msb, Lsb>::width;
  using value_type = integer<width, Fx::sign>;

  constexpr explicit range_ref(Fx& x) : x_(x) {}
  constexpr value_type value() const { return x_.template slc<width>(Lsb); }
  constexpr operator value_type() const { return value(); }  // NOLINT: reads like the bits

  template <bool S2>
  constexpr range_ref& operator=(const integer<width, S2>& v) {
    x_.set_slc(Lsb, v);
    return *this;
  }
  template <class Fx2, int Msb2, int Lsb2>
  constexpr range_ref& operator=(const range_ref<Fx2, Msb2, Lsb2>& o) {
    static_assert(Msb2 - Lsb2 + 1 == width, "range assignment between ranges of different widths");
    x_.set_slc(Lsb, o.value());
    return *this;
  }
  constexpr range_ref& operator=(const range_ref& o) {
    x_.set_slc(Lsb, o.value());
    return *this;
  }
  range_ref(const range_ref&) = default;

 private:
  Fx& x_;
};

template <int W, int I, bool S, q_mode Q, o_mode O>
template <int Msb, int Lsb>
constexpr integer<detail::range_check<W, Msb, Lsb>::width, S> fixed<W, I, S, Q, O>::range() const& {
  return slc<detail::range_check<W, Msb, Lsb>::width>(Lsb);
}

template <int W, int I, bool S, q_mode Q, o_mode O>
template <int Msb, int Lsb>
constexpr range_ref<fixed<W, I, S, Q, O>, Msb, Lsb> fixed<W, I, S, Q, O>::range() & {
  return range_ref<fixed, Msb, Lsb>(*this);
}

namespace detail {
template <class T>
struct is_range_ref : std::false_type {};
template <class Fx, int Msb, int Lsb>
struct is_range_ref<range_ref<Fx, Msb, Lsb>> : std::true_type {};
}  // namespace detail

template <int W, int I, bool S, q_mode Q, o_mode O>
template <int Msb, int Lsb, class V>
constexpr void fixed<W, I, S, Q, O>::set_range(const V& v) {
  if constexpr (detail::is_range_ref<V>::value) {
    set_range<Msb, Lsb>(v.value());
  } else {
    static_assert(detail::is_integer_type<V>::value,
                  "set_range<Msb, Lsb>(v): v is an integer<W2, S2> or a range");
    static_assert(V::width == detail::range_check<W, Msb, Lsb>::width,
                  "set_range<Msb, Lsb>(v): v must have Msb - Lsb + 1 bits");
    set_slc(Lsb, v);
  }
}

template <int W, int I, bool S, q_mode Q, o_mode O>
template <int N>
constexpr void fixed<W, I, S, Q, O>::bit_fill(const int (&v)[N], bool bigendian) {
  constexpr int M = detail::imin((W + 31) / 32, N);
  integer<32 * M, false> t{};
  for (int k = 0; k < M; ++k) {
    const int word = v[bigendian ? M - 1 - k : k];
    t.set_slc(32 * k, integer<32, false>(static_cast<std::uint32_t>(word)));
  }
  v_ = detail::cast<W, S>(t.raw());
}

template <int W, int I, bool S, q_mode Q, o_mode O>
template <int WE, bool SE>
constexpr bool fixed<W, I, S, Q, O>::normalize(integer<WE, SE>& exp) {
  // Exponents exactly, in K bits.
  constexpr int K = detail::imax(WE, 32) + 3;
  using R = detail::raw_t<K, true>;
  const int ls = leading_sign().to_int();
  const R e = detail::cast<K, true>(exp.raw());
  const R e_min = detail::cast<K, true>(integer<WE, SE>::min().raw());
  const R room = e - e_min;
  bool full = true;
  int shift = ls;
  R e_new = e - detail::cast<K, true>(ls);
  if (room < detail::cast<K, true>(ls)) {
    shift = static_cast<int>(detail::low64<K, true>(room));
    e_new = e_min;
    full = false;
  }
  if (v_ == detail::zero<W, S>()) {
    e_new = detail::zero<K, true>();
    full = true;
  }
  exp = integer<WE, SE>::from_raw(detail::cast<WE, SE>(e_new));
  v_ = detail::shl<W, S>(v_, shift);
  return full;
}

template <int W, int I, bool S, q_mode Q, o_mode O>
constexpr integer<detail::imax(I, 1), S> fixed<W, I, S, Q, O>::to_integer() const {
  return integer<detail::imax(I, 1), S>(*this);
}

}  // namespace navion
