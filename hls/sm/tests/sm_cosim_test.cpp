// SM in RTL against C simulation, bit-exact (disparity, row offset, status)
// on a 160 x 48 stereo pair: a textured left frame and a right frame that is
// the left one shifted by a known subpixel disparity, plus features at the
// borders and on a flat patch. Cycles per call reported.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "navion/fc/fc_compress.h"
#include "navion/sm/sm_tops.h"
#include "navion/test/test_images.h"
#include "sm_match_small_rtl.h"

namespace {

using navion::kernels::fc::word;
using navion::tops::sm_coord;
using navion::tops::sm_disp;
constexpr int kRows = navion::tops::kSmSmallRows;
constexpr int kCols = navion::tops::kSmSmallCols;
constexpr int kN = navion::tops::kSmSmallFeatures;

void check(const cv::Mat& l, const cv::Mat& r, const std::vector<double>& xs,
           const std::vector<double>& ys, const char* what) {
  std::vector<word> lw(kRows * kCols / 16), rw(kRows * kCols / 16);
  navion::kernels::compress_frame<kRows, kCols>(l.ptr<std::uint8_t>(), lw.data());
  navion::kernels::compress_frame<kRows, kCols>(r.ptr<std::uint8_t>(), rw.data());
  std::vector<sm_coord> x(kN), y(kN);
  for (int i = 0; i < kN; ++i) {
    x[i] = sm_coord(xs[i]);
    y[i] = sm_coord(ys[i]);
  }
  // Golden SmParams defaults with the EuRoC rectified focal length and baseline.
  const auto prm = navion::kernels::sm::params_from(900, 2, 0.1, 15, true, 435.2047, 0.1101, 255);
  std::vector<sm_disp> da(kN), db(kN);
  std::vector<std::uint8_t> ra(kN), rb(kN), sa(kN), sb(kN, 255);
  navion_sm_small_top(lw.data(), rw.data(), x.data(), y.data(), da.data(), ra.data(), sa.data(), kN,
                      prm.max_ssd, prm.min_contrast, prm.min_disp, prm.max_disp, prm.subpixel);
  rtl::navion_sm_small_top(lw.data(), rw.data(), x.data(), y.data(), db.data(), rb.data(),
                           sb.data(), kN, prm.max_ssd, prm.min_contrast, prm.min_disp, prm.max_disp,
                           prm.subpixel);
  for (int i = 0; i < kN; ++i) {
    EXPECT_EQ(da[i].to_double(), db[i].to_double()) << what << ": feature " << i << " disparity";
    EXPECT_EQ(ra[i], rb[i]) << what << ": feature " << i << " row";
    EXPECT_EQ(sa[i], sb[i]) << what << ": feature " << i << " status";
    std::printf("%s: feature %d status %d disparity %.4f\n", what, i, sa[i], da[i].to_double());
  }
  std::printf("[ measured ] %s: %llu cycles for %d features\n", what,
              static_cast<unsigned long long>(rtl::navion_sm_small_top_cycles()), kN);
}

}  // namespace

TEST(CosimSm, ShiftedPairBitExact) {
  const cv::Mat l = navion::test::textured_frame(kRows, kCols, 61);
  cv::Mat r;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -23.4, 0, 1, 0);
  cv::warpAffine(l, r, shift, l.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  check(l, r, {100.2, 130.0, 60.7, 10.0}, {24.0, 20.4, 30.0, 24.0}, "shifted pair");
}

TEST(CosimSm, RandomPairBitExact) {
  const cv::Mat l = navion::test::noise_frame(kRows, kCols, 62);
  cv::Mat r = navion::test::noise_frame(kRows, kCols, 63);
  cv::Mat flat(kRows, kCols, CV_8U, cv::Scalar(40));
  l(cv::Rect(0, 0, 60, kRows)).copyTo(r(cv::Rect(20, 0, 60, kRows)));
  flat(cv::Rect(100, 0, 60, kRows)).copyTo(l(cv::Rect(100, 0, 60, kRows)));
  check(l, r, {55.0, 130.0, 90.3, 158.0}, {24.0, 24.0, 3.0, 30.0}, "random pair");
}
