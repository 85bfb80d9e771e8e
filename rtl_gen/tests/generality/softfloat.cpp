#include "softfloat.h"

namespace {

constexpr uint64_t kHidden = uint64_t(1) << 52;
constexpr uint64_t kFraction = kHidden - 1;

struct Unpacked {
  uint64_t sign;  // 0 or 1
  int32_t exp;    // biased
  uint64_t sig;   // with the hidden bit; 0 for zero
};

Unpacked unpack(uint64_t x) {
  const int32_t e = int32_t(x >> 52) & 0x7ff;
  return {x >> 63, e, e ? (x & kFraction) | kHidden : 0};
}

// s holds the significand with three guard bits (bit 55 leading); rounds to
// nearest even and packs.
uint64_t roundPack(uint64_t sign, int32_t exp, uint64_t s) {
  const uint64_t rem = s & 7;
  s >>= 3;
  if (rem > 4 || (rem == 4 && (s & 1))) ++s;
  if (s == (kHidden << 1)) {
    s >>= 1;
    ++exp;
  }
  return sign << 63 | uint64_t(exp) << 52 | (s & kFraction);
}

// Shifts right keeping a sticky bit of everything shifted out.
uint64_t shiftSticky(uint64_t x, int32_t n) {
  if (n <= 0) return x;
  if (n >= 63) return x != 0;
  return x >> n | ((x & ((uint64_t(1) << n) - 1)) != 0);
}

uint64_t add(Unpacked a, Unpacked b) {
  if (a.sig == 0) return b.sig ? (b.sign << 63 | uint64_t(b.exp) << 52 | (b.sig & kFraction)) : 0;
  if (b.sig == 0) return a.sign << 63 | uint64_t(a.exp) << 52 | (a.sig & kFraction);
  if (b.exp > a.exp || (b.exp == a.exp && b.sig > a.sig)) {
    const Unpacked t = a;
    a = b;
    b = t;
  }
  uint64_t x = a.sig << 3;
  const uint64_t y = shiftSticky(b.sig << 3, a.exp - b.exp);
  int32_t exp = a.exp;
  if (a.sign == b.sign) {
    x += y;
    if (x >> 56) {
      x = shiftSticky(x, 1);
      ++exp;
    }
  } else {
    x -= y;
    if (x == 0) return 0;
    while (!(x >> 55)) {
      x <<= 1;
      --exp;
    }
  }
  return roundPack(a.sign, exp, x);
}

uint64_t mul(const Unpacked& a, const Unpacked& b) {
  const uint64_t sign = a.sign ^ b.sign;
  if (a.sig == 0 || b.sig == 0) return sign << 63;
  // 53 x 53 bits as four 32 x 32 products: hi:lo is the 106-bit product.
  const uint64_t al = a.sig & 0xffffffffu, ah = a.sig >> 32;
  const uint64_t bl = b.sig & 0xffffffffu, bh = b.sig >> 32;
  const uint64_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
  const uint64_t mid = (ll >> 32) + (lh & 0xffffffffu) + (hl & 0xffffffffu);
  const uint64_t lo = (mid << 32) | (ll & 0xffffffffu);
  const uint64_t hi = hh + (lh >> 32) + (hl >> 32) + (mid >> 32);
  int32_t exp = a.exp + b.exp - 1023;
  // The product is in [2^104, 2^106): keep 56 bits (leading bit 55) + sticky.
  const int32_t top = (hi >> 41) ? 50 : 49;  // bits of lo below the 56 kept
  if (top == 50) ++exp;
  const uint64_t kept = hi << (64 - top) | lo >> top;
  const uint64_t sticky = (lo & ((uint64_t(1) << top) - 1)) != 0;
  return roundPack(sign, exp, kept | sticky);
}

uint64_t div(const Unpacked& a, const Unpacked& b) {
  const uint64_t sign = a.sign ^ b.sign;
  if (a.sig == 0) return sign << 63;
  // Restoring division: q = floor(a.sig * 2^56 / b.sig), in (2^55, 2^57).
  uint64_t rem = a.sig, q = 0;
  for (int i = 0; i < 57; ++i) {
    const bool bit = rem >= b.sig;
    if (bit) rem -= b.sig;
    q = q << 1 | uint64_t(bit);
    rem <<= 1;
  }
  int32_t exp = a.exp - b.exp + 1023;
  if (q >> 56) {
    q = shiftSticky(q, 1);
  } else {
    --exp;
  }
  return roundPack(sign, exp, q | uint64_t(rem != 0));
}

}  // namespace

uint64_t softfloat(uint64_t a, uint64_t b, int32_t op) {
  const Unpacked x = unpack(a);
  Unpacked y = unpack(b);
  switch (op) {
    case 0:
      return add(x, y);
    case 1:
      y.sign ^= 1;
      return add(x, y);
    case 2:
      return mul(x, y);
    default:
      return div(x, y);
  }
}
