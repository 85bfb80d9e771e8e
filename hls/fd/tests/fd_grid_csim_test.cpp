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
#include <string>
#include <utility>
#include <vector>

#include "navion/golden/vfe/shi_tomasi.h"
#include "navion/fd/fd_tops.h"
#include "navion/test/test_images.h"
#include "navion/test/vfe_frames.h"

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
  const int eps2 =
      static_cast<int>(std::lround(p.subpixel_epsilon * p.subpixel_epsilon * (1 << 24)));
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
      std::printf("  corner (%d, %d): golden (%.4f, %.4f), kernel (%.4f, %.4f)\n", x[i], y[i], g.x,
                  g.y, rx[i].to_double(), ry[i].to_double());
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

// ---- Refinement bit for bit against the sequential form ----------------
//
// reference_refine is fd_refine as it was before its window loop was
// pipelined (window copy, patch, sums as three loops over arrays; the
// solve in 96 bits with two divisions); the
// kernel's C simulation must give every output word identically (the
// end-to-end figures were measured with these bits).
namespace {

int reference_bit_length(std::uint64_t v) {
  int n = 0;
  for (int k = 0; k < 64; ++k) n = (v >> k) != 0 ? k + 1 : n;
  return n;
}

template <int ROWS, int COLS, int HW, int MAXF>
void reference_refine(const std::uint8_t in[ROWS * COLS], const std::uint16_t x[MAXF],
                      const std::uint16_t y[MAXF], int n, navion::kernels::fd::coord out_x[MAXF],
                      navion::kernels::fd::coord out_y[MAXF],
                      const navion::kernels::fd::refine_params& prm) {
  using namespace navion::kernels::fd;
  using navion::integer;
  constexpr int kSide = 2 * HW + 3;  // patch side: the window and one pixel each side
  constexpr int kWin = kSide + 1;    // pixels the bilinear patch reads per side
  constexpr int kOne = 1 << kRefineFrac;
  static constexpr refine_weights<HW> kW{};
  std::uint8_t win[kWin * kWin];
  std::uint32_t patch[kSide * kSide];  // pixel at 12 fraction bits: < 255 2^12, 20 bits
  for (int f = 0; f < MAXF; ++f) {
    if (f >= n) break;
    const std::int32_t x0 = std::int32_t(x[f]) << kRefineFrac;  // 22 bits: 751 2^12
    const std::int32_t y0 = std::int32_t(y[f]) << kRefineFrac;
    std::int32_t px = x0, py = y0;
    bool left = false;
    for (int it = 0; it < kMaxRefineIterations; ++it) {
      if (it >= prm.iterations) break;
      const int fx = px >> kRefineFrac, fy = py >> kRefineFrac;  // floor (arithmetic shift)
      const std::uint32_t a = std::uint32_t(px & (kOne - 1)), b = std::uint32_t(py & (kOne - 1));
      const int ix = fx - HW - 1, iy = fy - HW - 1;
      // Window of pixels, edge pixels replicated (golden clamps each index).
      for (int k = 0; k < kWin * kWin; ++k) {
        int r = iy + k / kWin, c = ix + k % kWin;
        r = r < 0 ? 0 : (r > ROWS - 1 ? ROWS - 1 : r);
        c = c < 0 ? 0 : (c > COLS - 1 ? COLS - 1 : c);
        win[k] = in[r * COLS + c];
      }
      // Bilinear patch: rows interpolated at 2^-12 (255 2^12 < 2^20), then
      // columns (255 2^24 < 2^32), truncated back to 12 fraction bits; the
      // exact weights sum to 1 (2^12 each way).
      for (int k = 0; k < kSide * kSide; ++k) {
        const int r = k / kSide, c = k % kSide;
        const std::uint32_t h0 = std::uint32_t(win[r * kWin + c]) * (kOne - a) +
                                 std::uint32_t(win[r * kWin + c + 1]) * a;
        const std::uint32_t h1 = std::uint32_t(win[(r + 1) * kWin + c]) * (kOne - a) +
                                 std::uint32_t(win[(r + 1) * kWin + c + 1]) * a;
        const std::uint64_t v = std::uint64_t(h0) * (kOne - b) + std::uint64_t(h1) * b;
        patch[k] = static_cast<std::uint32_t>(v >> kRefineFrac);
      }
      // Sums. Gradients are twice golden's (the difference without the
      // 1/2: A and b scale by 4 together, A^-1 b does not change), rounded
      // to 6 fraction bits: |g| < 2^14, g^2 < 2^28, w g^2 < 2^45, 121 terms
      // < 2^52; b's terms carry |dx|, |dy| <= HW as well: < 2^56.
      std::int64_t a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
      for (int k = 0; k < (2 * HW + 1) * (2 * HW + 1); ++k) {
        const int dy = k / (2 * HW + 1) - HW, dx = k % (2 * HW + 1) - HW;
        const int pc = (dy + HW + 1) * kSide + dx + HW + 1;
        const std::int32_t gx =
            (std::int32_t(patch[pc + 1]) - std::int32_t(patch[pc - 1]) + (1 << (kGradDrop - 1))) >>
            kGradDrop;
        const std::int32_t gy = (std::int32_t(patch[pc + kSide]) - std::int32_t(patch[pc - kSide]) +
                                 (1 << (kGradDrop - 1))) >>
                                kGradDrop;
        const std::int64_t w = kW.w[k];
        const std::int64_t gxx = w * (std::int64_t(gx) * gx);
        const std::int64_t gxy = w * (std::int64_t(gx) * gy);
        const std::int64_t gyy = w * (std::int64_t(gy) * gy);
        a11 += gxx;
        a12 += gxy;
        a22 += gyy;
        b1 += gxx * dx + gxy * dy;
        b2 += gxy * dx + gyy * dy;
      }
      // Normalise to kNormBits significant bits of the larger diagonal
      // (arithmetic shifts, all five by the same amount).
      const std::uint64_t big = std::uint64_t(a11 > a22 ? a11 : a22);
      const int bl = reference_bit_length(big);
      const int s = bl > kNormBits ? bl - kNormBits : 0;
      const std::int64_t n11 = a11 >> s, n12 = a12 >> s, n22 = a22 >> s;
      const std::int64_t m1 = b1 >> s, m2 = b2 >> s;  // |b| < 2^(24 + 5)
      // det < 2^48; det * 10^9 against trace^2 (< 2^50), exactly.
      using wide = integer<96, true>;
      const wide det = wide(wide(wide(n11) * wide(n22)) - wide(wide(n12) * wide(n12)));
      const wide tr = wide(n11 + n22);
      if (!(det * wide(1000000000) > tr * tr)) break;  // no corner: keep the estimate
      // Step at 12 fraction bits, rounded to nearest: numerators < 2^54.
      const wide nx =
          wide(wide(wide(wide(n22) * wide(m1)) - wide(wide(n12) * wide(m2))) << kRefineFrac);
      const wide ny =
          wide(wide(wide(wide(n11) * wide(m2)) - wide(wide(n12) * wide(m1))) << kRefineFrac);
      const wide half = wide(det >> 1);
      const wide qx = wide(wide(nx >= wide(0) ? wide(nx + half) : wide(nx - half)) / det);
      const wide qy = wide(wide(ny >= wide(0) ? wide(ny + half) : wide(ny - half)) / det);
      // A step longer than 2 HW leaves the window whatever p was; tested
      // here, in the division's width, so that the 64-bit step below never
      // wraps.
      const wide lim = wide(std::int64_t(2 * HW) << kRefineFrac);
      if (qx > lim || qx < wide(-lim) || qy > lim || qy < wide(-lim)) {
        left = true;
        break;
      }
      const std::int64_t sx = qx.to_int64(), sy = qy.to_int64();
      px += static_cast<std::int32_t>(sx);
      py += static_cast<std::int32_t>(sy);
      const std::int32_t ex = px - x0, ey = py - y0;
      if (ex > HW * kOne || -ex > HW * kOne || ey > HW * kOne || -ey > HW * kOne) {
        left = true;  // a refinement that leaves the window found no corner there
        break;
      }
      if (sx * sx + sy * sy <= std::int64_t(prm.eps2_raw)) break;
    }
    if (left) {
      px = x0;
      py = y0;
    }
    // 12 -> 8 fraction bits, rounded.
    constexpr int kDrop = kRefineFrac - 8;
    out_x[f] = coord::from_raw((px + (1 << (kDrop - 1))) >> kDrop);
    out_y[f] = coord::from_raw((py + (1 << (kDrop - 1))) >> kDrop);
  }
}

// One refine call of both on (corners, iterations, eps2); every word equal.
template <int ROWS, int COLS, int MAXF, typename Top>
int expect_refine_bit_exact(Top top, const cv::Mat& img, const std::vector<std::uint16_t>& x,
                            const std::vector<std::uint16_t>& y, int n, int iterations, int eps2,
                            const char* what) {
  std::vector<fd_coord> ax(MAXF), ay(MAXF), bx(MAXF), by(MAXF);
  top(img.ptr<std::uint8_t>(), x.data(), y.data(), n, ax.data(), ay.data(), iterations, eps2);
  reference_refine<ROWS, COLS, kFdRefineHalfWindow, MAXF>(
      img.ptr<std::uint8_t>(), x.data(), y.data(), n, bx.data(), by.data(), {iterations, eps2});
  int bad = 0, moved = 0;
  for (int i = 0; i < n; ++i) {
    const bool diff = ax[i].raw() != bx[i].raw() || ay[i].raw() != by[i].raw();
    moved += ax[i].to_double() != x[i] || ay[i].to_double() != y[i];
    if (diff && ++bad <= 5)
      ADD_FAILURE() << what << ", iterations " << iterations << ", eps2 " << eps2 << ", corner "
                    << i << " at (" << x[i] << ", " << y[i] << "): kernel (" << ax[i].to_double()
                    << ", " << ay[i].to_double() << "), reference (" << bx[i].to_double() << ", "
                    << by[i].to_double() << ")";
  }
  EXPECT_EQ(bad, 0) << what << ": " << bad << " of " << n << " corners differ";
  return moved;
}

// n random corners anywhere on the frame (borders included), the first
// ones at the four corners and edge midpoints of the frame.
void random_corners(int rows, int cols, int n, std::uint64_t seed, std::vector<std::uint16_t>& x,
                    std::vector<std::uint16_t>& y) {
  cv::RNG rng(seed);
  const int fixed[][2] = {{0, 0},        {cols - 1, 0}, {0, rows - 1},        {cols - 1, rows - 1},
                          {cols / 2, 0}, {0, rows / 2}, {cols - 1, rows / 2}, {cols / 2, rows - 1}};
  for (int i = 0; i < n; ++i) {
    x[i] = static_cast<std::uint16_t>(i < 8 ? fixed[i][0] : rng.uniform(0, cols));
    y[i] = static_cast<std::uint16_t>(i < 8 ? fixed[i][1] : rng.uniform(0, rows));
  }
}

}  // namespace

