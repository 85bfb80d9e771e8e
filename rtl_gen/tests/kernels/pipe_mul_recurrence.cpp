#include "pipe_mul_recurrence.h"

#include "navion/hls_pragmas.h"

uint32_t pipe_mul_recurrence(const uint32_t* a, int n, uint32_t seed) {
  uint32_t h = seed;
  NAVION_KERNEL_BEGIN
hash_loop:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) h = h * 0x9e3779b1u + a[i];
  NAVION_KERNEL_END
  return h;
}
