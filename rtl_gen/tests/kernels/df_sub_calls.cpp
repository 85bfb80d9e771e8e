#include "df_kernels.h"

NAVION_NO_INLINE static uint32_t gcd_u32(uint32_t a, uint32_t b) {
  while (b != 0) {
    const uint32_t t = a % b;
    a = b;
    b = t;
  }
  return a;
}

uint32_t df_sub_calls(const uint32_t a[16], const uint32_t b[16], uint32_t out[16]) {
  uint32_t total = 0;
  for (int i = 0; i < 16; ++i) {
    const uint32_t g = gcd_u32(a[i], b[i]);
    out[i] = g;
    total += gcd_u32(g + 1u, a[i] | 1u);
  }
  return total;
}
