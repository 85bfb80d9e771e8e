#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_dense_solve_top(double H[kBeDenseDim * kBeDenseDim],
                                          double x[kBeDenseDim], int n, double pivot_floor,
                                          double condition_limit, int rep[2], double piv[2]) {
  const int m = 15 * (n < 1 ? 1 : (n > kBeHorizon ? kBeHorizon : n));
  const bk::chol_report<double> r = bk::dense_cholesky<double>(H, m, pivot_floor, condition_limit);
  if (r.status == bk::kCholOk) bk::dense_solve<double>(H, m, x);
  rep[0] = r.status;
  rep[1] = r.failed_row;
  piv[0] = r.min_pivot;
  piv[1] = r.max_pivot;
}
