#include "pipe_accumulate.h"

#include "navion/hls_pragmas.h"

int32_t pipe_accumulate(const int32_t* a, int n) {
  int32_t s = 0;
  NAVION_KERNEL_BEGIN
sum_loop:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) s += a[i] ^ (i & 7);
  NAVION_KERNEL_END
  return s;
}
