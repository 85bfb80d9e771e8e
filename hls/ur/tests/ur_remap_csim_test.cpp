// UR in C simulation against golden's remap (golden/vfe rectify.cpp:
// StereoRectifier tables, remap_bilinear) on rendered navion_synth frames
// with the EuRoC lens model. Golden is given the decompressed frame the
// kernel reads, so the comparison measures the remap grid and the
// fixed-point sampling. Tolerances: the grid's interpolated map within
// 0.05 px of golden's exact map everywhere; output pixels: mean absolute
// error below 0.25 grey levels, at most 0.1 % of pixels off by more than
// 2, maximum 8 (where a 1/64 px position step crosses a sharp edge).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "navion/fc/fc_tops.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/ur/ur_tops.h"
#include "navion/ur/ur_grid.h"
#include "navion/test/vfe_frames.h"

namespace gv = navion::golden::vfe;
using navion::kernels::fc::word;

namespace {

constexpr int kRows = navion::tops::kUrRows;
constexpr int kCols = navion::tops::kUrCols;
// MatchesGoldenRemapOnDimDifficultPair: mean |kernel - golden remap of the
// uncompressed frame| in grey levels (measured value in the test's output,
// the bound above it).
constexpr double kDimRawMeanError = 5.5;

// Returns the mean absolute difference of the kernel's output from golden's
// remap of the uncompressed raw frame (the coding's cost).
double compare(const cv::Mat& raw, const navion::golden::PinholeRadtan& cam,
               const gv::RemapTable& table, const Eigen::Matrix3d& R, const Eigen::Matrix3d& K,
               const char* what) {
  const navion::test::UrGrid grid = navion::test::ur_grid(cam, R, K, navion::tops::kUrGrid);
  EXPECT_EQ(static_cast<int>(grid.x.size()), navion::tops::kUrNodes);
  if (static_cast<int>(grid.x.size()) != navion::tops::kUrNodes) return 0;
  // The grid's bilinear map against golden's full table.
  double map_err = 0;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      const int i = r / 8, j = c / 8;
      const double fy = (r % 8) / 8.0, fx = (c % 8) / 8.0;
      const auto node = [&](const std::vector<navion::kernels::ur::node>& m, int a, int b) {
        return m[static_cast<std::size_t>(a) * grid.cols + b].to_double() / 256.0;
      };
      const auto interp = [&](const std::vector<navion::kernels::ur::node>& m) {
        return (1 - fy) * ((1 - fx) * node(m, i, j) + fx * node(m, i, j + 1)) +
               fy * ((1 - fx) * node(m, i + 1, j) + fx * node(m, i + 1, j + 1));
      };
      map_err = std::max({map_err, std::abs(interp(grid.x) - table.map_x(r, c)),
                          std::abs(interp(grid.y) - table.map_y(r, c))});
    }
  std::vector<word> words(navion::tops::kFrameBlocks);
  navion_frame_compress_top(raw.ptr<std::uint8_t>(), words.data());
  cv::Mat dec(kRows, kCols, CV_8U);
  navion_frame_decompress_top(words.data(), dec.ptr<std::uint8_t>());
  cv::Mat gold;
  gv::remap_bilinear(dec, table, gold);
  cv::Mat out(kRows, kCols, CV_8U);
  navion_ur_top(words.data(), grid.x.data(), grid.y.data(), out.ptr<std::uint8_t>());
  double sum = 0;
  int worst = 0, over2 = 0;
  for (int i = 0; i < kRows * kCols; ++i) {
    const int d = std::abs(int(out.data[i]) - int(gold.data[i]));
    sum += d;
    worst = std::max(worst, d);
    over2 += d > 2;
  }
  const double mean = sum / (kRows * kCols);
  const double frac2 = static_cast<double>(over2) / (kRows * kCols);
  cv::Mat exact;
  gv::remap_bilinear(raw, table, exact);
  double sum_raw = 0;
  for (int i = 0; i < kRows * kCols; ++i)
    sum_raw += std::abs(int(out.data[i]) - int(exact.data[i]));
  const double mean_raw = sum_raw / (kRows * kCols);
  std::printf(
      "[ measured ] %s: grid map max error %.4f px; output vs golden remap: mean |error| %.4f, "
      "max %d, %.4f %% of pixels off by more than 2 grey levels; vs golden remap of the "
      "uncompressed frame: mean |error| %.3f\n",
      what, map_err, mean, worst, 100 * frac2, mean_raw);
  EXPECT_LE(map_err, 0.05) << what << ": remap grid against golden's map, px";
  EXPECT_LT(mean, 0.25) << what << ": mean absolute pixel error";
  EXPECT_LE(frac2, 1e-3) << what << ": fraction of pixels off by more than 2";
  EXPECT_LE(worst, 8) << what << ": maximum pixel error";
  return mean_raw;
}

}  // namespace

