// FD: scores against cv::cornerMinEigenVal, candidates against local maxima
// of OpenCV's score map, grid balance and distances, subpixel refinement
// against the true corner and cv::cornerSubPix, textureless frames.
#include "navion/golden/vfe/shi_tomasi.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <map>
#include <set>

#include "synthetic.h"

using namespace navion::golden::vfe;
namespace st = navion::golden::vfe::testing;

namespace {

constexpr int kW = 752, kH = 480;

cv::Mat textured(std::uint64_t seed) {
  return st::render(st::make_texture(kW, kH, seed), cv::Matx33d::eye(), kW, kH);
}

// Checkerboard of 4 quadrants meeting at (cx, cy), area-sampled 16x16 per
// pixel so that the corner sits at a known subpixel position, then blurred
// (sigma 1 px, a lens-like edge; the blur is symmetric so it keeps the corner).
cv::Mat corner_image(double cx, double cy) {
  cv::Mat1f img(120, 160);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      int on = 0;
      for (int sy = 0; sy < 16; ++sy)
        for (int sx = 0; sx < 16; ++sx) {
          const double u = x - 0.5 + (sx + 0.5) / 16.0, v = y - 0.5 + (sy + 0.5) / 16.0;
          on += ((u < cx) != (v < cy));
        }
      img(y, x) = static_cast<float>(40.0 + 170.0 * on / 256.0);
    }
  cv::GaussianBlur(img, img, cv::Size(9, 9), 1.0, 1.0, cv::BORDER_REFLECT);
  cv::Mat out;
  img.convertTo(out, CV_8U);
  return out;
}

}  // namespace

TEST(ShiTomasi, ScoresMatchCornerMinEigenVal) {
  const cv::Mat img = textured(21);
  for (int block : {2, 3, 5}) {
    FdParams p;
    p.block_size = block;
    ShiTomasiDetector fd(p);
    cv::Mat1f ours;
    fd.score(img, ours);
    cv::Mat ref;
    cv::cornerMinEigenVal(img, ref, block, 3, cv::BORDER_REFLECT_101);
    double max_ref = 0;
    cv::minMaxLoc(ref, nullptr, &max_ref);
    const double err = cv::norm(ours, ref, cv::NORM_INF);
    // Same formula in float; differences are float rounding only.
    EXPECT_LT(err, 1e-5 * max_ref)
        << "block " << block << ": max |ours - cornerMinEigenVal| = " << err << " (best score "
        << max_ref << ")";
  }
}

TEST(ShiTomasi, CandidatesAreTheBestLocalMaximaPerCell) {
  const cv::Mat img = textured(22);
  const FdParams p;
  ShiTomasiDetector fd(p);
  std::vector<Candidate> cands;
  ASSERT_EQ(fd.detect(img, cands), DetectStatus::kOk);
  const int cells = p.grid_cols * p.grid_rows, per_cell = p.max_candidates / cells;
  EXPECT_LE(static_cast<int>(cands.size()), p.max_candidates);
  EXPECT_GT(static_cast<int>(cands.size()), p.max_candidates * 9 / 10)
      << "a textured frame fills the list";

  // Independent reference: OpenCV's score map, 3x3 maxima by dilation, the
  // best per_cell of each cell inside the border.
  cv::Mat ref, dil;
  cv::cornerMinEigenVal(img, ref, p.block_size, 3, cv::BORDER_REFLECT_101);
  cv::dilate(ref, dil, cv::Mat());
  double best = 0;
  cv::minMaxLoc(ref(cv::Rect(p.border, p.border, kW - 2 * p.border, kH - 2 * p.border)), nullptr,
                &best);
  std::map<int, std::vector<std::pair<float, int>>> per;
  for (int y = p.border; y < kH - p.border; ++y)
    for (int x = p.border; x < kW - p.border; ++x) {
      const float v = ref.at<float>(y, x);
      if (v >= p.quality_level * best && v == dil.at<float>(y, x))
        per[fd.cell_of(static_cast<float>(x), static_cast<float>(y), kW, kH)].push_back(
            {v, y * kW + x});
    }
  std::set<int> expect;
  for (auto& [cell, v] : per) {
    std::sort(v.begin(), v.end(), std::greater<>());
    for (int i = 0; i < std::min<int>(per_cell, static_cast<int>(v.size())); ++i)
      expect.insert(v[i].second);
  }
  std::map<int, int> count;
  int common = 0;
  for (const auto& c : cands) {
    ++count[c.cell];
    common += expect.count(static_cast<int>(c.y) * kW + static_cast<int>(c.x));
  }
  for (const auto& [cell, n] : count) EXPECT_LE(n, per_cell) << "cell " << cell;
  // Ties between equal neighbouring scores may fall either way.
  EXPECT_GE(common, static_cast<int>(expect.size()) * 99 / 100)
      << common << " of " << expect.size() << " reference candidates found (" << cands.size()
      << " candidates)";
}

