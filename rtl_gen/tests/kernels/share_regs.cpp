#include "share_regs.h"

#include "navion/hls_pragmas.h"

void share_regs(const double* x, const int32_t* k, int n, double* y, int32_t* z, double out[6]) {
  NAVION_KERNEL_BEGIN
  // Straight-line: temporaries whose lives overlap in part.
  const double a = x[0], b = x[1];
  const double t1 = a * b + a;
  const double t2 = t1 * t1 - b;
  const double t3 = (t2 - a) * (t1 + b);
  const double t4 = t3 / (1.0 + t2 * t2);
  const double t5 = t4 * a - t3 * b + t1;
  out[0] = t5 * t5 + t4;
scale:
  NAVION_PIPELINE(1)
  NAVION_INDEPENDENT  // one y per iteration
      for (int i = 0; i < n; ++i) y[i] = ((x[i] * t1 + t4) * x[i] - t2) * x[i] + t5;
  double s = 0.0;
dot:
  NAVION_PIPELINE(1)  // the sum's recurrence sets the II
  for (int i = 0; i < n; ++i) s += x[i] * y[i] - t3;
  const int32_t m = n * 7 - 5;
mix:
  NAVION_PIPELINE(1)
  NAVION_INDEPENDENT  // one z per iteration
      for (int i = 0; i < n; ++i) {
    const int32_t v = k[i] * 3 + (k[i] >> 2);
    const int32_t w = (v ^ (k[i] << 1)) + i;
    z[i] = w > m ? w - m : m - w;
  }
  // Blocks of their own: the branch and the loop body that is not pipelined.
  double u;
  if (s > t5) {
    const double p = s * t1 - t2;
    u = p * p + s / (1.0 + p * p);
  } else {
    const double q = t2 * s + t4;
    u = q - s * q * t1;
  }
  out[1] = u;
  double acc = 0.0;
  int32_t hits = 0;
rounds:
  NAVION_PIPELINE_OFF
  for (int r = 0; r < 4; ++r) {
    const double e = u * double(r) + a;
    const double f = e * e - t1;
    const double g = f / (1.0 + e * e);
    acc += g * f - e;
    if (g > 0.25) ++hits;
  }
  out[2] = acc;
  out[3] = double(hits);
  out[4] = s;
  out[5] = n > 0 ? double(z[n - 1]) + t3 : t3;
  NAVION_KERNEL_END
}