TEST(UndistortRectify, MatchesGoldenRemapOnRenderedStereoPair) {
  const auto seq = navion::test::render_sequence("easy", 10, 1);
  const gv::StereoRectifier rect(seq.cam0, seq.cam1, gv::UrParams{});
  const gv::StereoRectification& s = rect.rectification();
  compare(seq.left[0], seq.cam0, rect.left_table(), s.R_rl_c0, s.K_left, "left");
  compare(seq.right[0], seq.cam1, rect.right_table(), s.R_rr_c1, s.K_right, "right");
}

// The hard case of issue 26 (item 5): a dim difficult pair (illumination
// 0.55, blur, noise). On the decompressed frame the kernel's remap is
// golden's within compare()'s tolerances, as on the easy pair; against
// golden's remap of the uncompressed frame the coding costs a few grey
// levels per pixel (docs/kernels/stereo_match.md, "Dark images"), bound
// kDimRawMeanError.
TEST(UndistortRectify, MatchesGoldenRemapOnDimDifficultPair) {
  const auto seq = navion::test::render_sequence("difficult", 40, 1);
  const gv::StereoRectifier rect(seq.cam0, seq.cam1, gv::UrParams{});
  const gv::StereoRectification& s = rect.rectification();
  const double l =
      compare(seq.left[0], seq.cam0, rect.left_table(), s.R_rl_c0, s.K_left, "dim difficult, left");
  const double r = compare(seq.right[0], seq.cam1, rect.right_table(), s.R_rr_c1, s.K_right,
                           "dim difficult, right");
  EXPECT_LT(l, kDimRawMeanError) << "left: mean |error| against the uncompressed frame's remap";
  EXPECT_LT(r, kDimRawMeanError) << "right: mean |error| against the uncompressed frame's remap";
}

TEST(UndistortRectify, IdentityGridCopiesTheFrame) {
  // Nodes at their own pixel positions: the decompressed frame comes back.
  const cv::Mat raw = navion::test::render_sequence("medium", 5, 1).left[0];
  std::vector<navion::kernels::ur::node> x, y;
  for (int i = 0; i <= kRows / 8; ++i)
    for (int j = 0; j <= kCols / 8; ++j) {
      x.push_back(navion::kernels::ur::to_node(j * 8.0));
      y.push_back(navion::kernels::ur::to_node(i * 8.0));
    }
  std::vector<word> words(navion::tops::kFrameBlocks);
  navion_frame_compress_top(raw.ptr<std::uint8_t>(), words.data());
  cv::Mat dec(kRows, kCols, CV_8U), out(kRows, kCols, CV_8U);
  navion_frame_decompress_top(words.data(), dec.ptr<std::uint8_t>());
  navion_ur_top(words.data(), x.data(), y.data(), out.ptr<std::uint8_t>());
  // Positions past the last row / column (nodes at 752, 480) are outside.
  int diff = 0;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c)
      diff += out.at<std::uint8_t>(r, c) != dec.at<std::uint8_t>(r, c);
  EXPECT_EQ(diff, 0) << "pixels that differ from the decompressed frame";
}
