#include "navion/ife/ife_tops.h"

using namespace navion::tops;

extern "C" void navion_ife_preintegrate_top(const ife_params* params, const double bg[3],
                                            const double ba[3],
                                            const std::int64_t t_ns[kIfeMaxSamples],
                                            const float gyro[3 * kIfeMaxSamples],
                                            const float accel[3 * kIfeMaxSamples], int n,
                                            std::int64_t t_begin, std::int64_t t_end,
                                            ife_preint* out, ife_report* rep) {
  const int m = n < 0 ? 0 : (n > kIfeMaxSamples ? kIfeMaxSamples : n);
  navion::kernels::ife::preint_reset(*out, bg, ba);
  *rep = navion::kernels::ife::preintegrate_interval<double, kIfeMaxSamples>(
      *out, *params, t_ns, gyro, accel, m, t_begin, t_end);
}
