#include "pipe_unroll.h"

#include "navion/hls_pragmas.h"

int32_t pipe_unroll(const int16_t* x, int32_t* y, int n) {
  int16_t w[4] = {0, 0, 0, 0};
  int32_t s = 0;
  NAVION_KERNEL_BEGIN
filter:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    NAVION_UNROLL_FULL
    for (int k = 3; k > 0; --k) w[k] = w[k - 1];
    w[0] = x[i];
    int32_t acc = 0;
    NAVION_UNROLL_FULL
    for (int k = 0; k < 4; ++k) acc += int32_t(w[k]) * (k + 1);
    y[i] = acc;
  }
sum_pairs:
  NAVION_PIPELINE(1)
  NAVION_UNROLL(2)
  for (int i = 0; i < n; ++i) s += y[i];
  NAVION_KERNEL_END
  return s;
}
