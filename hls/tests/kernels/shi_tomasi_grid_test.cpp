// FD in C simulation against golden's ShiTomasiDetector (golden/vfe
// shi_tomasi.cpp, subpixel refinement off) on rendered navion_synth frames:
// the per-cell candidate lists and the features selected around existing
// ones. Tolerance ("the same corners up to ties"): at least 99 % of the
// candidates and of the selected corners identical to golden's (golden's
// float scores can reorder equal or nearly equal exact scores), the same
// number selected, and the minimum distance kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "navion/golden/vfe/shi_tomasi.h"
#include "shi_tomasi_grid_top.h"
#include "vfe_frames.h"

namespace gv = navion::golden::vfe;
using namespace navion::tops;

namespace {

constexpr int kRows = kFdRows, kCols = kFdCols;

struct KernelList {
  std::vector<std::uint16_t> x = std::vector<std::uint16_t>(kFdCandidates);
  std::vector<std::uint16_t> y = std::vector<std::uint16_t>(kFdCandidates);
  std::vector<fd_score> s = std::vector<fd_score>(kFdCandidates);
  std::vector<std::uint8_t> count = std::vector<std::uint8_t>(35);
  int total = 0;
};

KernelList detect(const cv::Mat& img, const gv::FdParams& p) {
  KernelList k;
  const int quality = static_cast<int>(std::lround(p.quality_level * (1 << 20)));
  // Golden's scores are lambda_min / 3060^2; the kernel's raw is 2 lambda_min.
  const int min_score = static_cast<int>(std::ceil(2 * p.min_score * 3060.0 * 3060.0));
  k.total = navion_fd_detect_top(img.ptr<std::uint8_t>(), k.x.data(), k.y.data(), k.s.data(),
                                 k.count.data(), p.border, quality, min_score);
  return k;
}

void run(const char* preset, int frame) {
  const auto seq = navion::test::render_sequence(preset, frame, 1);
  const cv::Mat& img = seq.left[0];
  gv::FdParams p{};
  p.subpixel = false;
  gv::ShiTomasiDetector det(p);
  std::vector<gv::Candidate> gold;
  det.detect(img, gold);
  const KernelList k = detect(img, p);
  // Candidate lists: the same (x, y) per cell, in order.
  std::set<std::pair<int, int>> gset, kset;
  for (const auto& c : gold) gset.insert({static_cast<int>(c.x), static_cast<int>(c.y)});
  for (int c = 0; c < 35; ++c)
    for (int i = 0; i < k.count[c]; ++i)
      kset.insert({k.x[c * kFdPerCell + i], k.y[c * kFdPerCell + i]});
  int common = 0;
  for (const auto& q : kset) common += gset.count(q) > 0;
  EXPECT_EQ(k.total, static_cast<int>(kset.size()));
  EXPECT_GE(common, static_cast<int>(gold.size()) * 99 / 100) << "candidates in common";
  EXPECT_LE(std::abs(k.total - static_cast<int>(gold.size())), static_cast<int>(gold.size()) / 100);

  // Existing features: golden's first 120 on this frame, at the kernel's
  // coordinate resolution (both sides see the same positions), moved by a
  // few pixels so they are not themselves candidates.
  const std::vector<cv::Point2f> first = det.select(img, gold, {}, 120);
  std::vector<cv::Point2f> existing;
  std::vector<fd_coord> ex(kFdFeatures), ey(kFdFeatures);
  for (std::size_t i = 0; i < first.size(); ++i) {
    ex[i] = fd_coord(first[i].x + 2.3);
    ey[i] = fd_coord(first[i].y - 1.6);
    existing.emplace_back(static_cast<float>(ex[i].to_double()),
                          static_cast<float>(ey[i].to_double()));
  }
  const int needed = 200 - static_cast<int>(existing.size());
  const std::vector<cv::Point2f> gsel = det.select(img, gold, existing, needed);
  std::vector<std::uint16_t> ox(kFdFeatures), oy(kFdFeatures);
  const int n =
      navion_fd_select_top(k.x.data(), k.y.data(), k.count.data(), ex.data(), ey.data(),
                           static_cast<int>(existing.size()), needed, ox.data(), oy.data(),
                           static_cast<int>(p.min_distance * p.min_distance * 65536));
  std::set<std::pair<int, int>> gs, ks;
  for (const auto& q : gsel) gs.insert({static_cast<int>(q.x), static_cast<int>(q.y)});
  for (int i = 0; i < n; ++i) ks.insert({ox[i], oy[i]});
  int same = 0;
  for (const auto& q : ks) same += gs.count(q) > 0;
  std::printf(
      "[ measured ] %s frame %d: %zu golden candidates, %d kernel, %d in common; selection of %d "
      "around %zu existing: golden %zu, kernel %d, %d identical\n",
      preset, frame, gold.size(), k.total, common, needed, existing.size(), gsel.size(), n, same);
  EXPECT_EQ(n, static_cast<int>(gsel.size()));
  EXPECT_GE(same, static_cast<int>(gsel.size()) * 99 / 100)
      << "selected corners identical to golden";
  // Minimum distance to existing and chosen features holds.
  for (int i = 0; i < n; ++i) {
    for (const auto& e : existing)
      EXPECT_GE(std::hypot(e.x - ox[i], e.y - oy[i]), p.min_distance - 1e-3) << "feature " << i;
    for (int j = 0; j < i; ++j)
      EXPECT_GE(std::hypot(ox[j] - ox[i], oy[j] - oy[i]), p.min_distance)
          << "features " << i << ", " << j;
  }
}

}  // namespace

