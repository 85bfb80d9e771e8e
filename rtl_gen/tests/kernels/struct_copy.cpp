#include "struct_copy.h"

namespace {

void predict(double dt, const double Ri[9], const double vi[3], const double pi[3],
             const double bg[3], const double ba[3], double Rj[9], double vj[3], double pj[3]) {
  for (int k = 0; k < 9; ++k) Rj[k] = Ri[k] + dt * bg[k % 3];
  for (int k = 0; k < 3; ++k) {
    vj[k] = vi[k] + dt * ba[k];
    pj[k] = pi[k] + dt * vi[k];
  }
}

}  // namespace

int32_t struct_copy(CopyWindow* w, const double* dt) {
  if (w->n >= 4 || w->n < 1) return 0;
  const CopyState& i = w->x[w->n - 1];
  CopyState j = i;
  predict(dt[0], i.R, i.v, i.p, i.bg, i.ba, j.R, j.v, j.p);
  j.id[1] = i.id[1] + 1;
  w->x[w->n] = j;
  ++w->n;
  return w->n + w->tag;
}
