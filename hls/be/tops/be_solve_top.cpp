#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_solve_top(be_system* sys, int n, double pivot_floor,
                                    double condition_limit, int rep[2], double piv[2]) {
  const int m = n < 1 ? 1 : (n > kBeHorizon ? kBeHorizon : n);
  const bk::chol_report<double> r =
      bk::band_cholesky<double>(*sys, m, pivot_floor, condition_limit);
  if (r.status == bk::kCholOk) bk::band_solve<double>(*sys, m, sys->e);
  rep[0] = r.status;
  rep[1] = r.failed_row;
  piv[0] = r.min_pivot;
  piv[1] = r.max_pivot;
}
