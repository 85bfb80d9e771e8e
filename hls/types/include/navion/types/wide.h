// Emulated N-bit two's-complement integer for compilers without _BitInt.
//
// `wide<N, S>` behaves like clang's `_BitInt(N)` (S = true) or
// `unsigned _BitInt(N)` (S = false) for the operations the fixed-point
// types use: + - * wrap modulo 2^N, / and % truncate toward zero, >> is
// arithmetic for signed values, comparisons are by value. Operands of a
// binary operator always have the same type; conversions between widths are
// explicit and extend by the source's signedness, then truncate.
//
// Representation: little-endian 64-bit limbs, always normalized so that the
// bits above N in the top limb repeat bit N-1 (signed) or are zero
// (unsigned). Normalization makes equality a limb compare and lets the top
// limb be read as a signed 64-bit number.
#pragma once

#include <cstdint>
#include <type_traits>

namespace navion::detail {

template <int N, bool S>
class wide {
  static_assert(N >= 1, "wide<N, S> needs at least one bit");

 public:
  static constexpr int kLimbs = (N + 63) / 64;
  std::uint64_t limb[kLimbs];

  wide() = default;  // trivial, like _BitInt: uninitialized unless value-initialized

  template <class T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
  constexpr wide(T v) : limb{} {  // NOLINT: mirrors implicit _BitInt conversion
    bool neg = false;
    if constexpr (std::is_signed_v<T>) neg = v < 0;
    limb[0] = static_cast<std::uint64_t>(v);
    for (int i = 1; i < kLimbs; ++i) limb[i] = neg ? ~std::uint64_t{0} : 0;
    normalize();
  }

  template <int M, bool S2>
  constexpr explicit wide(const wide<M, S2>& o) : limb{} {
    const bool neg = S2 && o.negative();
    for (int i = 0; i < kLimbs; ++i)
      limb[i] = i < wide<M, S2>::kLimbs ? o.limb[i] : (neg ? ~std::uint64_t{0} : 0);
    normalize();
  }

  template <class T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
  constexpr explicit operator T() const {
    return static_cast<T>(limb[0]);
  }

  constexpr bool negative() const { return S && (static_cast<std::int64_t>(limb[kLimbs - 1]) < 0); }

  constexpr void normalize() {
    constexpr int top_bits = N - 64 * (kLimbs - 1);  // 1..64
    if constexpr (top_bits < 64) {
      std::uint64_t& t = limb[kLimbs - 1];
      const std::uint64_t mask = (std::uint64_t{1} << top_bits) - 1;
      const bool sign = S && ((t >> (top_bits - 1)) & 1);
      t = sign ? (t | ~mask) : (t & mask);
    }
  }

  // --- arithmetic ---------------------------------------------------------
  friend constexpr wide operator+(const wide& a, const wide& b) {
    wide r;
    std::uint64_t carry = 0;
    for (int i = 0; i < kLimbs; ++i) {
      const std::uint64_t s = a.limb[i] + b.limb[i];
      const std::uint64_t c1 = s < a.limb[i];
      r.limb[i] = s + carry;
      carry = c1 | (r.limb[i] < s);
    }
    r.normalize();
    return r;
  }
  friend constexpr wide operator~(const wide& a) {
    wide r;
    for (int i = 0; i < kLimbs; ++i) r.limb[i] = ~a.limb[i];
    r.normalize();
    return r;
  }
  friend constexpr wide operator-(const wide& a) { return ~a + wide(1); }
  friend constexpr wide operator-(const wide& a, const wide& b) { return a + (-b); }

  friend constexpr wide operator*(const wide& a, const wide& b) {
    std::uint64_t acc[kLimbs] = {};
    for (int i = 0; i < kLimbs; ++i) {
      std::uint64_t carry = 0;
      for (int j = 0; i + j < kLimbs; ++j) {
        const unsigned __int128 p =
            static_cast<unsigned __int128>(a.limb[i]) * b.limb[j] + acc[i + j] + carry;
        acc[i + j] = static_cast<std::uint64_t>(p);
        carry = static_cast<std::uint64_t>(p >> 64);
      }
    }
    wide r;
    for (int i = 0; i < kLimbs; ++i) r.limb[i] = acc[i];
    r.normalize();
    return r;
  }

