#include "pipe_exit.h"

#include "navion/hls_pragmas.h"

int32_t pipe_two_exits(const int32_t* a, int n, int32_t lo, int32_t hi, int32_t* where) {
  int32_t s = 0;
  int i = 0;
  int32_t low = 0;
  NAVION_KERNEL_BEGIN
sum_until:
  NAVION_PIPELINE(1)
  for (; i < n; ++i) {
    const int32_t v = a[i];
    if (v < lo) {
      low = v;
      goto too_low;
    }
    s += v;
    if (s > hi) goto too_high;
  }
  NAVION_KERNEL_END
  *where = n;
  return s;
too_low:
  *where = -1 - i;
  return low * 3 + s;
too_high:
  *where = 1000 + i;
  return s - hi;
}
