#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_marginalize_top(be_window* w, be_track_store* tracks, be_system* sys,
                                          int rep[2]) {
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
