#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_retract_top(be_window* w, const double dx[kBeDenseDim]) {
  bk::retract_window<double, kBeHorizon>(w->x, w->n, dx);
}
