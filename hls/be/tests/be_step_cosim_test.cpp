// The BE step top's RTL (rtl_gen's Verilog of navion_be_step_top, Verilated)
// against the same top compiled natively, on the systems of step_cases.h
// (a good first step, two systems good after three damping retries, retries
// exhausted on a negative pivot, an implausible step on every attempt, an
// ill-conditioned H, a NaN in H, a NaN in e, n = 0): dx, the report words
// and every word of the work system (the last attempt's L and solution)
// compared by bit pattern. The work system and dx start as tagged NaNs on
// both sides, so a stray or missing write shows. Clock cycles per case are
// printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "be_step_rtl.h"
#include "cosim_compare.h"
#include "step_cases.h"

using namespace navion::test;
namespace bk = navion::kernels::be;

namespace {

TEST(BeStepCosim, BitExact) {
  const gb::BeParams p;
  const bk::step_params sp = step_params_of(p);
  constexpr int kWords = navion::tops::be_system::layout::kSize;
  for (const StepCase& c : step_cases()) {
    auto sys = std::make_unique<be_system>();
    fill_nan(sys->h, kWords, 0xa0);
    fill_nan(sys->e, 300, 0xa1);
    band_from_dense(*sys, c.H, c.e, c.m);
    auto wc = std::make_unique<be_system>(), wr = std::make_unique<be_system>();
    fill_nan(wc->h, kWords, 0xa2);
    fill_nan(wc->e, 300, 0xa3);
    *wr = *wc;
    double dxc[300], dxr[300], vc[kBeStepValWords], vr[kBeStepValWords];
    int rc[kBeStepRepWords], rr[kBeStepRepWords];
    fill_nan(dxc, 300, 0xa4);
    fill_nan(dxr, 300, 0xa4);
    fill_nan(vc, kBeStepValWords, 0xa5);
    fill_nan(vr, kBeStepValWords, 0xa5);
    for (int k = 0; k < kBeStepRepWords; ++k) rc[k] = rr[k] = -7;
    navion_be_step_top(sys.get(), wc.get(), c.n, &sp, dxc, rc, vc);
    rtl::navion_be_step_top(sys.get(), wr.get(), c.n, &sp, dxr, rr, vr);
    const auto cycles = rtl::navion_be_step_top_cycles();
    int bad = diff_doubles("dx", dxc, dxr, 300);
    bad += diff_doubles("val", vc, vr, kBeStepValWords);
    bad += diff_ints("rep", rc, rr, kBeStepRepWords);
    bad += diff_doubles("work.h", wc->h, wr->h, kWords);
    bad += diff_doubles("work.e", wc->e, wr->e, 300);
    for (int k = 0; k < navion::tops::kBeHorizon; ++k) bad += wc->touched[k] != wr->touched[k];
    EXPECT_EQ(bad, 0) << c.label << ": " << bad << " output words differ";
    std::printf("%-24s n=%d ok %d attempts %d: %llu cycles\n", c.label.c_str(), c.n,
                rc[bk::kStepOk], rc[bk::kStepAttempts], static_cast<unsigned long long>(cycles));
  }
}

}  // namespace
