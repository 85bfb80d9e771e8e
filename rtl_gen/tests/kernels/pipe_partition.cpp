#include "pipe_partition.h"

#include "navion/hls_pragmas.h"

namespace {
const int16_t kCoef[4] = {3, -5, 7, 11};
}

int32_t pipe_partition(const int16_t* x, int32_t* y, int n) {
  int16_t table[32];
  NAVION_ARRAY_PARTITION(table, cyclic, 4);
  int32_t halves[32];
  NAVION_ARRAY_PARTITION(halves, block, 2);
  int16_t w[4] = {0, 0, 0, 0};
  NAVION_ARRAY_PARTITION(w, complete, 0);
  NAVION_ARRAY_PARTITION(kCoef, complete, 0);
  int32_t s = 0;
  NAVION_KERNEL_BEGIN
fill:
  NAVION_PIPELINE(1)
  for (int i = 0; i < 32; ++i) table[i] = int16_t(i * 37 - n);
quads:
  NAVION_PIPELINE(1)
  for (int i = 0; i < 8; ++i) {
    int32_t q = 0;
    NAVION_UNROLL_FULL
    for (int k = 0; k < 4; ++k) q += int32_t(table[4 * i + k]) * (k + 1);
    halves[i] = q;
    halves[i + 16] = q ^ 0x55;
  }
rest:
  NAVION_PIPELINE(1)
  for (int i = 8; i < 16; ++i) {
    halves[i] = i * 3;
    halves[i + 16] = -i;
  }
pairs:
  NAVION_PIPELINE(1)
  for (int i = 0; i < 16; ++i) s += halves[i] - halves[i + 16];
filter:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    NAVION_UNROLL_FULL
    for (int k = 3; k > 0; --k) w[k] = w[k - 1];
    w[0] = x[i];
    int32_t acc = 0;
    NAVION_UNROLL_FULL
    for (int k = 0; k < 4; ++k) acc += int32_t(w[k]) * kCoef[k];
    y[i] = acc + s;
  }
  NAVION_KERNEL_END
  return s;
}
