// Golden's window after four keyframes of golden's simulated stereo world
// (n = 5), shared by the BE factor and state co-simulation tests, and the
// bit-pattern comparison of whole preintegrations and windows.
#pragma once

#include <cstring>
#include <limits>
#include <memory>
#include <vector>

#include "be_harness.h"
#include "cosim_compare.h"

namespace navion::test {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct World {
  std::unique_ptr<Harness> h;
  std::unique_ptr<be_window> w;
  std::vector<Harness::Track> tracks;
};

inline World& world() {
  static World* s = [] {
    auto* p = new World;
    p->h = std::make_unique<Harness>(true, 7u);
    for (int k = 1; k <= 4; ++k) p->h->step(p->h->next_input());
    p->w = std::make_unique<be_window>();
    std::memset(static_cast<void*>(p->w.get()), 0, sizeof(be_window));
    p->h->window(*p->w);
    p->tracks = p->h->window_tracks();
    return p;
  }();
  return *s;
}

inline int diff_preint(const char* name, const be_preint& c, const be_preint& r) {
  int bad = diff_doubles(name, c.bg, r.bg, 22);  // bg, ba, dR, dv, dp, dt_sum
  bad += diff_ints(name, &c.steps, &r.steps, 1);
  bad += diff_doubles(name, c.dR_dbg, r.dR_dbg, 45 + 81 + 225);
  return bad;
}

inline int diff_window(const be_window& c, const be_window& r) {
  int bad =
      diff_ints("n", &c.n, &r.n, 1) + diff_ints("oldest_row", &c.oldest_row, &r.oldest_row, 1);
  for (int k = 0; k < 20; ++k) bad += diff_doubles("x", c.x[k].R, r.x[k].R, 21);
  for (int k = 0; k < 19; ++k) bad += diff_preint("imu", c.imu[k], r.imu[k]);
  using PS = decltype(c.prior.sys);
  bad += diff_doubles("prior.h", c.prior.sys.h, r.prior.sys.h, PS::layout::kSize);
  bad += diff_doubles("prior.e", c.prior.sys.e, r.prior.sys.e, PS::kSlots * 15);
  for (int k = 0; k < PS::kSlots; ++k) bad += c.prior.sys.touched[k] != r.prior.sys.touched[k];
  for (int k = 0; k < PS::kSlots; ++k)
    bad += diff_doubles("prior.lin", c.prior.lin[k].R, r.prior.lin[k].R, 21);
  return bad;
}

}  // namespace navion::test
