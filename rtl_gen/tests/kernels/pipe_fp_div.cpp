#include "pipe_fp_div.h"

#include "navion/hls_pragmas.h"

void pipe_fp_div(const double* a, const double* b, double* y, int n) {
  NAVION_KERNEL_BEGIN
div_loop:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i)
    y[i] = b[i] / (__builtin_sqrt(__builtin_fabs(a[i])) + 1.0) + a[i] / b[i];
  NAVION_KERNEL_END
}
