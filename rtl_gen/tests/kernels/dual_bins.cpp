#include "dual_port.h"

#include "navion/hls_pragmas.h"

void dual_bins(const uint8_t* v, int n, int32_t* bins) {
  NAVION_KERNEL_BEGIN
bins_loop:
  NAVION_PIPELINE(1)
  for (int k = 0; k < n; ++k) {
    const int b = v[k] & 7;
    bins[b] = bins[b] + k + 1;
  }
  NAVION_KERNEL_END
}
