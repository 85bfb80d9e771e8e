#include "pipe_mac.h"

#include "navion/hls_pragmas.h"

void pipe_mac(const int32_t* a, const int32_t* b, int64_t c, int64_t* y, int n) {
  NAVION_KERNEL_BEGIN
mac_loop:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) y[i] = (int64_t(a[i]) * b[i] + c) >> 7;
  NAVION_KERNEL_END
}
