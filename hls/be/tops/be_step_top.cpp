#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

static_assert(kBeStepRepWords == 19 && kBeStepValWords == 34, "the top's report sizes");

extern "C" void navion_be_step_top(const be_system* sys, be_system* work, int n,
                                   const be_step_params* prm, double dx[kBeDenseDim],
                                   int rep[kBeStepRepWords], double val[kBeStepValWords]) {
  bk::gn_step<double>(*sys, *work, n, *prm, dx, rep, val);
}
