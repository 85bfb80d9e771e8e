#include "pipe_exit.h"

#include "navion/hls_pragmas.h"

int32_t pipe_return(const int16_t* a, int n, int32_t target, uint8_t* counts) {
  int32_t prev = 0;
  uint8_t odd = 0;
  NAVION_KERNEL_BEGIN
pairs:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const int32_t x = a[i];
    odd = uint8_t(odd + (x & 1));
    counts[i] = odd;
    if (i > 0 && prev + x == target) return i;
    prev = x;
  }
  NAVION_KERNEL_END
  return -1;
}
