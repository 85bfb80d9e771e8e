// The back end as one module for synthesis: one call runs one phase, each
// phase exactly the top of its name (be_backend_top.h, be_step_top.h),
// called with the same arguments. The phases never run at once, so in one
// module they share one pool of binary64 units (rtl_gen's unit binding) and
// their registers (rtl_gen's register sharing) instead of a pool and
// registers per top. The host's sequencing (testbench be_adapter.h) is
// the same; the cycles of a phase are its top's plus the dispatch.
#pragma once

#include "be_backend_top.h"
#include "be_step_top.h"

namespace navion::tops {
enum be_phase : int {
  kBePhaseLinearize = 0,    // navion_be_linearize_top(w, tracks, cam, prm, only_oldest, sys, rep, &val[0])
  kBePhaseStep = 1,         // navion_be_step_top(sys, work, n, sprm, dx, rep, val)
  kBePhaseRetract = 2,      // navion_be_retract_top(w, dx)
  kBePhaseMarginalize = 3,  // navion_be_marginalize_top(w, tracks, sys, rep)
  kBePhasePredict = 4,      // returns navion_be_predict_top(w, pim, prm)
};
}  // namespace navion::tops

// One phase of the back end (navion::tops::be_phase); returns the predict
// phase's result, 0 for the other phases and for an unknown phase (which
// writes nothing).
extern "C" int navion_be_module_top(int phase, navion::tops::be_window* w, navion::tops::be_track_store* tracks,
                                    const navion::tops::be_camera* cam, const navion::tops::be_params* prm,
                                    const navion::tops::be_step_params* sprm, const navion::tops::be_preint* pim,
                                    int n, int only_oldest, navion::tops::be_system* sys,
                                    navion::tops::be_system* work, double dx[300], int rep[19], double val[34]);
