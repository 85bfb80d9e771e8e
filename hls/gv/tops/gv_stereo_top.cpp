#include "navion/gv/gv_tops.h"

using namespace navion::tops;

extern "C" void navion_gv_stereo_top(const gv_point p_prev[3 * kGvMaxMatches],
                                     const gv_point p_curr[3 * kGvMaxMatches], const gv_rot R[9],
                                     int n, int max_iterations, int min_inliers, int threshold_raw,
                                     std::uint32_t seed,
                                     const std::uint8_t needed_for[kGvMaxMatches + 1],
                                     std::uint8_t inliers[kGvMaxMatches], std::int32_t t[3],
                                     std::int32_t result[3]) {
  const navion::kernels::gvk::result r =
      navion::kernels::ransac_stereo1<kGvMaxMatches, kGvMaxIterations>(
          p_prev, p_curr, R, n, max_iterations, min_inliers, threshold_raw, seed, needed_for,
          inliers, t);
  result[0] = r.status;
  result[1] = r.inliers;
  result[2] = r.iterations;
}
