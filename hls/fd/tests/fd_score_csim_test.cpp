// Shi-Tomasi score kernel: its square root exhaustively and at random, the
// whole kernel bit-exactly against a plain-integer reference, and against
// cv::cornerMinEigenVal (blockSize 3, ksize 3, BORDER_REFLECT_101).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "navion/fd/fd_score.h"
#include "navion/fd/fd_tops.h"
#include "navion/test/test_images.h"

namespace {

namespace st = navion::kernels::st;
using W8 = st::widths<8>;
constexpr int kRows = navion::tops::kScoreRows;
constexpr int kCols = navion::tops::kScoreCols;
// cornerMinEigenVal's gradient scale for 8-bit input, ksize 3, blockSize 3.
constexpr double kCvScale = 4.0 * 3.0 * 255.0;

// Nearest integer square root by an independent method: floating estimate,
// then exact integer correction.
std::uint64_t round_sqrt_ref(std::uint64_t x) {
  auto q = static_cast<std::uint64_t>(std::sqrt(static_cast<long double>(x)));
  while (q * q > x) --q;
  while ((q + 1) * (q + 1) <= x) ++q;
  // round: q + 1 when x - q^2 > q (sqrt(x) >= q + 1/2 happens only then).
  return (x - q * q > q) ? q + 1 : q;
}

TEST(ShiTomasiSqrt, Exhaustive16Bit) {
  for (std::uint32_t x = 0; x < (1u << 16); ++x) {
    const auto q = st::isqrt_round<16>(navion::integer<16, false>(x)).to_uint64();
    ASSERT_EQ(q, round_sqrt_ref(x)) << "x = " << x;
  }
}

TEST(ShiTomasiSqrt, Random50Bit) {
  std::mt19937_64 rng(21);
  std::vector<std::uint64_t> xs = {0, 1, 2, 3, (1ull << 50) - 1, (1ull << 49), (1ull << 48) - 1};
  for (std::uint64_t q = (1ull << 24) - 3; q < (1ull << 24) + 3; ++q)
    for (std::uint64_t d : {std::uint64_t{0}, std::uint64_t{1}, q - 1, q, q + 1, 2 * q})
      xs.push_back(q * q + d);
  for (int n = 0; n < 200000; ++n) xs.push_back(rng() >> (14 + rng() % 40));
  for (std::uint64_t x : xs) {
    if (x >= (1ull << 50)) continue;
    const auto q = st::isqrt_round<50>(navion::integer<50, false>(x)).to_uint64();
    ASSERT_EQ(q, round_sqrt_ref(x)) << "x = " << x;
    // the rounding rule in integers: (2q - 1)^2 <= 4x < (2q + 1)^2
    if (q > 0) {
      ASSERT_LE((2 * q - 1) * (2 * q - 1), 4 * x);
    }
    ASSERT_LT(4 * x, (2 * q + 1) * (2 * q + 1));
  }
}

TEST(ShiTomasiWidths, ChosenFromBounds) {
  EXPECT_EQ(W8::kGradBits, 11);
  EXPECT_EQ(W8::kSquareBits, 20);
  EXPECT_EQ(W8::kBoxBits, 24);
  EXPECT_EQ(W8::kTraceBits, 25);
  EXPECT_EQ(W8::kRadicandBits, 50);
  EXPECT_EQ(navion::tops::score_t::width, 25);
}

// Plain-integer reference of the same quantity (2 * lambda_min exactly up to
// the square root's rounding), with BORDER_REFLECT_101 indexes.
int reflect101(int k, int n) { return k < 0 ? -k : (k >= n ? 2 * n - 2 - k : k); }

std::vector<std::int64_t> reference_twice_lambda(const std::vector<std::uint8_t>& img, int rows,
                                                 int cols) {
  auto px = [&](int r, int c) {
    return int(img[reflect101(r, rows) * cols + reflect101(c, cols)]);
  };
  std::vector<int> gx(rows * cols), gy(rows * cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      gx[r * cols + c] = (px(r - 1, c + 1) + 2 * px(r, c + 1) + px(r + 1, c + 1)) -
                         (px(r - 1, c - 1) + 2 * px(r, c - 1) + px(r + 1, c - 1));
      gy[r * cols + c] = (px(r + 1, c - 1) + 2 * px(r + 1, c) + px(r + 1, c + 1)) -
                         (px(r - 1, c - 1) + 2 * px(r - 1, c) + px(r - 1, c + 1));
    }
  std::vector<std::int64_t> out(rows * cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      std::int64_t a = 0, b = 0, cc = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) {
          const int k = reflect101(r + dr, rows) * cols + reflect101(c + dc, cols);
          a += std::int64_t(gx[k]) * gx[k];
          b += std::int64_t(gx[k]) * gy[k];
          cc += std::int64_t(gy[k]) * gy[k];
        }
      const auto s = static_cast<std::uint64_t>((a - cc) * (a - cc) + 4 * b * b);
      out[r * cols + c] = a + cc - static_cast<std::int64_t>(round_sqrt_ref(s));
    }
  return out;
}

