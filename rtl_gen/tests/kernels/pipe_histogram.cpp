#include "pipe_histogram.h"

#include "navion/hls_pragmas.h"

void pipe_histogram(const uint8_t* in, int n, uint16_t* bins) {
  uint16_t hist[16];
  NAVION_KERNEL_BEGIN
clear_bins:
  NAVION_PIPELINE(1)
  for (int k = 0; k < 16; ++k) hist[k] = 0;
count_bins:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const int b = (in[i] ^ (in[i] >> 4)) & 15;
    hist[b] = uint16_t(hist[b] + 1);
  }
copy_bins:
  NAVION_PIPELINE(1)
  for (int k = 0; k < 16; ++k) bins[k] = hist[k];
  NAVION_KERNEL_END
}
