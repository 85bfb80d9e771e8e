// The BE factor tops' RTL (rtl_gen's Verilog of navion_be_imu_factor_top
// and navion_be_vision_factor_top, Verilated) against the same tops
// compiled natively, on golden's window after four keyframes of golden's
// simulated stereo world (n = 5): every output double compared by bit
// pattern (NaN included), every integer exact. Output buffers are pre-filled
// with the same tagged NaN on both sides, so a word either side leaves
// unwritten (or writes wrongly) shows. Corner cases: an IMU factor whose
// covariance is not positive definite (zero) and one with a NaN state;
// vision factors with no and one observation, a negative disparity, a NaN
// pixel, slots out of range. Clock cycles are printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "backend_cosim_world.h"
#include "be_imu_factor_rtl.h"
#include "be_vision_factor_rtl.h"

using namespace navion::test;

namespace {

TEST(BeFactorCosim, ImuFactorBitExact) {
  World& g = world();
  const be_window& w = *g.w;
  struct C {
    std::string label;
    be_preint pim;
    be_state xi, xj;
  };
  std::vector<C> cs;
  for (int k = 0; k + 1 < w.n; ++k)
    cs.push_back({"factor " + std::to_string(k), w.imu[k], w.x[k], w.x[k + 1]});
  C zero = cs[0];
  for (double& v : zero.pim.cov9) v = 0.0;
  zero.label = "zero covariance";
  cs.push_back(zero);
  C nan = cs[1];
  nan.xj.p[1] = kNaN;
  nan.label = "NaN state";
  cs.push_back(nan);
  for (const C& c : cs) {
    double Jc[450], Jr[450], rc[15], rr[15], cc, cr;
    fill_nan(Jc, 450, 0x11);
    fill_nan(rc, 15, 0x12);
    fill_nan(&cc, 1, 0x13);
    std::memcpy(Jr, Jc, sizeof Jc);
    std::memcpy(rr, rc, sizeof rc);
    cr = cc;
    const int okc = navion_be_imu_factor_top(&c.pim, &g.h->params(), &c.xi, &c.xj, Jc, rc, &cc);
    const int okr =
        rtl::navion_be_imu_factor_top(&c.pim, &g.h->params(), &c.xi, &c.xj, Jr, rr, &cr);
    const auto cycles = rtl::navion_be_imu_factor_top_cycles();
    int bad = diff_doubles("Jw", Jc, Jr, 450) + diff_doubles("rw", rc, rr, 15) +
              diff_doubles("cost", &cc, &cr, 1);
    bad += diff_ints("return", &okc, &okr, 1);
    EXPECT_EQ(bad, 0) << c.label << ": " << bad << " output words differ";
    std::printf("imu factor %-16s ok %d: %llu cycles\n", c.label.c_str(), okc,
                static_cast<unsigned long long>(cycles));
  }
}

TEST(BeFactorCosim, VisionFactorBitExact) {
  World& g = world();
  struct C {
    std::string label;
    int slot[10] = {};
    double z[30] = {};
    int right[10] = {};
    int n = 0;
  };
  std::vector<C> cs;
  int longest = 0;
  for (std::size_t t = 0; t < g.tracks.size(); ++t)
    if (g.tracks[t].slots.size() > g.tracks[static_cast<std::size_t>(longest)].slots.size())
      longest = static_cast<int>(t);
  const auto from_track = [](const Harness::Track& t, const std::string& label) {
    C c;
    c.label = label;
    c.n = static_cast<int>(t.slots.size());
    for (int k = 0; k < c.n; ++k) {
      c.slot[k] = t.slots[static_cast<std::size_t>(k)];
      c.right[k] = t.right[static_cast<std::size_t>(k)];
      for (int a = 0; a < 3; ++a) c.z[3 * k + a] = t.z[static_cast<std::size_t>(k)][a];
    }
    return c;
  };
  cs.push_back(from_track(g.tracks[static_cast<std::size_t>(longest)], "longest track"));
  for (int t = 0; t < 3 && t < static_cast<int>(g.tracks.size()); ++t)
    cs.push_back(from_track(g.tracks[static_cast<std::size_t>(t)], "track " + std::to_string(t)));
  C none = cs[0];
  none.n = 0;
  none.label = "no observation";
  cs.push_back(none);
  C one = cs[0];
  one.n = 1;
  one.label = "one observation";
  cs.push_back(one);
  C neg = cs[0];
  for (int k = 0; k < neg.n; ++k) neg.z[3 * k + 2] = neg.z[3 * k] + 5.0;
  neg.label = "negative disparity";
  cs.push_back(neg);
  C nanz = cs[0];
  nanz.z[4] = kNaN;
  nanz.label = "NaN pixel";
  cs.push_back(nanz);
  C range = cs[0];
  range.slot[0] = -3;
  range.slot[1] = 25;
  range.label = "slots out of range";
  cs.push_back(range);
  for (const C& c : cs) {
    auto oc = std::make_unique<be_landmark>(), orr = std::make_unique<be_landmark>();
    std::memset(static_cast<void*>(oc.get()), 0x5a, sizeof(be_landmark));
    fill_nan(oc->H, 3600, 0x21);
    *orr = *oc;
    navion_be_vision_factor_top(&g.h->camera(), &g.h->params(), g.w->x, c.slot, c.z, c.right, c.n,
                                oc.get());
    rtl::navion_be_vision_factor_top(&g.h->camera(), &g.h->params(), g.w->x, c.slot, c.z, c.right,
                                     c.n, orr.get());
    const auto cycles = rtl::navion_be_vision_factor_top_cycles();
    int bad =
        diff_ints("status", &oc->status, &orr->status, 1) + diff_ints("n", &oc->n, &orr->n, 1);
    bad += diff_doubles("p_w", oc->p_w, orr->p_w, 3) + diff_doubles("H", oc->H, orr->H, 3600);
    bad += diff_doubles("e", oc->e, orr->e, 60) + diff_doubles("cost", &oc->cost, &orr->cost, 1);
    bad += diff_doubles("max_error_px", &oc->max_error_px, &orr->max_error_px, 1);
    EXPECT_EQ(bad, 0) << c.label << ": " << bad << " output words differ";
    std::printf("vision factor %-20s n %d status %d: %llu cycles\n", c.label.c_str(), c.n,
                oc->status, static_cast<unsigned long long>(cycles));
  }
}

}  // namespace