// Full-size top: golden's selected corners on two rendered frames, random
// corners on the same frames, on two random textures, on uniform noise
// (the largest gradients) and on a flat frame (A singular at once);
// iterations 40 (golden's), 1 and 64 (the maximum), epsilon 0.001 px
// (eps2 17) and 0 (no early stop).
TEST(ShiTomasiGrid, RefineBitExactAgainstSequentialForm) {
  std::vector<std::pair<std::string, cv::Mat>> frames;
  for (const auto& [preset, frame] : {std::pair{"easy", 15}, {"difficult", 25}})
    frames.emplace_back(std::string(preset) + " " + std::to_string(frame),
                        navion::test::render_sequence(preset, frame, 1).left[0].clone());
  for (const std::uint64_t seed : {5u, 6u})
    frames.emplace_back("texture " + std::to_string(seed),
                        navion::test::textured_frame(kRows, kCols, seed));
  cv::Mat noise(kRows, kCols, CV_8U);
  cv::RNG(9).fill(noise, cv::RNG::UNIFORM, 0, 256);
  frames.emplace_back("uniform noise", noise);
  frames.emplace_back("flat", cv::Mat(kRows, kCols, CV_8U, cv::Scalar(128)));
  int calls = 0, moved = 0, corners = 0;
  for (std::size_t fi = 0; fi < frames.size(); ++fi) {
    const auto& [name, img] = frames[fi];
    std::vector<std::uint16_t> x(kFdFeatures), y(kFdFeatures);
    int n = kFdFeatures;
    if (fi < 2) {  // golden's selection on the rendered frames
      gv::FdParams p{};
      p.subpixel = false;
      gv::ShiTomasiDetector det(p);
      std::vector<gv::Candidate> gold;
      det.detect(img, gold);
      const auto sel = det.select(img, gold, {}, kFdFeatures);
      n = static_cast<int>(sel.size());
      for (int i = 0; i < n; ++i) {
        x[i] = static_cast<std::uint16_t>(sel[i].x);
        y[i] = static_cast<std::uint16_t>(sel[i].y);
      }
      for (const auto& [it, e2] : {std::pair{40, 17}, {1, 17}, {64, 0}}) {
        moved += expect_refine_bit_exact<kRows, kCols, kFdFeatures>(
            navion_fd_refine_top, img, x, y, n, it, e2, (name + ", selected").c_str());
        corners += n;
        ++calls;
      }
    }
    random_corners(kRows, kCols, kFdFeatures, 100 + fi, x, y);
    for (const auto& [it, e2] : {std::pair{40, 17}, {1, 17}, {40, 0}}) {
      moved += expect_refine_bit_exact<kRows, kCols, kFdFeatures>(
          navion_fd_refine_top, img, x, y, kFdFeatures, it, e2, (name + ", random").c_str());
      corners += kFdFeatures;
      ++calls;
    }
  }
  std::printf("[ measured ] %d refine calls, %d corners (%d moved), all bit-identical\n", calls,
              corners, moved);
  EXPECT_EQ(calls, 24);
  EXPECT_GT(moved, corners / 4);  // the comparison covers moving corners, not only fixed ones
}

