#include "navion/gv/gv_tops.h"

using namespace navion::tops;

extern "C" void navion_gv_mono_top(const gv_bearing f_prev[3 * kGvMaxMatches],
                                   const gv_bearing f_curr[3 * kGvMaxMatches], const gv_rot R[9],
                                   int n, int max_iterations, int min_inliers, int thr2_raw,
                                   std::uint32_t seed,
                                   const std::uint8_t needed_for[kGvMaxMatches + 1],
                                   std::uint8_t inliers[kGvMaxMatches], std::int32_t t[3],
                                   std::int32_t result[3]) {
  const navion::kernels::gvk::result r =
      navion::kernels::ransac_mono2<kGvMaxMatches, kGvMaxIterations>(
          f_prev, f_curr, R, n, max_iterations, min_inliers, thr2_raw, seed, needed_for, inliers,
          t);
  result[0] = r.status;
  result[1] = r.inliers;
  result[2] = r.iterations;
}
