#include "pipe_exit.h"

#include "navion/hls_pragmas.h"

int32_t pipe_argmin(const int16_t* a, int n, const int32_t* b, int m, int32_t* out) {
  int16_t best16 = INT16_MAX;
  int idx16 = 0;
  NAVION_KERNEL_BEGIN
argmin16:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const int16_t v = a[i];
    if (v < best16) {
      best16 = v;
      idx16 = i;
    }
  }
  int32_t best32 = INT32_MAX;
  int idx32 = 0;
argmin32:
  NAVION_PIPELINE(1)
  for (int i = 0; i < m; ++i) {
    const int32_t v = b[i];
    if (v < best32) {
      best32 = v;
      idx32 = i;
    }
  }
  NAVION_KERNEL_END
  out[0] = best16;
  out[1] = idx16;
  out[2] = best32;
  return idx32;
}
