// The BE state tops' RTL (rtl_gen's Verilog of navion_be_predict_top and
// navion_be_retract_top, Verilated) against the same tops compiled
// natively, on golden's window after four keyframes of golden's simulated
// stereo world (n = 5): every double of the window after the call (states,
// IMU preintegrations, the prior) compared by bit pattern (NaN included),
// every integer exact; slots past the window are pre-filled with tagged NaNs.
// Corner cases: prediction into a full, an empty and a one-keyframe window;
// retraction of an empty window, by NaN, zero and large steps. Clock cycles
// are printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "backend_cosim_world.h"
#include "be_predict_rtl.h"
#include "be_retract_rtl.h"

using namespace navion::test;

namespace {

TEST(BeStateCosim, PredictBitExact) {
  World& g = world();
  struct C {
    std::string label;
    int n;
  };
  const std::vector<C> cs = {
      {"window of 5", g.w->n}, {"full window", 20}, {"empty window", 0}, {"one keyframe", 1}};
  for (const C& c : cs) {
    auto wc = std::make_unique<be_window>(*g.w);
    wc->n = c.n;
    for (int k = g.w->n; k < 20; ++k)
      fill_nan(wc->x[k].R, 21, 0x30 + static_cast<std::uint64_t>(k));
    auto wr = std::make_unique<be_window>(*wc);
    const be_preint& pim = g.w->imu[2];
    const int rc = navion_be_predict_top(wc.get(), &pim, &g.h->params());
    const int rr = rtl::navion_be_predict_top(wr.get(), &pim, &g.h->params());
    const auto cycles = rtl::navion_be_predict_top_cycles();
    int bad = diff_window(*wc, *wr) + diff_ints("return", &rc, &rr, 1);
    EXPECT_EQ(bad, 0) << c.label << ": " << bad << " output words differ";
    std::printf("predict %-14s returns %d: %llu cycles\n", c.label.c_str(), rc,
                static_cast<unsigned long long>(cycles));
  }
}

TEST(BeStateCosim, RetractBitExact) {
  World& g = world();
  std::mt19937 rng(5);
  std::normal_distribution<double> small(0.0, 1e-2), large(0.0, 3.0);
  struct C {
    std::string label;
    int n;
    std::vector<double> dx;
  };
  std::vector<C> cs;
  std::vector<double> dx(300);
  for (double& v : dx) v = small(rng);
  cs.push_back({"window of 5", g.w->n, dx});
  cs.push_back({"empty window", 0, dx});
  std::vector<double> big(300);
  for (double& v : big) v = large(rng);
  cs.push_back({"large steps", g.w->n, big});
  std::vector<double> nan = dx;
  nan[1] = kNaN;
  nan[15 + 4] = kNaN;
  cs.push_back({"NaN steps", g.w->n, nan});
  std::vector<double> zero(300, 0.0);
  cs.push_back({"zero step", g.w->n, zero});
  for (const C& c : cs) {
    auto wc = std::make_unique<be_window>(*g.w);
    wc->n = c.n;
    auto wr = std::make_unique<be_window>(*wc);
    navion_be_retract_top(wc.get(), c.dx.data());
    rtl::navion_be_retract_top(wr.get(), c.dx.data());
    const auto cycles = rtl::navion_be_retract_top_cycles();
    const int bad = diff_window(*wc, *wr);
    EXPECT_EQ(bad, 0) << c.label << ": " << bad << " output words differ";
    std::printf("retract %-14s n %d: %llu cycles\n", c.label.c_str(), c.n,
                static_cast<unsigned long long>(cycles));
  }
}

}  // namespace