TEST(ShiTomasi, SelectionIsEvenAndKeepsDistance) {
  const cv::Mat img = textured(23);
  FdParams p;
  p.subpixel = false;
  ShiTomasiDetector fd(p);
  std::vector<Candidate> cands;
  ASSERT_EQ(fd.detect(img, cands), DetectStatus::kOk);
  // Existing features crowd the top-left cell.
  std::vector<cv::Point2f> existing;
  for (int i = 0; i < 30; ++i) {
    const int col = i % 6, row = i / 6;  // six per row
    existing.emplace_back(20.f + 3.f * static_cast<float>(col),
                          20.f + 12.f * static_cast<float>(row));
  }
  const auto chosen = fd.select(img, cands, existing, 170);
  ASSERT_EQ(chosen.size(), 170u);
  std::vector<cv::Point2f> all = existing;
  all.insert(all.end(), chosen.begin(), chosen.end());
  for (std::size_t i = 0; i < chosen.size(); ++i)
    for (std::size_t j = 0; j < all.size(); ++j) {
      if (j == existing.size() + i) continue;
      ASSERT_GE(cv::norm(chosen[i] - all[j]), p.min_distance - 1e-4)
          << "features " << i << " and " << j;
    }
  const int cells = p.grid_cols * p.grid_rows;
  std::vector<int> count(static_cast<std::size_t>(cells), 0);
  for (const auto& q : all) ++count[static_cast<std::size_t>(fd.cell_of(q.x, q.y, kW, kH))];
  // 200 features over 35 cells: 5 or 6 each, except the crowded cell.
  const int crowded = fd.cell_of(20, 20, kW, kH);
  for (int c = 0; c < cells; ++c) {
    if (c == crowded) {
      EXPECT_EQ(count[static_cast<std::size_t>(c)], 30) << "no new feature in the crowded cell";
    } else {
      EXPECT_GE(count[static_cast<std::size_t>(c)], 5) << "cell " << c;
      EXPECT_LE(count[static_cast<std::size_t>(c)], 6) << "cell " << c;
    }
  }
}

TEST(ShiTomasi, SubpixelRefinementFindsTheTrueCorner) {
  FdParams p;
  ShiTomasiDetector fd(p);
  for (const auto& truth :
       {cv::Point2d(80.3, 60.7), cv::Point2d(71.75, 55.2), cv::Point2d(90.5, 64.5)}) {
    const cv::Mat img = corner_image(truth.x, truth.y);
    const cv::Point2f start(static_cast<float>(std::round(truth.x)),
                            static_cast<float>(std::round(truth.y)));
    const cv::Point2f ours = fd.refine(img, start);
    std::vector<cv::Point2f> ref = {start};
    cv::cornerSubPix(img, ref, cv::Size(p.subpixel_half_window, p.subpixel_half_window),
                     cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                      p.subpixel_iterations, p.subpixel_epsilon));
    // The gradient-orthogonality estimator on bilinear resamples is biased
    // by a few hundredths of a pixel on such a sharp corner (cornerSubPix
    // alike); it must agree with cornerSubPix and beat the integer start.
    const cv::Point2f t(static_cast<float>(truth.x), static_cast<float>(truth.y));
    EXPECT_LT(cv::norm(ours - t), 0.08)
        << "truth " << t << " ours " << ours << " cornerSubPix " << ref[0];
    EXPECT_LT(cv::norm(ours - ref[0]), 0.005)
        << "truth " << t << " ours " << ours << " cornerSubPix " << ref[0];
    EXPECT_LT(cv::norm(ours - t), 0.5 * cv::norm(start - t)) << "truth " << t << " ours " << ours;
  }
}

TEST(ShiTomasi, TexturelessFrameHasNoCandidates) {
  const cv::Mat wall(kH, kW, CV_8U, cv::Scalar(230));
  ShiTomasiDetector fd{FdParams{}};
  std::vector<Candidate> cands;
  EXPECT_EQ(fd.detect(wall, cands), DetectStatus::kNoCandidates);
  EXPECT_TRUE(cands.empty());
  EXPECT_TRUE(fd.select(wall, cands, {}, 200).empty());
  // A smooth ramp has gradient but no corner.
  cv::Mat ramp(kH, kW, CV_8U);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) ramp.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(x / 3);
  EXPECT_EQ(fd.detect(ramp, cands), DetectStatus::kNoCandidates)
      << cands.size() << " candidates on a ramp";
}
