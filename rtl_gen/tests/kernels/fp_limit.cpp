#include "fp_limit.h"

void fp_limit(double a, double b, double c, double d, double e, double f, double g, double h,
              double* y) {
  const double p0 = a * b, p1 = c * d, p2 = e * f, p3 = g * h;
  const double p4 = a * h, p5 = b * g, p6 = c * f, p7 = d * e;
  y[0] = (p0 + p1) + (p2 + p3);
  y[1] = (p4 - p5) + (p6 - p7);
  y[2] = a / b;
  y[3] = c / d;
  y[4] = __builtin_sqrt(e * e + f * f);
}