template <int R, int C>
void expect_bit_exact(const std::vector<std::uint8_t>& img, const char* what) {
  std::vector<W8::score> out(R * C);
  const W8::score best = navion::kernels::shi_tomasi_score<R, C>(img.data(), out.data());
  const auto ref = reference_twice_lambda(img, R, C);
  int mismatch = 0, first = -1;
  std::int64_t ref_best = 0;
  for (int k = 0; k < R * C; ++k) {
    ref_best = std::max(ref_best, ref[k]);
    if (static_cast<std::int64_t>(out[k].raw()) != ref[k]) {
      if (first < 0) first = k;
      ++mismatch;
    }
  }
  ASSERT_EQ(mismatch, 0) << what << " " << R << "x" << C << ": first mismatch at (" << first / C
                         << ", " << first % C << ") kernel "
                         << (first >= 0 ? int64_t(out[first].raw()) : 0) << " reference "
                         << (first >= 0 ? ref[first] : 0);
  EXPECT_EQ(static_cast<std::int64_t>(best.raw()), ref_best) << what;
}

TEST(ShiTomasi, SmallFramesBitExactAgainstIntegerReference) {
  std::mt19937 rng(5);
  for (int n = 0; n < 20; ++n) {
    std::vector<std::uint8_t> a(3 * 3), b(7 * 9), c(16 * 5);
    for (auto* v : {&a, &b, &c})
      for (auto& p : *v) p = static_cast<std::uint8_t>(rng());
    expect_bit_exact<3, 3>(a, "random");
    expect_bit_exact<7, 9>(b, "random");
    expect_bit_exact<16, 5>(c, "random");
  }
  // Extremes: a 0/255 checkerboard and a single bright pixel at each corner.
  std::vector<std::uint8_t> chk(12 * 10), dot(12 * 10, 0);
  for (int k = 0; k < 120; ++k) chk[k] = ((k / 10 + k % 10) % 2) ? 255 : 0;
  dot[0] = dot[9] = dot[110] = dot[119] = 255;
  expect_bit_exact<12, 10>(chk, "checkerboard");
  expect_bit_exact<12, 10>(dot, "corner dots");
}

struct full_run {
  std::vector<std::uint8_t> img;
  std::vector<navion::tops::score_t> score;
  std::uint32_t best_raw;
};

full_run run_top(const cv::Mat& m) {
  full_run f{navion::test::to_vector(m), std::vector<navion::tops::score_t>(kRows * kCols), 0};
  f.best_raw = navion_shi_tomasi_top(f.img.data(), f.score.data());
  return f;
}

