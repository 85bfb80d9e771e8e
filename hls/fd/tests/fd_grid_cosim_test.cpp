// FD in RTL against C simulation, bit-exact: the candidate lists of a
// 64 x 48 textured frame, then the selection of features
// around existing ones from that list, then the subpixel refinement of the
// selected corners (and of corners at the frame's border). Cycles per call
// reported.
#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>

#include "navion/fd/fd_tops.h"
#include "navion/test/test_images.h"
#include "fd_detect_small_rtl.h"
#include "fd_refine_small_rtl.h"
#include "fd_select_small_rtl.h"

namespace {

using namespace navion::tops;
constexpr int kRows = kFdSmallRows, kCols = kFdSmallCols, kC = kFdSmallCandidates,
              kF = kFdSmallFeatures;

}  // namespace

TEST(CosimFd, DetectAndSelectBitExact) {
  for (const std::uint64_t seed : {71u, 72u}) {
    const cv::Mat img = navion::test::textured_frame(kRows, kCols, seed);
    std::vector<fd_score> ca(kC), cb(kC);
    std::vector<std::uint16_t> xa(kC), ya(kC), xb(kC), yb(kC);
    std::vector<std::uint8_t> na(8), nb(8);
    // FdParams defaults: border 8, quality 0.001 (1049 / 2^20), min_score 1e-6 (raw 19).
    const int ta = navion_fd_detect_small_top(img.ptr<std::uint8_t>(), xa.data(), ya.data(),
                                              ca.data(), na.data(), 8, 1049, 19);
    const int tb = rtl::navion_fd_detect_small_top(img.ptr<std::uint8_t>(), xb.data(), yb.data(),
                                                   cb.data(), nb.data(), 8, 1049, 19);
    const auto dcycles = rtl::navion_fd_detect_small_top_cycles();
    EXPECT_EQ(ta, tb) << "candidate count, seed " << seed;
    int bad = 0;
    for (int c = 0; c < 8; ++c) {
      EXPECT_EQ(na[c], nb[c]) << "cell " << c;
      for (int k = 0; k < na[c]; ++k) {
        const int i = c * 8 + k;
        bad += xa[i] != xb[i] || ya[i] != yb[i] || ca[i].to_double() != cb[i].to_double();
      }
    }
    EXPECT_EQ(bad, 0) << "candidates differ, seed " << seed;
    std::vector<fd_coord> ex(kF), ey(kF);
    ex[0] = fd_coord(20.4);
    ey[0] = fd_coord(20.7);
    ex[1] = fd_coord(40.0);
    ey[1] = fd_coord(30.2);
    std::vector<std::uint16_t> oxa(kF), oya(kF), oxb(kF), oyb(kF);
    const int sel_a =
        navion_fd_select_small_top(xa.data(), ya.data(), na.data(), ex.data(), ey.data(), 2, 12,
                                   oxa.data(), oya.data(), 6 * 6 * 65536);
    const int sel_b =
        rtl::navion_fd_select_small_top(xa.data(), ya.data(), na.data(), ex.data(), ey.data(), 2,
                                        12, oxb.data(), oyb.data(), 6 * 6 * 65536);
    EXPECT_EQ(sel_a, sel_b);
    for (int i = 0; i < sel_a; ++i) {
      EXPECT_EQ(oxa[i], oxb[i]) << "feature " << i;
      EXPECT_EQ(oya[i], oyb[i]) << "feature " << i;
    }
    std::printf(
        "[ measured ] seed %llu: %d candidates, detect %llu cycles (%.1f cycles/pixel); %d "
        "selected, "
        "select %llu cycles\n",
        static_cast<unsigned long long>(seed), ta, static_cast<unsigned long long>(dcycles),
        double(dcycles) / (kRows * kCols), sel_a,
        static_cast<unsigned long long>(rtl::navion_fd_select_small_top_cycles()));
  }
}

// Refinement of the corners selected on two textured frames, plus corners at
// the border (the window leaves the frame), on a flat frame (singular
// structure tensor) and on uniform noise (the largest gradients and sums:
// the widths of the solve); iteration limits 40 (golden's default) and 1,
// epsilon 0.001 px (eps2_raw = round(1e-6 * 2^24) = 17) and 0 (never
// converges early). Every output word equal. Cycles: the window loop at
// II 1 (196 steps) and the solve per iteration.
TEST(CosimFd, RefineBitExact) {
  int cases = 0;
  for (const std::uint64_t seed : {71u, 72u, 0u, 1u}) {
    cv::Mat img = seed == 0 ? cv::Mat(kRows, kCols, CV_8U, cv::Scalar(128))
                            : navion::test::textured_frame(kRows, kCols, seed);
    if (seed == 1) cv::RNG(7).fill(img, cv::RNG::UNIFORM, 0, 256);  // uniform noise
    std::vector<fd_score> cand(kC);
    std::vector<std::uint16_t> cx(kC), cy(kC), x(kF), y(kF);
    std::vector<std::uint8_t> cn(8);
    navion_fd_detect_small_top(img.ptr<std::uint8_t>(), cx.data(), cy.data(), cand.data(),
                               cn.data(), 8, 1049, 19);
    std::vector<fd_coord> ex(kF), ey(kF);
    int n = seed <= 1
                ? 0
                : navion_fd_select_small_top(cx.data(), cy.data(), cn.data(), ex.data(), ey.data(),
                                             0, kF - 4, x.data(), y.data(), 6 * 6 * 65536);
    for (const auto& [bx, by] : {std::pair{0, 0}, {kCols - 1, kRows - 1}, {3, 40}, {60, 2}})
      if (n < kF) x[n] = std::uint16_t(bx), y[n] = std::uint16_t(by), ++n;
    if (seed == 1) {  // noise: corners spread over the frame
      cv::RNG rng(11);
      for (; n < kF; ++n)
        x[n] = std::uint16_t(rng.uniform(0, kCols)), y[n] = std::uint16_t(rng.uniform(0, kRows));
    }
    for (const auto& [iters, eps2] : {std::pair{40, 17}, {1, 17}, {40, 0}}) {
      std::vector<fd_coord> ax(kF), ay(kF), bx(kF), by(kF);
      navion_fd_refine_small_top(img.ptr<std::uint8_t>(), x.data(), y.data(), n, ax.data(),
                                 ay.data(), iters, eps2);
      rtl::navion_fd_refine_small_top(img.ptr<std::uint8_t>(), x.data(), y.data(), n, bx.data(),
                                      by.data(), iters, eps2);
      int bad = 0;
      for (int i = 0; i < n; ++i) {
        const bool diff =
            ax[i].to_double() != bx[i].to_double() || ay[i].to_double() != by[i].to_double();
        bad += diff;
        if (diff)
          ADD_FAILURE() << "seed " << seed << " iterations " << iters << " corner " << i << " at ("
                        << x[i] << ", " << y[i] << "): C-sim (" << ax[i].to_double() << ", "
                        << ay[i].to_double() << "), RTL (" << bx[i].to_double() << ", "
                        << by[i].to_double() << ")";
      }
      EXPECT_EQ(bad, 0);
      ++cases;
      std::printf("[ measured ] refine seed %llu, %d corners, %d iterations: %llu cycles\n",
                  static_cast<unsigned long long>(seed), n, iters,
                  static_cast<unsigned long long>(rtl::navion_fd_refine_small_top_cycles()));
    }
  }
  EXPECT_EQ(cases, 12);
}
