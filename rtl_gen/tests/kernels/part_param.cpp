#include "part_kernels.h"

#include "navion/hls_pragmas.h"

int32_t part_param(const int16_t* x, int32_t* y, const uint8_t (&t)[16], int n) {
  NAVION_ARRAY_PARTITION(x, cyclic, 4);
  NAVION_ARRAY_PARTITION(y, cyclic, 2);
  NAVION_ARRAY_PARTITION(t, block, 4);
  int32_t s = 0;
  NAVION_KERNEL_BEGIN
quads:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const int32_t a = x[4 * i] + x[4 * i + 1];
    const int32_t b = x[4 * i + 2] * 3 - x[4 * i + 3];
    y[2 * i] = a;
    y[2 * i + 1] = b;
    s += a ^ b;
  }
  // Indices the compiler cannot place in one bank: every bank read, the
  // named one written.
  const int k = (s & 7) + int(t[s & 15] & 3);
  y[k] += t[15 - (s & 15)];
  y[2 * n - 1 - k] ^= s;
table:
  for (int i = 0; i < 8; ++i) s += t[i] * t[15 - i] + t[(i * 5) & 15];
  NAVION_KERNEL_END
  return s;
}
