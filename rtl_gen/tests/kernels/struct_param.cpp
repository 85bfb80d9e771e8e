#include "struct_param.h"

double struct_param(MixSystem* sys, const double* in, int n) {
  double acc = 0.0;
  for (int i = 0; i < n; ++i) {
    const int k = (i * 5 + sys->col[i % 7]) % 12;
    const int k2 = k < 0 ? k + 12 : k;
    if (!sys->touched[k2 % 10]) {
      sys->touched[k2 % 10] = true;
      ++sys->count;
    }
    sys->diag[k2] = sys->diag[k2] * sys->scale + in[i];
    sys->band[i % 9] += int64_t(k2) - sys->col[(i + 3) % 7];
    acc += sys->diag[k2];
  }
  sys->col[n % 7] = int16_t(sys->count * 3 - 7);
  sys->flag = uint8_t(sys->flag ^ (sys->count & 0xff));
  sys->scale = acc * 0.5;
  return acc;
}