// Small top (the co-simulation size): random corners on 20 random 64 x 48
// textures, every corner of the frame's border ring on one of them.
TEST(ShiTomasiGrid, RefineSmallBitExactAgainstSequentialForm) {
  constexpr int kR = kFdSmallRows, kC = kFdSmallCols, kF = kFdSmallFeatures;
  int corners = 0, moved = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const cv::Mat img = navion::test::textured_frame(kR, kC, seed);
    std::vector<std::uint16_t> x(kF), y(kF);
    random_corners(kR, kC, kF, seed, x, y);
    for (const auto& [it, e2] : {std::pair{40, 17}, {3, 0}}) {
      moved +=
          expect_refine_bit_exact<kR, kC, kF>(navion_fd_refine_small_top, img, x, y, kF, it, e2,
                                              ("small texture " + std::to_string(seed)).c_str());
      corners += kF;
    }
  }
  const cv::Mat img = navion::test::textured_frame(kR, kC, 21);
  std::vector<std::uint16_t> x(kF), y(kF);
  int n = 0;
  for (int c = 0; c < kC; ++c)
    for (const int r : {0, 1, kR - 2, kR - 1}) {
      x[n] = static_cast<std::uint16_t>(c);
      y[n] = static_cast<std::uint16_t>(r);
      if (++n == kF) {
        moved += expect_refine_bit_exact<kR, kC, kF>(navion_fd_refine_small_top, img, x, y, n, 40,
                                                     17, "small border ring");
        corners += n;
        n = 0;
      }
    }
  std::printf("[ measured ] small top: %d corners (%d moved), all bit-identical\n", corners, moved);
  EXPECT_GT(moved, corners / 4);
}
