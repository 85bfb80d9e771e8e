#include "navion/be/be_tops.h"

using namespace navion::tops;

extern "C" int navion_be_module_top(int phase, be_window* w, be_track_store* tracks,
                                    const be_camera* cam, const be_params* prm,
                                    const be_step_params* sprm, const be_preint* pim, int n,
                                    int only_oldest, be_system* sys, be_system* work,
                                    double dx[kBeDenseDim], int rep[kBeStepRepWords],
                                    double val[kBeStepValWords]) {
  switch (phase) {
    case kBePhaseLinearize:
      navion_be_linearize_top(w, tracks, cam, prm, only_oldest, sys, rep, val);
      return 0;
    case kBePhaseStep:
      navion_be_step_top(sys, work, n, sprm, dx, rep, val);
      return 0;
    case kBePhaseRetract:
      navion_be_retract_top(w, dx);
      return 0;
    case kBePhaseMarginalize:
      navion_be_marginalize_top(w, tracks, sys, rep);
      return 0;
    case kBePhasePredict:
      return navion_be_predict_top(w, pim, prm);
    default:
      return 0;
  }
}
