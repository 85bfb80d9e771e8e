#include "pipe_fp_share.h"

#include "navion/hls_pragmas.h"

void pipe_fp_share(const double* x, double* y, int n, double c) {
  NAVION_KERNEL_BEGIN
share_loop:
  NAVION_PIPELINE(3)
  for (int i = 0; i < n; ++i) y[i] = ((x[i] * c) * x[i]) * 0.25 + x[i];
  NAVION_KERNEL_END
}
