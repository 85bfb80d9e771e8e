#include "navion/be/be_tops.h"

using namespace navion::tops;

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
