#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" int navion_be_imu_factor_top(const be_preint* pim, const be_params* prm,
                                        const be_state* xi, const be_state* xj, double Jw[450],
                                        double rw[15], double* cost) {
  double U[225];
  if (!bk::imu_sqrt_information(*pim, prm->gyro_random_walk, prm->accel_random_walk, U)) return 0;
  *cost = bk::imu_linearize(*pim, U, prm->gravity, *xi, *xj, Jw, rw);
  return 1;
}
