// The back end as one module (navion_be_module_top, be_module_top.cpp) on its
// RTL, one keyframe at the figures' world (horizon 20, up to 200 features,
// age 10, golden's stereo world with the window full): every phase in the
// host's order — linearization of the window, the damped step, the
// retraction by its dx, the linearization of the oldest keyframe's
// factors, the marginalization, the prediction of the next keyframe — on
// the module's Verilated model and on the C simulation of the phase's own
// top with the same inputs, the outputs compared by bit pattern (output
// memories pre-filled with tagged NaNs). An unknown phase writes nothing.
// Built only with -DNAVION_BE_WINDOW_RTL=ON; label cosim. The cycles per
// phase are printed, never judged.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "be_module_rtl.h"
#include "navion/be/be_tops.h"
#include "step_cases.h"
#include "window_cosim_world.h"

using namespace navion::test;

namespace {

constexpr int kRep = navion::tops::kBeStepRepWords, kVal = navion::tops::kBeStepValWords;

struct Io {
  std::unique_ptr<be_system> work = std::make_unique<be_system>();
  double dx[300], val[kVal];
  int rep[kRep];
  explicit Io(std::uint64_t tag) {
    nan_system(*work, tag);
    fill_nan(dx, 300, tag + 2);
    fill_nan(val, kVal, tag + 3);
    for (int& r : rep) r = -7;
  }
};

int diff_io(const char* name, const Io& c, const Io& r, int rep_words, int val_words) {
  return diff_ints(name, c.rep, r.rep, rep_words) + diff_doubles(name, c.val, r.val, val_words);
}

TEST(BeModuleCosim, EveryPhaseOfAKeyframeBitExact) {
  Full& f = full();
  ASSERT_EQ(f.w->n, 20);
  const be_params& prm = f.h->params();
  const be_camera& cam = f.h->camera();
  const be_step_params sprm = step_params_of(f.h->golden_params());
  const be_preint pim = to_kernel(f.h->next_input().pim);
  auto wc = std::make_unique<be_window>(*f.w), wr = std::make_unique<be_window>(*f.w);
  auto tc = std::make_unique<be_track_store>(f.h->tracks()),
       tr = std::make_unique<be_track_store>(f.h->tracks());
  auto sc = std::make_unique<be_system>(), sr = std::make_unique<be_system>();
  nan_system(*sc, 0x71);
  nan_system(*sr, 0x71);
  unsigned long long cyc[6];
  auto module = [&](int phase, int n, int only_oldest, Io& io) {
    return rtl::navion_be_module_top(phase, wr.get(), tr.get(), &cam, &prm, &sprm, &pim, n,
                                     only_oldest, sr.get(), io.work.get(), io.dx, io.rep, io.val);
  };

  // Linearization of the window.
  Io lc(0x80), lr(0x80);
  navion_be_linearize_top(wc.get(), tc.get(), &cam, &prm, 0, sc.get(), lc.rep, lc.val);
  module(kBePhaseLinearize, 0, 0, lr);
  cyc[0] = rtl::navion_be_module_top_cycles();
  EXPECT_EQ(diff_system("lin", *sc, *sr, 20) + diff_io("lin", lc, lr, 9, 1), 0) << "linearization";
  EXPECT_GT(lc.rep[7], 0) << "no vision factor in the window";

  // The damped step on that system.
  Io qc(0x90), qr(0x90);
  navion_be_step_top(sc.get(), qc.work.get(), 20, &sprm, qc.dx, qc.rep, qc.val);
  module(kBePhaseStep, 20, 0, qr);
  cyc[1] = rtl::navion_be_module_top_cycles();
  EXPECT_EQ(diff_system("work", *qc.work, *qr.work, 20) + diff_doubles("dx", qc.dx, qr.dx, 300) +
                diff_io("step", qc, qr, kRep, kVal),
            0)
      << "step";
  EXPECT_EQ(qc.rep[navion::kernels::be::kStepOk], 1) << "no good step on the window";

  // Retraction by the step's dx.
  navion_be_retract_top(wc.get(), qc.dx);
  module(kBePhaseRetract, 0, 0, qc);
  cyc[2] = rtl::navion_be_module_top_cycles();
  EXPECT_EQ(diff_window(*wc, *wr), 0) << "retraction";

  // The oldest keyframe's factors, then the marginalization.
  Io oc(0xa0), orr(0xa0);
  nan_system(*sc, 0xb0);
  nan_system(*sr, 0xb0);
  navion_be_linearize_top(wc.get(), tc.get(), &cam, &prm, 1, sc.get(), oc.rep, oc.val);
  module(kBePhaseLinearize, 0, 1, orr);
  cyc[3] = rtl::navion_be_module_top_cycles();
  EXPECT_EQ(diff_system("oldest", *sc, *sr, 20) + diff_io("oldest", oc, orr, 9, 1), 0)
      << "oldest factors";
  Io mc(0xc0), mr(0xc0);
  navion_be_marginalize_top(wc.get(), tc.get(), sc.get(), mc.rep);
  module(kBePhaseMarginalize, 0, 0, mr);
  cyc[4] = rtl::navion_be_module_top_cycles();
  EXPECT_EQ(diff_window(*wc, *wr) + diff_tracks(*tc, *tr) + diff_system("scratch", *sc, *sr, 20) +
                diff_ints("rep", mc.rep, mr.rep, 2),
            0)
      << "marginalization";
  EXPECT_EQ(wc->n, 19);

  // The next keyframe predicted from the newest.
  Io pc(0xd0), pr(0xd0);
  const int okc = navion_be_predict_top(wc.get(), &pim, &prm);
  const int okr = module(kBePhasePredict, 0, 0, pr);
  cyc[5] = rtl::navion_be_module_top_cycles();
  EXPECT_EQ(okc, 1);
  EXPECT_EQ(okr, okc);
  EXPECT_EQ(diff_window(*wc, *wr), 0) << "prediction";

  // A phase the module does not know: nothing written, 0 returned.
  auto before = std::make_unique<be_window>(*wr);
  Io uc(0xe0), ur(0xe0);
  EXPECT_EQ(module(7, 20, 0, ur), 0);
  EXPECT_EQ(diff_window(*before, *wr) + diff_io("unknown", uc, ur, kRep, kVal) +
                diff_doubles("dx", uc.dx, ur.dx, 300),
            0);

  const char* names[6] = {"linearization",   "step",      "retraction", "oldest factors",
                          "marginalization", "prediction"};
  std::printf("navion_be_module_top, one keyframe (%d vision factors), RTL cycles per phase:\n",
              lc.rep[7]);
  unsigned long long sum = 0;
  for (int k = 0; k < 6; ++k) {
    std::printf("  %-16s %10llu\n", names[k], cyc[k]);
    sum += cyc[k];
  }
  std::printf("  %-16s %10llu\n", "keyframe", sum);
}

}  // namespace
