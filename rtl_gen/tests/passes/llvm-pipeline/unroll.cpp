// A local array and a loop NAVION_UNROLL_FULL asks to unroll (four copies).
#include <cstdint>

#include "navion/hls_pragmas.h"

int32_t unroll(const int32_t* x) {
  int32_t acc = 0;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 4; ++k) acc += x[k] * (k + 1);
  return acc;
}
