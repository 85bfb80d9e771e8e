#include "pipe_fp_limit.h"

#include "navion/hls_pragmas.h"

void pipe_fp_limit(const double* a, const double* b, double* y, int n) {
  NAVION_KERNEL_BEGIN
limit_loop:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const double u = a[i], v = b[i];
    y[i] = ((u * v + u * u) + v * v) - 2.0 * u;
  }
  NAVION_KERNEL_END
}