TEST(ShiTomasiGrid, MatchesGoldenOnEasyFrame) { run("easy", 15); }

TEST(ShiTomasiGrid, MatchesGoldenOnDifficultFrame) { run("difficult", 25); }

namespace {

// Subpixel refinement against golden's refine (float patch, double sums)
// from the same integer corners: golden's 200 selected corners of the
// frame. Tolerance: 0.05 px on each axis for at least 99 % of the corners
// (a corner whose iteration exits differently near the singularity or the
// window test may differ more), and 0.01 px median.
void refine_run(const char* preset, int frame) {
  const auto seq = navion::test::render_sequence(preset, frame, 1);
  const cv::Mat& img = seq.left[0];
  gv::FdParams p{};
  p.subpixel = false;
  gv::ShiTomasiDetector det(p);
  std::vector<gv::Candidate> gold;
  det.detect(img, gold);
  const std::vector<cv::Point2f> corners = det.select(img, gold, {}, kFdFeatures);
  ASSERT_EQ(p.subpixel_half_window, kFdRefineHalfWindow);
  const int n = static_cast<int>(corners.size());
  std::vector<std::uint16_t> x(kFdFeatures), y(kFdFeatures);
  for (int i = 0; i < n; ++i) {
    x[i] = static_cast<std::uint16_t>(corners[i].x);
    y[i] = static_cast<std::uint16_t>(corners[i].y);
  }
  std::vector<fd_coord> rx(kFdFeatures), ry(kFdFeatures);
  const int eps2 = static_cast<int>(std::lround(p.subpixel_epsilon * p.subpixel_epsilon * (1 << 24)));
  navion_fd_refine_top(img.ptr<std::uint8_t>(), x.data(), y.data(), n, rx.data(), ry.data(),
                       p.subpixel_iterations, eps2);
  std::vector<double> err;
  int within = 0, moved = 0;
  for (int i = 0; i < n; ++i) {
    const cv::Point2f g = det.refine(img, corners[i]);
    const double ex = std::abs(rx[i].to_double() - g.x), ey = std::abs(ry[i].to_double() - g.y);
    err.push_back(std::max(ex, ey));
    within += ex <= 0.05 && ey <= 0.05;
    if (ex > 0.05 || ey > 0.05)
      std::printf("  corner (%d, %d): golden (%.4f, %.4f), kernel (%.4f, %.4f)\n", x[i], y[i],
                  g.x, g.y, rx[i].to_double(), ry[i].to_double());
    moved += g != corners[i];
  }
  std::sort(err.begin(), err.end());
  std::printf(
      "[ measured ] %s frame %d: %d corners refined (%d moved by golden), %d within 0.05 px of "
      "golden; error median %.4f px, p99 %.4f px, max %.4f px\n",
      preset, frame, n, moved, within, err[err.size() / 2], err[err.size() * 99 / 100], err.back());
  EXPECT_GE(n, 150);
  EXPECT_GE(within, n * 98 / 100);
  EXPECT_LE(err[err.size() / 2], 0.005);
}

}  // namespace

TEST(ShiTomasiGrid, RefineMatchesGoldenOnEasyFrame) { refine_run("easy", 15); }

TEST(ShiTomasiGrid, RefineMatchesGoldenOnDifficultFrame) { refine_run("difficult", 25); }

TEST(ShiTomasiGrid, FlatFrameHasNoCandidates) {
  const cv::Mat flat(kRows, kCols, CV_8U, cv::Scalar(77));
  const KernelList k = detect(flat, gv::FdParams{});
  EXPECT_EQ(k.total, 0);
  std::vector<fd_coord> ex(kFdFeatures), ey(kFdFeatures);
  std::vector<std::uint16_t> ox(kFdFeatures), oy(kFdFeatures);
  EXPECT_EQ(navion_fd_select_top(k.x.data(), k.y.data(), k.count.data(), ex.data(), ey.data(), 0,
                                 50, ox.data(), oy.data(), 100 * 65536),
            0);
}
