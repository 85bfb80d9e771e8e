#include "rsa.h"

namespace {

uint32_t powmod(uint32_t b, uint32_t e, uint32_t m) {
  uint32_t r = 1;
  b %= m;
  for (; e; e >>= 1) {
    if (e & 1) r = r * b % m;
    b = b * b % m;
  }
  return r;
}

}  // namespace

int32_t rsa(int32_t first, int32_t count, uint32_t* digest) {
  const uint32_t n = 61 * 53, e = 17, d = 2753;
  int32_t bad = 0;
  uint32_t h = 0;
  if (count > 64) count = 64;
  for (int32_t i = 0; i < count; ++i) {
    const uint32_t m = uint32_t(first + i) % n;
    const uint32_t c = powmod(m, e, n);
    h = (h << 5 | h >> 27) ^ c;
    bad += powmod(c, d, n) != m;
  }
  *digest = h;
  return bad;
}
