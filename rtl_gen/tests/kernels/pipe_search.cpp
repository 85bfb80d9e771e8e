#include "pipe_exit.h"

#include "navion/hls_pragmas.h"

int pipe_search(const int32_t* a, int n, int32_t threshold, int32_t* out) {
  int found = -1;
  NAVION_KERNEL_BEGIN
search:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const int32_t v = a[i];
    out[i] = v - threshold;
    if (v > threshold) {
      found = i;
      break;
    }
  }
  NAVION_KERNEL_END
  return found;
}
