#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_vision_factor_top(const be_camera* cam, const be_params* prm,
                                            const be_state states[kBeHorizon],
                                            const int slot[kBeAge], const double z[3 * kBeAge],
                                            const int right[kBeAge], int n, be_landmark* out) {
  bk::vision_obs<double> obs[kBeAge];
  const int m = n < 0 ? 0 : (n > kBeAge ? kBeAge : n);
  for (int k = 0; k < m; ++k) {
    obs[k].slot = slot[k] < 0 ? 0 : (slot[k] >= kBeHorizon ? kBeHorizon - 1 : slot[k]);
    for (int c = 0; c < 3; ++c) obs[k].z[c] = z[3 * k + c];
    obs[k].right = right[k] != 0 && prm->vision.stereo != 0;
  }
  bk::vision_linearize<double, kBeAge>(*cam, prm->vision, states, obs, m, *out);
}
