#include "fp_kernels.h"

#include <cmath>

int32_t fp_compare(const double* a, const double* b, double* out, int32_t* flags, int n) {
  int32_t count = 0;
  double lo = a[0], hi = a[0];
  for (int i = 0; i < n; ++i) {
    const double x = a[i], y = b[i];
    // Ordered and unordered predicates (negations of ordered ones are unordered).
    int32_t f = (x == y) | (x != y) << 1 | (x < y) << 2 | (x <= y) << 3 | (x > y) << 4 |
                (x >= y) << 5 | !(x < y) << 6 | !(x >= y) << 7 | !(x == y) << 8 |
                (std::isnan(x) ? 1 : 0) << 9 | (std::isunordered(x, y) ? 1 : 0) << 10 |
                (std::islessgreater(x, y) ? 1 : 0) << 11;
    flags[i] = f;
    count += x < y;
    lo = x < lo ? x : lo;  // min/max chains as selects
    hi = hi < x ? x : hi;
    const double m = x > y ? x : y;
    out[4 * i] = m;
    out[4 * i + 1] = std::fabs(x) - y;
    out[4 * i + 2] = std::copysign(x, y);
    out[4 * i + 3] = -(x >= 0.0 ? y : -y);
  }
  out[4 * n] = lo;
  out[4 * n + 1] = hi;
  return count;
}
