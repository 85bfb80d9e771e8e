// Cycle figures of the BE tops' RTL (Verilated models, rtl::<top>_cycles()),
// label bench: per keyframe at horizon 20, up to 200 features per keyframe,
// track age 10, on golden's simulated stereo world after 23 keyframes (the
// window full): the 19 IMU factors and every track's vision factor of the
// window (the factor kernels of the linearization), the band solver on
// golden's H, the retraction of the window; and the band against the dense
// solver on the leading n keyframes of the same H, n = 5, 10, 15, 20. Every
// run is also checked bit-exact against the C simulation (doubles by bit
// pattern). The figures are printed, never judged.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "band_convert.h"
#include "be_dense_solve_rtl.h"
#include "be_harness.h"
#include "be_retract_rtl.h"
#include "be_solve_rtl.h"
#include "cosim_compare.h"
#include "window_cosim_world.h"
#if NAVION_BE_FACTOR_RTL
#include "be_imu_factor_rtl.h"
#include "be_vision_factor_rtl.h"
#endif

using namespace navion::test;

namespace {

// The figures' world (window_cosim_world.h) and golden's H, e of its window.
struct Figures {
  Harness* h;
  const be_window* w;
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
};

Figures& figures() {
  static Figures* s = [] {
    Full& f = full();
    gb::Smoother g = f.h->golden();
    gb::BlockSystem sys;
    g.linearize(sys);
    return new Figures{f.h.get(), f.w.get(), sys.dense(), sys.e()};
  }();
  return *s;
}

struct SolveCycles {
  unsigned long long band = 0, dense = 0;
};

SolveCycles solve_cycles(const Figures& f, int n) {
  SolveCycles out;
  auto sc = std::make_unique<be_system>();
  band_from_dense(*sc, f.H, f.e, n);
  auto sr = std::make_unique<be_system>(*sc);
  int rc[2], rr[2];
  double pc[2], pr[2];
  const double floor = f.h->params().pivot_floor, limit = f.h->params().condition_limit;
  navion_be_solve_top(sc.get(), n, floor, limit, rc, pc);
  rtl::navion_be_solve_top(sr.get(), n, floor, limit, rr, pr);
  out.band = rtl::navion_be_solve_top_cycles();
  EXPECT_EQ(rc[0], 0);
  EXPECT_EQ(diff_doubles("h", sc->h, sr->h, be_system::layout::kSize) +
                diff_doubles("e", sc->e, sr->e, 300) + diff_ints("rep", rc, rr, 2) +
                diff_doubles("piv", pc, pr, 2),
            0)
      << "band n=" << n;
  const int m = 15 * n;
  std::vector<double> Hc(90000, 0.0), xc(300, 0.0);
  for (int r = 0; r < m; ++r) {
    xc[static_cast<std::size_t>(r)] = f.e(r);
    for (int c = 0; c < m; ++c) Hc[static_cast<std::size_t>(r) * m + c] = f.H(r, c);
  }
  std::vector<double> Hr = Hc, xr = xc;
  navion_be_dense_solve_top(Hc.data(), xc.data(), n, floor, limit, rc, pc);
  rtl::navion_be_dense_solve_top(Hr.data(), xr.data(), n, floor, limit, rr, pr);
  out.dense = rtl::navion_be_dense_solve_top_cycles();
  EXPECT_EQ(diff_doubles("H", Hc.data(), Hr.data(), 90000) +
                diff_doubles("x", xc.data(), xr.data(), 300) + diff_ints("rep", rc, rr, 2) +
                diff_doubles("piv", pc, pr, 2),
            0)
      << "dense n=" << n;
  return out;
}

#if NAVION_BE_FACTOR_RTL
TEST(BeCosimFigures, CyclesPerKeyframeAtHorizon20) {
  Figures& f = figures();
  const be_window& w = *f.w;
  ASSERT_EQ(w.n, 20);
  // IMU factors.
  unsigned long long imu = 0;
  for (int k = 0; k + 1 < w.n; ++k) {
    double Jc[450], Jr[450], rc[15], rr[15], cc = 0, cr = 0;
    const int oc =
        navion_be_imu_factor_top(&w.imu[k], &f.h->params(), &w.x[k], &w.x[k + 1], Jc, rc, &cc);
    const int orr =
        rtl::navion_be_imu_factor_top(&w.imu[k], &f.h->params(), &w.x[k], &w.x[k + 1], Jr, rr, &cr);
    imu += rtl::navion_be_imu_factor_top_cycles();
    EXPECT_EQ(diff_doubles("Jw", Jc, Jr, 450) + diff_doubles("rw", rc, rr, 15) +
                  diff_doubles("cost", &cc, &cr, 1) + diff_ints("ok", &oc, &orr, 1),
              0)
        << "IMU factor " << k;
  }
  // Vision factors of every track of the window.
  unsigned long long vis = 0;
  int tracks = 0, valid = 0;
  auto oc = std::make_unique<be_landmark>(), orr = std::make_unique<be_landmark>();
  for (const Harness::Track& t : f.h->window_tracks()) {
    int slot[10] = {}, right[10] = {};
    double z[30] = {};
    const int n = static_cast<int>(t.slots.size());
    for (int k = 0; k < n; ++k) {
      slot[k] = t.slots[static_cast<std::size_t>(k)];
      right[k] = t.right[static_cast<std::size_t>(k)];
      for (int a = 0; a < 3; ++a) z[3 * k + a] = t.z[static_cast<std::size_t>(k)][a];
    }
    std::memset(static_cast<void*>(oc.get()), 0, sizeof(be_landmark));
    std::memset(static_cast<void*>(orr.get()), 0, sizeof(be_landmark));
    navion_be_vision_factor_top(&f.h->camera(), &f.h->params(), w.x, slot, z, right, n, oc.get());
    rtl::navion_be_vision_factor_top(&f.h->camera(), &f.h->params(), w.x, slot, z, right, n,
                                     orr.get());
    vis += rtl::navion_be_vision_factor_top_cycles();
    ++tracks;
    valid += oc->status == 0;
    EXPECT_EQ(diff_ints("status", &oc->status, &orr->status, 1) +
                  diff_doubles("H", oc->H, orr->H, 3600) + diff_doubles("e", oc->e, orr->e, 60) +
                  diff_doubles("cost", &oc->cost, &orr->cost, 1) +
                  diff_doubles("p_w", oc->p_w, orr->p_w, 3),
              0)
        << "track " << tracks;
  }
  // Solver and retraction.
  const SolveCycles s = solve_cycles(f, 20);
  auto wc = std::make_unique<be_window>(w), wr = std::make_unique<be_window>(w);
  std::vector<double> dx(300, 0.0);
  {
    auto sys = std::make_unique<be_system>();
    band_from_dense(*sys, f.H, f.e, 20);
    int rep[2];
    double piv[2];
    navion_be_solve_top(sys.get(), 20, f.h->params().pivot_floor, f.h->params().condition_limit,
                        rep, piv);
    std::memcpy(dx.data(), sys->e, sizeof(double) * 300);
  }
  navion_be_retract_top(wc.get(), dx.data());
  rtl::navion_be_retract_top(wr.get(), dx.data());
  const unsigned long long ret = rtl::navion_be_retract_top_cycles();
  int bad = 0;
  for (int k = 0; k < 20; ++k) bad += diff_doubles("x", wc->x[k].R, wr->x[k].R, 21);
  EXPECT_EQ(bad, 0) << "retraction";
  std::printf(
      "RTL cycles per keyframe, horizon 20, up to 200 features, age 10 (%d tracks, %d valid):\n",
      tracks, valid);
  std::printf("  linearization: 19 IMU factors      %12llu\n", imu);
  std::printf("  linearization: %3d vision factors  %12llu\n", tracks, vis);
  std::printf("  solve: band Cholesky + substitutions %10llu\n", s.band);
  std::printf("  retraction of 20 states            %12llu\n", ret);
  std::printf("  sum                                %12llu\n", imu + vis + s.band + ret);
}
#endif

// Solve and retraction alone (without the factor models).
TEST(BeCosimFigures, SolveAndRetractAtHorizon20) {
  Figures& f = figures();
  const SolveCycles s = solve_cycles(f, 20);
  auto wc = std::make_unique<be_window>(*f.w), wr = std::make_unique<be_window>(*f.w);
  std::vector<double> dx(300, 0.0);
  {
    auto sys = std::make_unique<be_system>();
    band_from_dense(*sys, f.H, f.e, 20);
    int rep[2];
    double piv[2];
    navion_be_solve_top(sys.get(), 20, f.h->params().pivot_floor, f.h->params().condition_limit,
                        rep, piv);
    std::memcpy(dx.data(), sys->e, sizeof(double) * 300);
  }
  navion_be_retract_top(wc.get(), dx.data());
  rtl::navion_be_retract_top(wr.get(), dx.data());
  int bad = 0;
  for (int k = 0; k < 20; ++k) bad += diff_doubles("x", wc->x[k].R, wr->x[k].R, 21);
  EXPECT_EQ(bad, 0) << "retraction";
  std::printf(
      "horizon 20: band solve %llu cycles, dense solve %llu cycles, retraction %llu cycles\n",
      s.band, s.dense, static_cast<unsigned long long>(rtl::navion_be_retract_top_cycles()));
}

TEST(BeCosimFigures, BandAgainstDenseSolver) {
  Figures& f = figures();
  std::printf("horizon | band cycles | dense cycles | dense / band\n");
  for (int n : {5, 10, 15, 20}) {
    const SolveCycles s = solve_cycles(f, n);
    std::printf("%7d | %11llu | %12llu | %.2f\n", n, s.band, s.dense,
                static_cast<double>(s.dense) / static_cast<double>(s.band));
  }
}

}  // namespace
