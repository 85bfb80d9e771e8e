// The BE solver tops' RTL (rtl_gen's Verilog of navion_be_solve_top and
// navion_be_dense_solve_top, Verilated) against the same tops compiled
// natively: every word of the system after the call (H overwritten by L in
// the fixed pattern or the dense array, e overwritten by dx) compared by
// bit pattern, the status, failed row and both pivots exact. Inputs: golden's
// H and e after five keyframes of golden's simulated stereo world (n = 5),
// and from it a singular H (all zero), a zero pivot (row and column 40
// cleared), a negative pivot, an ill-conditioned H (one direction scaled by
// 1e-8), a NaN entry, and n = 0 (clamped to one keyframe). Words past the
// first n keyframes are pre-filled with a tagged NaN on both sides, so a
// stray write shows. Clock cycles are printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "band_convert.h"
#include "be_dense_solve_rtl.h"
#include "be_harness.h"
#include "be_solve_rtl.h"
#include "cosim_compare.h"

using namespace navion::test;

namespace {

struct Case {
  std::string label;
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
  int n;  // passed to the top
  int m;  // keyframes filled
};

std::vector<Case> cases() {
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
  golden_window_system(4, H, e);
  const int n = static_cast<int>(e.size()) / 15;
  std::vector<Case> out;
  out.push_back({"golden window", H, e, n, n});
  out.push_back({"singular (zero H)", Eigen::MatrixXd::Zero(H.rows(), H.cols()), e, n, n});
  Eigen::MatrixXd Hz = H;
  Hz.row(40).setZero();
  Hz.col(40).setZero();
  out.push_back({"zero pivot at row 40", Hz, e, n, n});
  Eigen::MatrixXd Hn = H;
  Hn(62, 62) = -1.0;
  out.push_back({"negative pivot", Hn, e, n, n});
  Eigen::MatrixXd Hi = H;
  Hi.row(20) *= 1e-8;
  Hi.col(20) *= 1e-8;
  out.push_back({"ill-conditioned", Hi, e, n, n});
  Eigen::MatrixXd Hq = H;
  Hq(31, 16) = Hq(16, 31) = std::numeric_limits<double>::quiet_NaN();
  out.push_back({"NaN entry", Hq, e, n, n});
  out.push_back({"n = 0", H, e, 0, 1});
  return out;
}

TEST(BeSolverCosim, BandBitExact) {
  const double floor = 1e-12, limit = 1e14;
  for (const Case& c : cases()) {
    auto sc = std::make_unique<be_system>(), sr = std::make_unique<be_system>();
    fill_nan(sc->h, navion::tops::be_system::layout::kSize, 0xb0);
    fill_nan(sc->e, 300, 0xb1);
    band_from_dense(*sc, c.H, c.e, c.m);
    *sr = *sc;
    int rc[2] = {-7, -7}, rr[2] = {-7, -7};
    double pc[2] = {-7, -7}, pr[2] = {-7, -7};
    navion_be_solve_top(sc.get(), c.n, floor, limit, rc, pc);
    rtl::navion_be_solve_top(sr.get(), c.n, floor, limit, rr, pr);
    const auto cycles = rtl::navion_be_solve_top_cycles();
    int bad = diff_doubles("h", sc->h, sr->h, navion::tops::be_system::layout::kSize);
    bad += diff_doubles("e", sc->e, sr->e, 300);
    bad += diff_doubles("piv", pc, pr, 2);
    bad += diff_ints("rep", rc, rr, 2);
    EXPECT_EQ(bad, 0) << c.label << ": " << bad << " output words differ";
    std::printf("band  %-22s n=%d status %d row %d: %llu cycles\n", c.label.c_str(), c.n, rc[0],
                rc[1], static_cast<unsigned long long>(cycles));
  }
}

TEST(BeSolverCosim, DenseBitExact) {
  const double floor = 1e-12, limit = 1e14;
  for (const Case& c : cases()) {
    const int m = 15 * c.m;
    std::vector<double> Hc(90000), xc(300);
    fill_nan(Hc.data(), 90000, 0xd0);
    fill_nan(xc.data(), 300, 0xd1);
    for (int r = 0; r < m; ++r)
      for (int k = 0; k < m; ++k) Hc[static_cast<std::size_t>(r) * m + k] = c.H(r, k);
    for (int r = 0; r < m; ++r) xc[static_cast<std::size_t>(r)] = c.e(r);
    std::vector<double> Hr = Hc, xr = xc;
    int rc[2] = {-7, -7}, rr[2] = {-7, -7};
    double pc[2] = {-7, -7}, pr[2] = {-7, -7};
    navion_be_dense_solve_top(Hc.data(), xc.data(), c.n, floor, limit, rc, pc);
    rtl::navion_be_dense_solve_top(Hr.data(), xr.data(), c.n, floor, limit, rr, pr);
    const auto cycles = rtl::navion_be_dense_solve_top_cycles();
    int bad = diff_doubles("H", Hc.data(), Hr.data(), 90000);
    bad += diff_doubles("x", xc.data(), xr.data(), 300);
    bad += diff_doubles("piv", pc, pr, 2);
    bad += diff_ints("rep", rc, rr, 2);
    EXPECT_EQ(bad, 0) << c.label << ": " << bad << " output words differ";
    std::printf("dense %-22s n=%d status %d row %d: %llu cycles\n", c.label.c_str(), c.n, rc[0],
                rc[1], static_cast<unsigned long long>(cycles));
  }
}

}  // namespace
