// A loop asked for II 1 and an accumulation recurrence through a divider
// asked for II 1 as well (the recurrence sets its II). The divisor is a
// run-time value: a division by a constant is a multiply (div-by-constant).
#include <cstdint>

#include "navion/hls_pragmas.h"

int32_t pipe(const int32_t* x, int32_t* y, int n) {
  int32_t s = 0;
scale:
  NAVION_PIPELINE(1)
  for (int i = 0; i < 64; ++i) y[i] = x[i] * 3 + 1;
divide:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) s = (s + x[i]) / (n | 7);
  return s;
}