  // Truncating division of magnitudes; signs applied as C does. The callers
  // never divide by zero nor divide the most negative value by -1.
  static constexpr void divmod(const wide& a, const wide& b, wide& q, wide& rem) {
    const bool na = a.negative(), nb = b.negative();
    const wide ua = na ? -a : a, ub = nb ? -b : b;
    wide uq, ur;
    if constexpr (kLimbs == 1) {
      uq.limb[0] = magnitude(ua, na) / magnitude(ub, nb);
      ur.limb[0] = magnitude(ua, na) % magnitude(ub, nb);
    } else {
      // Restoring long division, one bit at a time, on 64*kLimbs+1 bits.
      std::uint64_t num[kLimbs], den[kLimbs], rr[kLimbs] = {}, qq[kLimbs] = {};
      for (int i = 0; i < kLimbs; ++i) {
        num[i] = mag_limb(ua, na, i);
        den[i] = mag_limb(ub, nb, i);
      }
      for (int bit = 64 * kLimbs - 1; bit >= 0; --bit) {
        std::uint64_t top = rr[kLimbs - 1] >> 63;  // bit shifted out
        for (int i = kLimbs - 1; i > 0; --i) rr[i] = (rr[i] << 1) | (rr[i - 1] >> 63);
        rr[0] = (rr[0] << 1) | ((num[bit / 64] >> (bit % 64)) & 1);
        bool ge = top != 0;
        if (!ge) {
          ge = true;
          for (int i = kLimbs - 1; i >= 0; --i) {
            if (rr[i] != den[i]) {
              ge = rr[i] > den[i];
              break;
            }
          }
        }
        if (ge) {
          std::uint64_t borrow = 0;
          for (int i = 0; i < kLimbs; ++i) {
            const std::uint64_t d = rr[i] - den[i];
            const std::uint64_t b1 = rr[i] < den[i];
            rr[i] = d - borrow;
            borrow = b1 | (d < borrow);
          }
          qq[bit / 64] |= std::uint64_t{1} << (bit % 64);
        }
      }
      for (int i = 0; i < kLimbs; ++i) {
        uq.limb[i] = qq[i];
        ur.limb[i] = rr[i];
      }
    }
    uq.normalize();
    ur.normalize();
    q = (na != nb) ? -uq : uq;
    rem = na ? -ur : ur;
  }
  friend constexpr wide operator/(const wide& a, const wide& b) {
    wide q, r;
    divmod(a, b, q, r);
    return q;
  }
  friend constexpr wide operator%(const wide& a, const wide& b) {
    wide q, r;
    divmod(a, b, q, r);
    return r;
  }

  // --- bitwise ------------------------------------------------------------
  friend constexpr wide operator&(const wide& a, const wide& b) {
    wide r;
    for (int i = 0; i < kLimbs; ++i) r.limb[i] = a.limb[i] & b.limb[i];
    return r;
  }
  friend constexpr wide operator|(const wide& a, const wide& b) {
    wide r;
    for (int i = 0; i < kLimbs; ++i) r.limb[i] = a.limb[i] | b.limb[i];
    return r;
  }
  friend constexpr wide operator^(const wide& a, const wide& b) {
    wide r;
    for (int i = 0; i < kLimbs; ++i) r.limb[i] = a.limb[i] ^ b.limb[i];
    return r;
  }
  // Shift counts are in [0, N): the callers guarantee it, as for _BitInt.
  friend constexpr wide operator<<(const wide& a, int n) {
    wide r;
    const int ls = n / 64, bs = n % 64;
    for (int i = kLimbs - 1; i >= 0; --i) {
      std::uint64_t v = 0;
      if (i - ls >= 0) v = a.limb[i - ls] << bs;
      if (bs && i - ls - 1 >= 0) v |= a.limb[i - ls - 1] >> (64 - bs);
      r.limb[i] = v;
    }
    r.normalize();
    return r;
  }
  friend constexpr wide operator>>(const wide& a, int n) {
    wide r;
    const std::uint64_t fill = a.negative() ? ~std::uint64_t{0} : 0;
    const int ls = n / 64, bs = n % 64;
    for (int i = 0; i < kLimbs; ++i) {
      const std::uint64_t lo = i + ls < kLimbs ? a.limb[i + ls] : fill;
      const std::uint64_t hi = i + ls + 1 < kLimbs ? a.limb[i + ls + 1] : fill;
      r.limb[i] = bs ? (lo >> bs) | (hi << (64 - bs)) : lo;
    }
    r.normalize();
    return r;
  }

  // --- comparisons ----------------------------------------------------------
  friend constexpr bool operator==(const wide& a, const wide& b) {
    for (int i = 0; i < kLimbs; ++i)
      if (a.limb[i] != b.limb[i]) return false;
    return true;
  }
  friend constexpr bool operator!=(const wide& a, const wide& b) { return !(a == b); }
  friend constexpr bool operator<(const wide& a, const wide& b) {
    const bool na = a.negative(), nb = b.negative();
    if (na != nb) return na;
    for (int i = kLimbs - 1; i >= 0; --i)
      if (a.limb[i] != b.limb[i]) return a.limb[i] < b.limb[i];
    return false;
  }
  friend constexpr bool operator>(const wide& a, const wide& b) { return b < a; }
  friend constexpr bool operator<=(const wide& a, const wide& b) { return !(b < a); }
  friend constexpr bool operator>=(const wide& a, const wide& b) { return !(a < b); }

 private:
  static constexpr std::uint64_t magnitude(const wide& u, bool was_negative) {
    // For N < 64 a negated minimum stays normalized as a negative number;
    // its magnitude is 2^(N-1), recovered by masking to N bits.
    if constexpr (N < 64) {
      return was_negative ? (u.limb[0] & ((std::uint64_t{1} << N) - 1)) : u.limb[0];
    } else {
      return u.limb[0];
    }
  }
  static constexpr std::uint64_t mag_limb(const wide& u, bool was_negative, int i) {
    // Same idea on many limbs: the magnitude of the minimum is 2^(N-1),
    // whose representation after negation is the minimum itself; masking to
    // N bits gives the unsigned magnitude.
    constexpr int top_bits = N - 64 * (kLimbs - 1);
    if (was_negative && i == kLimbs - 1 && top_bits < 64)
      return u.limb[i] & ((std::uint64_t{1} << top_bits) - 1);
    return u.limb[i];
  }
};

}  // namespace navion::detail
