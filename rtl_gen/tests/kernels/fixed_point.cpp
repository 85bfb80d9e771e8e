#include "fixed_point.h"

void fixed_point(const q4_12* x, const q2_14* k, q8_8_sat* y, u6_10* z, int n) {
  for (int i = 0; i < n; ++i) {
    const auto p = x[i] * k[i];           // fixed<32, 6>: exact
    const auto s = p + x[(i + 1) % n];    // fixed<33, 7>: exact
    y[i] = s;                             // round to nearest even, saturate
    z[i] = (x[i] / (k[i] + q2_14(1.5)));  // quotient, then round and clamp to [0, 64)
  }
}
