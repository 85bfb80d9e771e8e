// RTL cycles of one keyframe of the back end at the figures' world (horizon
// 20, up to 200 features per keyframe, track age 10, golden's simulated
// stereo world after 23 keyframes: the window full), every part run on its
// Verilated model and on the C simulation of the same top, the outputs
// compared by bit pattern (doubles, NaN payloads and signed zeros included;
// integers exact; output memories pre-filled with tagged NaNs):
//   linearization  navion_be_linearize_top (prior, 19 IMU factors, every track)
//   solve          navion_be_solve_top on the H, e the linearization wrote
//   retraction     navion_be_retract_top by the solver's dx
//   marginalization navion_be_linearize_top with only_oldest = 1 (the oldest
//                  keyframe's factors), then navion_be_marginalize_top (Schur
//                  complement into the prior, track age-out, window shift)
// Built only with -DNAVION_BE_WINDOW_RTL=ON (the two window models take
// minutes to build); label cosim. The cycles are printed, never judged.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "be_linearize_rtl.h"
#include "be_marginalize_rtl.h"
#include "be_retract_rtl.h"
#include "be_solve_rtl.h"
#include "window_cosim_world.h"

using namespace navion::test;

namespace {

TEST(BeWindowCosim, KeyframeAtHorizon20BitExact) {
  Full& f = full();
  const be_window& w = *f.w;
  ASSERT_EQ(w.n, 20);
  const be_params& prm = f.h->params();
  const be_camera& cam = f.h->camera();

  // Linearization of the whole window.
  auto sc = std::make_unique<be_system>(), sr = std::make_unique<be_system>();
  nan_system(*sc, 0x51);
  nan_system(*sr, 0x51);
  int lc[9], lr[9];
  double cc = 0, cr = 0;
  navion_be_linearize_top(&w, &f.h->tracks(), &cam, &prm, 0, sc.get(), lc, &cc);
  rtl::navion_be_linearize_top(&w, &f.h->tracks(), &cam, &prm, 0, sr.get(), lr, &cr);
  const unsigned long long lin = rtl::navion_be_linearize_top_cycles();
  EXPECT_EQ(diff_system("lin", *sc, *sr, 20) + diff_ints("report", lc, lr, 9) +
                diff_doubles("cost", &cc, &cr, 1),
            0)
      << "linearization";
  EXPECT_GT(lc[7], 0) << "no vision factor in the window";

  // Solve on the linearization's system.
  auto qc = std::make_unique<be_system>(*sc), qr = std::make_unique<be_system>(*sc);
  int rc[2], rr[2];
  double pc[2], pr[2];
  navion_be_solve_top(qc.get(), 20, prm.pivot_floor, prm.condition_limit, rc, pc);
  rtl::navion_be_solve_top(qr.get(), 20, prm.pivot_floor, prm.condition_limit, rr, pr);
  const unsigned long long sol = rtl::navion_be_solve_top_cycles();
  EXPECT_EQ(rc[0], 0) << "the window's H is not positive definite";
  EXPECT_EQ(diff_system("solve", *qc, *qr, 20) + diff_ints("rep", rc, rr, 2) +
                diff_doubles("piv", pc, pr, 2),
            0)
      << "solve";

  // Retraction by dx.
  auto wc = std::make_unique<be_window>(w), wr = std::make_unique<be_window>(w);
  navion_be_retract_top(wc.get(), qc->e);
  rtl::navion_be_retract_top(wr.get(), qc->e);
  const unsigned long long ret = rtl::navion_be_retract_top_cycles();
  EXPECT_EQ(diff_window(*wc, *wr), 0) << "retraction";

  // Marginalization of the oldest keyframe of the retracted window.
  auto tc = std::make_unique<be_track_store>(f.h->tracks()),
       tr = std::make_unique<be_track_store>(f.h->tracks());
  auto mc = std::make_unique<be_system>(), mr = std::make_unique<be_system>();
  nan_system(*mc, 0x61);
  nan_system(*mr, 0x61);
  int olc[9], olr[9];
  double occ = 0, ocr = 0;
  navion_be_linearize_top(wc.get(), tc.get(), &cam, &prm, 1, mc.get(), olc, &occ);
  rtl::navion_be_linearize_top(wc.get(), tc.get(), &cam, &prm, 1, mr.get(), olr, &ocr);
  const unsigned long long mlin = rtl::navion_be_linearize_top_cycles();
  EXPECT_EQ(diff_system("oldest", *mc, *mr, 20) + diff_ints("oldest report", olc, olr, 9) +
                diff_doubles("oldest cost", &occ, &ocr, 1),
            0)
      << "linearization of the oldest keyframe's factors";
  int mrc[2], mrr[2];
  navion_be_marginalize_top(wc.get(), tc.get(), mc.get(), mrc);
  rtl::navion_be_marginalize_top(wr.get(), tr.get(), mr.get(), mrr);
  const unsigned long long mar = mlin + rtl::navion_be_marginalize_top_cycles();
  EXPECT_EQ(diff_window(*wc, *wr) + diff_tracks(*tc, *tr) + diff_system("scratch", *mc, *mr, 20) +
                diff_ints("rep", mrc, mrr, 2),
            0)
      << "marginalization";
  std::printf(
      "marginalization: %llu cycles linearizing the oldest keyframe's factors, %llu "
      "marginalizing\n",
      mlin, mar - mlin);
  EXPECT_EQ(wc->n, 19);
  EXPECT_GT(mrc[0], 0) << "the prior keeps no keyframe";

  const unsigned long long sum = lin + sol + ret + mar;
  std::printf(
      "RTL cycles of one keyframe, horizon 20, up to 200 features, age 10 (%d vision factors):\n",
      lc[7]);
  std::printf("  linearization    %12llu  %5.1f %%\n", lin,
              100.0 * static_cast<double>(lin) / static_cast<double>(sum));
  std::printf("  solve            %12llu  %5.1f %%\n", sol,
              100.0 * static_cast<double>(sol) / static_cast<double>(sum));
  std::printf("  marginalization  %12llu  %5.1f %%\n", mar,
              100.0 * static_cast<double>(mar) / static_cast<double>(sum));
  std::printf("  retraction       %12llu  %5.1f %%\n", ret,
              100.0 * static_cast<double>(ret) / static_cast<double>(sum));
  std::printf("  sum              %12llu  (%.1f keyframes/s at 83.3 MHz)\n", sum,
              83.3e6 / static_cast<double>(sum));
}

}  // namespace