TEST(ShiTomasi, FullFrameBitExactAgainstIntegerReference) {
  const full_run f = run_top(navion::test::textured_frame(kRows, kCols, 1));
  const auto ref = reference_twice_lambda(f.img, kRows, kCols);
  int mismatch = 0;
  std::int64_t best = 0;
  for (int k = 0; k < kRows * kCols; ++k) {
    mismatch += static_cast<std::int64_t>(f.score[k].raw()) != ref[k];
    best = std::max(best, ref[k]);
  }
  EXPECT_EQ(mismatch, 0);
  EXPECT_EQ(static_cast<std::int64_t>(f.best_raw), best);
}

// Local maxima (3x3, strict against earlier neighbours) with score above
// frac * max, strongest first.
std::vector<int> strongest_corners(const cv::Mat& s, double frac, int count) {
  double mx = 0;
  cv::minMaxLoc(s, nullptr, &mx);
  std::vector<std::pair<float, int>> cand;
  for (int r = 1; r < s.rows - 1; ++r)
    for (int c = 1; c < s.cols - 1; ++c) {
      const float v = s.at<float>(r, c);
      if (v < frac * mx) continue;
      bool peak = true;
      for (int dr = -1; dr <= 1 && peak; ++dr)
        for (int dc = -1; dc <= 1 && peak; ++dc)
          if ((dr || dc) && s.at<float>(r + dr, c + dc) > v) peak = false;
      if (peak) cand.push_back({v, r * s.cols + c});
    }
  std::sort(cand.begin(), cand.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::vector<int> out;
  for (int k = 0; k < std::min<int>(count, cand.size()); ++k) out.push_back(cand[k].second);
  return out;
}

TEST(ShiTomasi, MatchesOpenCvCornerMinEigenVal) {
  for (std::uint64_t seed : {2u, 3u}) {
    const cv::Mat img = navion::test::textured_frame(kRows, kCols, seed);
    const full_run f = run_top(img);
    cv::Mat cv_score;
    cv::cornerMinEigenVal(img, cv_score, 3, 3, cv::BORDER_REFLECT_101);
    cv::Mat ours(kRows, kCols, CV_32F);
    for (int k = 0; k < kRows * kCols; ++k)
      ours.at<float>(k / kCols, k % kCols) =
          static_cast<float>(f.score[k].to_double() / (kCvScale * kCvScale));

    double cv_max = 0;
    cv::minMaxLoc(cv_score, nullptr, &cv_max);
    double max_abs = 0, max_rel = 0;
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < kCols; ++c) {
        const double a = ours.at<float>(r, c), b = cv_score.at<float>(r, c);
        max_abs = std::max(max_abs, std::abs(a - b));
        if (b > 0.01 * cv_max) max_rel = std::max(max_rel, std::abs(a - b) / b);
      }
    std::printf(
        "seed %d: OpenCV max %.6g; max |ours - OpenCV| %.3g (%.3g of max), max relative %.3g "
        "where OpenCV > 1%% of max\n",
        int(seed), cv_max, max_abs, max_abs / cv_max, max_rel);
    // OpenCV computes in float: its own error near the frame maximum is a
    // few 1e-7 of it. 1e-5 of the maximum absolute, 1e-4 relative above 1%.
    EXPECT_LT(max_abs, 1e-5 * cv_max);
    EXPECT_LT(max_rel, 1e-4);

    const auto top_ours = strongest_corners(ours, 0.01, 200);
    const auto top_cv = strongest_corners(cv_score, 0.01, 200);
    ASSERT_EQ(top_ours.size(), 200u);
    int common = 0;
    for (int k : top_ours) common += std::count(top_cv.begin(), top_cv.end(), k) > 0;
    std::printf("seed %d: strongest 200 corners in common: %d\n", int(seed), common);
    // The same corners up to ties at the end of the list.
    EXPECT_GE(common, 198);
    EXPECT_EQ(top_ours.front(), top_cv.front());
  }
}

}  // namespace
