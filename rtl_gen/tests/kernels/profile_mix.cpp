#include "profile_mix.h"

#include "navion/hls_pragmas.h"

int32_t profile_mix(const int16_t* x, int32_t* y, int n) {
  int32_t acc = x[0] >> 2;
  NAVION_KERNEL_BEGIN
rows:
  for (int i = 0; i < 4; ++i) {
  cols:
    for (int j = 0; j < 4; ++j) y[i * 4 + j] = x[i * 4 + j] * (i + 1) - j;
  }
sum:
  NAVION_PIPELINE(1)
  for (int k = 0; k < 16; ++k) acc += y[k] ^ k;
scan:
  for (int k = 0; k < n; ++k) {
    if (x[k] > 0)
      acc += x[k] * 3;
    else
      acc -= 1;
  }
  NAVION_KERNEL_END
  return acc;
}
