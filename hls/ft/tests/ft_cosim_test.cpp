// FT in RTL against C simulation, bit-exact: the pyramid of a 128 x 96 frame
// (compressed level 0 and both 8-bit levels) and the tracking of 8 features
// from that frame into a shifted, noisier copy (positions and statuses),
// plus random stimuli. Cycles per call are reported.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "navion/ft/ft_tops.h"
#include "navion/test/test_images.h"
#include "ft_pyramid_small_rtl.h"
#include "ft_track_small_rtl.h"

namespace {

using navion::kernels::fc::word;
using navion::tops::ft_coord;
constexpr int kRows = navion::tops::kFtSmallRows;
constexpr int kCols = navion::tops::kFtSmallCols;
constexpr int kN = navion::tops::kFtSmallFeatures;

struct Pyr {
  std::vector<word> l0 = std::vector<word>(navion::tops::kFtSmallWords0);
  std::vector<std::uint8_t> l1 = std::vector<std::uint8_t>(navion::tops::kFtSmallPixels1);
  std::vector<std::uint8_t> l2 = std::vector<std::uint8_t>(navion::tops::kFtSmallPixels2);
};

Pyr pyramid_both(const cv::Mat& frame, const char* what) {
  Pyr a, b;
  navion_ft_pyramid_small_top(frame.ptr<std::uint8_t>(), a.l0.data(), a.l1.data(), a.l2.data());
  rtl::navion_ft_pyramid_small_top(frame.ptr<std::uint8_t>(), b.l0.data(), b.l1.data(),
                                   b.l2.data());
  std::printf("[ measured ] %s: pyramid %llu cycles (%d pixels)\n", what,
              static_cast<unsigned long long>(rtl::navion_ft_pyramid_small_top_cycles()),
              kRows * kCols);
  int bad = 0;
  for (std::size_t i = 0; i < a.l0.size(); ++i)
    if (a.l0[i].to_int64() != b.l0[i].to_int64() && ++bad <= 5)
      ADD_FAILURE() << what << ": level 0 word " << i << " C-sim " << a.l0[i].to_int64() << " RTL "
                    << b.l0[i].to_int64();
  for (std::size_t i = 0; i < a.l1.size(); ++i)
    if (a.l1[i] != b.l1[i] && ++bad <= 5)
      ADD_FAILURE() << what << ": level 1 pixel " << i << " C-sim " << int(a.l1[i]) << " RTL "
                    << int(b.l1[i]);
  for (std::size_t i = 0; i < a.l2.size(); ++i)
    if (a.l2[i] != b.l2[i] && ++bad <= 5)
      ADD_FAILURE() << what << ": level 2 pixel " << i << " C-sim " << int(a.l2[i]) << " RTL "
                    << int(b.l2[i]);
  EXPECT_EQ(bad, 0) << what << ": pyramid differs";
  return a;
}

void track_both(const Pyr& p, const Pyr& n, const std::vector<double>& xs,
                const std::vector<double>& ys, double dx, double dy, const char* what) {
  std::vector<ft_coord> px(kN), py(kN), ax(kN), ay(kN);
  for (int i = 0; i < kN; ++i) {
    px[i] = ft_coord(xs[i]);
    py[i] = ft_coord(ys[i]);
    ax[i] = ft_coord(xs[i] + dx);
    ay[i] = ft_coord(ys[i] + dy);
  }
  std::vector<ft_coord> bx = ax, by = ay;
  std::vector<std::uint8_t> sa(kN, 255), sb(kN, 255);
  // FtParams defaults in raw units: 30 iterations, epsilon 0.1 px, min_eigen
  // 1e-4, max_residual 20 (lk::params_from).
  const auto prm = navion::kernels::lk::params_from(30, 0.1, 1e-4, 20.0, 15);
  navion_ft_track_small_top(p.l0.data(), p.l1.data(), p.l2.data(), n.l0.data(), n.l1.data(),
                            n.l2.data(), px.data(), py.data(), ax.data(), ay.data(), sa.data(), kN,
                            prm.max_iterations, prm.eps2, prm.min_eig2, prm.max_sad);
  rtl::navion_ft_track_small_top(p.l0.data(), p.l1.data(), p.l2.data(), n.l0.data(), n.l1.data(),
                                 n.l2.data(), px.data(), py.data(), bx.data(), by.data(), sb.data(),
                                 kN, prm.max_iterations, prm.eps2, prm.min_eig2, prm.max_sad);
  const auto cycles = rtl::navion_ft_track_small_top_cycles();
  int tracked = 0;
  for (int i = 0; i < kN; ++i) {
    EXPECT_EQ(ax[i].to_double(), bx[i].to_double()) << what << ": feature " << i << " x";
    EXPECT_EQ(ay[i].to_double(), by[i].to_double()) << what << ": feature " << i << " y";
    EXPECT_EQ(sa[i], sb[i]) << what << ": feature " << i << " status";
    tracked += sa[i] == 0;
  }
  std::printf(
      "[ measured ] %s: tracking %llu cycles for %d features (%d tracked), %.0f cycles/feature\n",
      what, static_cast<unsigned long long>(cycles), kN, tracked, double(cycles) / kN);
}

}  // namespace

TEST(CosimFt, RenderedFramesBitExact) {
  const cv::Mat f0 = navion::test::textured_frame(kRows, kCols, 31);
  cv::Mat f1;
  const double dx = 1.7, dy = -0.8;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::warpAffine(f0, f1, shift, f0.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  const Pyr p = pyramid_both(f0, "textured frame");
  const Pyr n = pyramid_both(f1, "shifted frame");
  const std::vector<double> xs = {30.2, 50.7, 64.0, 80.3, 97.9, 40.5, 70.1, 3.0};
  const std::vector<double> ys = {30.6, 40.1, 48.5, 60.2, 35.0, 65.7, 20.4, 50.0};
  track_both(p, n, xs, ys, dx, dy, "textured pair");
}

TEST(CosimFt, RandomStimuliBitExact) {
  cv::RNG rng(77);
  const cv::Mat f0 = navion::test::noise_frame(kRows, kCols, 41);
  cv::Mat f1;
  cv::GaussianBlur(navion::test::noise_frame(kRows, kCols, 42), f1, cv::Size(3, 3), 0);
  const Pyr p = pyramid_both(f0, "noise frame");
  const Pyr n = pyramid_both(f1, "other noise frame");
  std::vector<double> xs(kN), ys(kN);
  for (int i = 0; i < kN; ++i) {
    xs[i] = rng.uniform(-4.0, kCols + 4.0);
    ys[i] = rng.uniform(-4.0, kRows + 4.0);
  }
  track_both(p, n, xs, ys, rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), "random pair");
}
