#include "dual_port.h"

#include "navion/hls_pragmas.h"

void dual_axpy(const double* x, double* y, int n, double w) {
  NAVION_KERNEL_BEGIN
  if (n > 0) y[0] = y[0] + y[0];
axpy:
  NAVION_PIPELINE(1)
  NAVION_INDEPENDENT  // one entry of y per iteration
      for (int k = 0; k < n; ++k) y[k] = y[k] + w * x[k];
  NAVION_KERNEL_END
}
