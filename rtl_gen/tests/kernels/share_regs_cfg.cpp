#include "share_regs_cfg.h"

#include "navion/hls_pragmas.h"

void share_regs_cfg(const int32_t* a, int n, int32_t sel, double* y, int32_t out[8]) {
  NAVION_KERNEL_BEGIN
  const int32_t b0 = a[0] * 3 + sel;  // read at the very end too
  const int32_t b1 = a[1] ^ sel;      // read only after the first loop
  const double g = double(b0) * 0.5 + double(b1);
  int32_t acc = 0, mx = -2147483647 - 1;
  int i = 0;
scan:
  NAVION_PIPELINE_OFF
  for (; i < n; ++i) {
    const int32_t v = a[i] * b0 + i;
    if (v > mx) mx = v;
    if ((v & 15) == (sel & 15)) break;  // early exit
    const int32_t w = v >> 3;
    acc += (w & 1) ? w : -v;
  }
  int32_t c;
  if (i == n) {
    const int32_t t = acc * b1;
    c = t - mx;
  } else {
    const int32_t t = mx * b1 + i;
    c = t ^ acc;
  }
  // Pipelined, reading values of the blocks before it; g lives through it.
  const double gc = g * double(c & 255);
lift:
  NAVION_PIPELINE(1)
  NAVION_INDEPENDENT  // one y per iteration
      for (int k = 0; k < n; ++k) y[k] = double(a[k]) * gc + g;
  int32_t h = 0;
rounds:
  NAVION_PIPELINE_OFF
  for (int r = 0; r < 3; ++r) {
    const int32_t o = c * (r + 1) + b0;  // read in the inner loop
  inner:
    NAVION_PIPELINE_OFF
    for (int j = 0; j < n; j += 2) h = h * 5 + (a[j] ^ o);
    h ^= b1 + r;
  }
  int32_t s;
  switch (sel & 3) {
    case 0:
      s = h + b0;
      break;
    case 1:
      s = h - c;
      break;
    case 2:
      s = (h ^ mx) + i;
      break;
    default:
      s = acc - h;
      break;
  }
  out[0] = b0;
  out[1] = acc;
  out[2] = mx;
  out[3] = i;
  out[4] = c;
  out[5] = h;
  out[6] = s;
  out[7] = int32_t(g * 4.0) + b0;
  NAVION_KERNEL_END
}
