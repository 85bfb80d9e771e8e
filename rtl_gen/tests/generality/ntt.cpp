#include "ntt.h"

namespace {

constexpr uint32_t kP = 65537;

uint32_t mulmod(uint32_t a, uint32_t b) { return uint32_t(uint64_t(a) * b % kP); }

uint32_t powmod(uint32_t b, uint32_t e) {
  uint32_t r = 1;
  for (; e; e >>= 1, b = mulmod(b, b))
    if (e & 1) r = mulmod(r, b);
  return r;
}

// In-place iterative Cooley-Tukey with bit-reversed input order.
void transform(uint32_t a[16], uint32_t root) {
  for (uint32_t i = 0; i < 16; ++i) {
    const uint32_t j = (i >> 3 & 1) | (i >> 1 & 2) | (i << 1 & 4) | (i << 3 & 8);
    if (i < j) {
      const uint32_t t = a[i];
      a[i] = a[j];
      a[j] = t;
    }
  }
  for (uint32_t len = 2; len <= 16; len <<= 1) {
    const uint32_t w = powmod(root, 16 / len);
    for (uint32_t start = 0; start < 16; start += len) {
      uint32_t wk = 1;
      for (uint32_t k = 0; k < len / 2; ++k) {
        const uint32_t u = a[start + k], v = mulmod(a[start + k + len / 2], wk);
        a[start + k] = (u + v) % kP;
        a[start + k + len / 2] = (u + kP - v) % kP;
        wk = mulmod(wk, w);
      }
    }
  }
}

}  // namespace

int32_t ntt(uint32_t x[16]) {
  const uint32_t root = powmod(3, 65536 / 16);  // a primitive 16th root of unity
  uint32_t orig[16], back[16];
  for (int i = 0; i < 16; ++i) orig[i] = x[i] % kP;
  for (int i = 0; i < 16; ++i) x[i] = orig[i];
  transform(x, root);
  for (int i = 0; i < 16; ++i) back[i] = x[i];
  transform(back, powmod(root, kP - 2));  // the inverse root
  const uint32_t inv16 = powmod(16, kP - 2);
  int32_t bad = 0;
  for (int i = 0; i < 16; ++i) bad += mulmod(back[i], inv16) != orig[i];
  return bad;
}
