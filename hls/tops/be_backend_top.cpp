#include "be_backend_top.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_linearize_top(const be_window* w, const be_track_store* tracks, const be_camera* cam,
                                        const be_params* prm, int only_oldest, be_system* sys, int report[9],
                                        double* cost) {
  static be_landmark scratch;  // a landmark's status, point and cost (its H and e stay unused: band_sink streams into sys)
  const bk::lin_report<double> r = bk::linearize_window(*w, *tracks, *cam, *prm, only_oldest != 0, *sys, scratch);
  for (int k = 0; k < 7; ++k) report[k] = r.status[k];
  report[7] = r.vision_factors;
  report[8] = r.imu_failed;
  *cost = r.cost;
}

extern "C" int navion_be_imu_factor_top(const be_preint* pim, const be_params* prm, const be_state* xi,
                                        const be_state* xj, double Jw[450], double rw[15], double* cost) {
  double U[225];
  if (!bk::imu_sqrt_information(*pim, prm->gyro_random_walk, prm->accel_random_walk, U)) return 0;
  *cost = bk::imu_linearize(*pim, U, prm->gravity, *xi, *xj, Jw, rw);
  return 1;
}

extern "C" void navion_be_vision_factor_top(const be_camera* cam, const be_params* prm, const be_state states[20],
                                            const int slot[10], const double z[30], const int right[10], int n,
                                            be_landmark* out) {
  bk::vision_obs<double> obs[kBeAge];
  const int m = n < 0 ? 0 : (n > kBeAge ? kBeAge : n);
  for (int k = 0; k < m; ++k) {
    obs[k].slot = slot[k] < 0 ? 0 : (slot[k] >= kBeHorizon ? kBeHorizon - 1 : slot[k]);
    for (int c = 0; c < 3; ++c) obs[k].z[c] = z[3 * k + c];
    obs[k].right = right[k] != 0 && prm->vision.stereo != 0;
  }
  bk::vision_linearize<double, kBeAge>(*cam, prm->vision, states, obs, m, *out);
}

extern "C" void navion_be_marginalize_top(be_window* w, be_track_store* tracks, be_system* sys, int rep[2]) {
  rep[0] = 0;
  rep[1] = 0;
  if (w->n < 2) return;
  const bk::marg_report r = bk::marginalize_oldest(*sys, w->n, w->x, w->prior);
  rep[0] = r.kept;
  rep[1] = r.regularized;
  bk::track_age_out(*tracks, w->oldest_row);
  for (int k = 0; k + 1 < w->n; ++k) {
    w->x[k] = w->x[k + 1];
    if (k + 2 < w->n) w->imu[k] = w->imu[k + 1];
  }
  --w->n;
  w->oldest_row = (w->oldest_row + 1) % be_track_store::kKeyframes;
}

extern "C" int navion_be_predict_top(be_window* w, const be_preint* pim, const be_params* prm) {
  if (w->n >= kBeHorizon || w->n < 1) return 0;
  const int n = w->n;
  const be_state& i = w->x[n - 1];
  double R[9], v[3], p[3];
  navion::kernels::ife::preint_predict(*pim, prm->gravity, i.R, i.v, i.p, i.bg, i.ba, R, v, p);
  // Field by field (the biases carry over): the new state is written in
  // place rather than built in a local struct and copied.
  be_state& j = w->x[n];
  for (int k = 0; k < 9; ++k) j.R[k] = R[k];
  for (int k = 0; k < 3; ++k) {
    j.p[k] = p[k];
    j.v[k] = v[k];
    j.bg[k] = i.bg[k];
    j.ba[k] = i.ba[k];
  }
  w->imu[n - 1] = *pim;
  w->n = n + 1;
  return 1;
}

extern "C" void navion_be_retract_top(be_window* w, const double dx[300]) {
  bk::retract_window<double, kBeHorizon>(w->x, w->n, dx);
}
