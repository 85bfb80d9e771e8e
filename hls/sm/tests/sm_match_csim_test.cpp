// SM in C simulation against golden's StereoMatcher (golden/vfe
// stereo_match.cpp) on a rendered navion_synth stereo pair, rectified by
// golden UR and stored in the compressed frame buffers. Golden matches the
// decompressed rectified pair (the pixels the kernel reads). Tolerances
// (issue 9): every feature valid in both within 0.25 px of golden's
// disparity; status agreement on at least 98 % of the features.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "navion/fc/fc_compress.h"
#include "navion/fc/fc_decompress.h"
#include "navion/fc/fc_tops.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vfe/shi_tomasi.h"
#include "navion/golden/vfe/stereo_match.h"
#include "navion/hls_pragmas.h"
#include "navion/test/test_images.h"
#include "navion/sm/sm_tops.h"
#include "navion/test/vfe_frames.h"

// The matcher as it was before its loops were restructured for the MAC
// array (one candidate per pipelined step): the restructured kernel must
// give the same bits, word for word.
NAVION_KERNEL_BEGIN
namespace reference {
using namespace navion;
using namespace navion::kernels;

template <int ROWS, int COLS, int TC, int TR, int SC, int SR, int MAXF>
void reference_stereo_match(
    const navion::kernels::fc::word left[navion::kernels::fc::grid<ROWS, COLS>::kBlocks],
    const navion::kernels::fc::word right[navion::kernels::fc::grid<ROWS, COLS>::kBlocks],
    const sm::coord x[MAXF], const sm::coord y[MAXF], sm::disp disparity[MAXF],
    std::uint8_t row_offset[MAXF], std::uint8_t status[MAXF], int count, const sm::params& prm) {
  static_assert(TC % 2 == 1 && TR % 2 == 1 && SC >= TC && SR >= TR && (SR - TR) % 2 == 0,
                "odd template sides, search region at least the template");
  using namespace sm;
  using W = widths<TC, TR>;
  using ssd = typename W::ssd;
  constexpr int HTC = TC / 2;
  constexpr int HTR = TR / 2;
  constexpr int EXTRA = (SR - TR) / 2;
  constexpr int MAXD = SC - TC;
  pixel tmpl[TC * TR];
  pixel band[SR * SC];

match_features:
  for (int f = 0; f < MAXF; ++f) {
    if (f >= count) break;
    // Round to nearest (half up; positions inside the frame are positive).
    const int xi = static_cast<int>(((x[f].template slc<20>(0) + 128) >> 8).to_int64());
    const int yi = static_cast<int>(((y[f].template slc<20>(0) + 128) >> 8).to_int64());
    disparity[f] = disp(0);
    row_offset[f] = 0;
    const int x_first = xi - MAXD > HTC ? xi - MAXD : HTC;
    const int x_last = xi < COLS - 1 - HTC ? xi : COLS - 1 - HTC;
    const int n = x_last - x_first + 1;
    if (xi - HTC < 0 || xi + HTC >= COLS || yi - HTR < 0 || yi + HTR >= ROWS || n <= 0 ||
        yi - HTR - EXTRA < 0 || yi + HTR + EXTRA >= ROWS) {
      status[f] = kOutOfImage;
      continue;
    }
    // Template and its contrast.
    typename W::sum s1 = 0;
    typename W::sum2 s2 = 0;
  sm_template_rows:
    for (int r = 0; r < TR; ++r) {
    sm_template_cols:
      NAVION_PIPELINE(1)
      for (int c = 0; c < TC; ++c) {
        const pixel p =
            navion::kernels::fc::read_pixel<ROWS, COLS>(left, yi - HTR + r, xi - HTC + c);
        tmpl[r * TC + c] = p;
        s1 = typename W::sum(s1 + p);
        s2 = typename W::sum2(s2 + p * p);
      }
    }
    // area * sum2 - sum^2 >= 0 (Cauchy-Schwarz), < 255 * 2^24: 33 bits.
    using contrast_t = integer<34, true>;
    const contrast_t contrast =
        contrast_t(contrast_t(s2 * integer<9, false>(W::kArea)) - contrast_t(s1 * s1));
    if (contrast < contrast_t(prm.min_contrast)) {
      status[f] = kLowTexture;
      continue;
    }
    // Search band: rows yi - HTR - EXTRA .., columns x_first - HTC .. x_last + HTC.
  sm_band_rows:
    for (int r = 0; r < SR; ++r) {
    sm_band_cols:
      NAVION_PIPELINE(1)
      for (int c = 0; c < SC; ++c) {
        if (c < n + TC - 1)
          band[r * SC + c] = navion::kernels::fc::read_pixel<ROWS, COLS>(
              right, yi - HTR - EXTRA + r, x_first - HTC + c);
      }
    }
    // SSD curve, scanned row offset by row offset: the first minimum, and
    // the values left and right of it.
    ssd best = ssd::max();
    ssd best_m = 0, best_p = 0;
    int best_o = 0, best_k = 0;
    bool take_next = false;
  sm_offsets:
    for (int o = 0; o <= 2 * EXTRA; ++o) {
      ssd prev = 0;
    sm_candidates:
      for (int k = 0; k <= MAXD; ++k) {
        if (k >= n) break;
        ssd acc = 0;
      sm_ssd_rows:
        for (int r = 0; r < TR; ++r) {
        sm_ssd_cols:
          NAVION_PIPELINE(1)
          for (int c = 0; c < TC; ++c) {
            const integer<9, true> d = tmpl[r * TC + c] - band[(o + r) * SC + k + c];
            acc = ssd(acc + d * d);
          }
        }
        if (take_next) {
          best_p = acc;
          take_next = false;
        }
        if (acc < best) {
          best = acc;
          best_o = o;
          best_k = k;
          best_m = prev;
          take_next = true;
        }
        prev = acc;
      }
      take_next = false;
    }
    if (best > ssd(prm.max_ssd)) {
      status[f] = kNoMatch;
      continue;
    }
    // Parabola vertex: offset = (s- - s+) / (2 (s- - 2 s0 + s+)), clamped to
    // +-1/2, rounded to 1/256 px.
    using off_t = integer<10, true>;  // +-128 raw
    off_t off = 0;
    if (prm.subpixel != 0 && best_k > 0 && best_k + 1 < n) {
      using den_t = integer<27, true>;
      const den_t num = den_t(den_t(best_m) - den_t(best_p));
      const den_t den = den_t(den_t(den_t(best_m) + den_t(best_p)) - den_t(den_t(best) << 1));
      if (den > den_t(0)) {
        using q_t = integer<40, true>;
        const q_t scaled = q_t(num) << 8;  // offset * 256 * 2 den
        const q_t twice = q_t(den) << 1;
        const q_t rounded = scaled >= q_t(0) ? q_t(scaled + den) : q_t(scaled - den);
        q_t q = rounded / twice;
        if (q > q_t(128)) q = 128;
        if (q < q_t(-128)) q = -128;
        off = off_t(q);
      }
    }
    // disparity = xi - (x_first + best_k + offset), 8 fraction bits.
    using draw = integer<18, true>;
    const draw d = draw(draw(draw(xi - x_first - best_k) << 8) - off);
    disparity[f] = disp::from_raw(d.raw());
    row_offset[f] = static_cast<std::uint8_t>(best_o);
    if (d < draw(prm.min_disp)) {
      status[f] = kTooFar;
    } else if (d > draw(prm.max_disp)) {
      status[f] = kTooNear;
    } else {
      status[f] = kValid;
    }
  }
}

}  // namespace reference
NAVION_KERNEL_END

namespace gv = navion::golden::vfe;
using navion::kernels::fc::word;
using navion::tops::sm_coord;
using navion::tops::sm_disp;

namespace {

constexpr int kRows = navion::tops::kSmRows;
constexpr int kCols = navion::tops::kSmCols;
constexpr int kN = navion::tops::kSmFeatures;
// DarkDifficultPairsAgainstUncompressedGolden: the share of golden's valid
// features the kernel keeps within 1 px on the compressed pair (measured
// value in docs/kernels/stereo_match.md, the bound a few points below it).
constexpr int kDarkKeptPercent = 75;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

cv::Mat round_trip(const cv::Mat& img, std::vector<word>& words) {
  words.resize(navion::tops::kFrameBlocks);
  navion_frame_compress_top(img.ptr<std::uint8_t>(), words.data());
  cv::Mat dec(kRows, kCols, CV_8U);
  navion_frame_decompress_top(words.data(), dec.ptr<std::uint8_t>());
  return dec;
}

// What run() measured against golden on the uncompressed rectified pair.
struct Uncompressed {
  int golden_valid = 0;  // golden valid on the uncompressed pair
  int kept = 0;          // of those, valid in the kernel within 1 px of golden's disparity
};

Uncompressed run(const char* preset, int frame, bool subpixel) {
  const auto seq = navion::test::render_sequence(preset, frame, 1);
  gv::UrParams ur{};
  const gv::StereoRectifier rect(seq.cam0, seq.cam1, ur);
  cv::Mat lr, rr;
  rect.rectify(seq.left[0], seq.right[0], lr, rr);
  std::vector<word> lw, rw;
  const cv::Mat ld = round_trip(lr, lw), rd = round_trip(rr, rw);

  gv::ShiTomasiDetector det(gv::FdParams{});
  std::vector<gv::Candidate> cand;
  det.detect(lr, cand);
  const std::vector<cv::Point2f> pts = det.select(lr, cand, {}, kN);
  const int n = static_cast<int>(pts.size());
  Uncompressed u;
  EXPECT_GE(n, 150);
  if (n < 150) return u;

  gv::SmParams sp{};
  sp.subpixel = subpixel;
  gv::StereoMatcher gold(sp, rect.rectification());
  const auto prm = navion::kernels::sm::params_from(
      sp.max_mean_ssd, sp.min_template_std, sp.min_depth, sp.max_depth, sp.subpixel,
      rect.rectification().focal(), rect.rectification().baseline,
      sp.template_cols * sp.template_rows);
  std::vector<sm_coord> x(kN), y(kN);
  for (int i = 0; i < n; ++i) {
    x[i] = sm_coord(pts[i].x);
    y[i] = sm_coord(pts[i].y);
  }
  std::vector<sm_disp> d(kN);
  std::vector<std::uint8_t> row(kN), st(kN);
  navion_sm_top(lw.data(), rw.data(), x.data(), y.data(), d.data(), row.data(), st.data(), n,
                prm.max_ssd, prm.min_contrast, prm.min_disp, prm.max_disp, prm.subpixel);
  int agree = 0, both = 0, within = 0, valid = 0;
  double worst = 0;
  std::vector<double> raw_diff;  // against golden on the uncompressed rectified pair
  for (int i = 0; i < n; ++i) {
    // Golden on the kernel's own (8-bit-fraction) position.
    const gv::StereoPoint g =
        gold.match(ld, rd, Eigen::Vector2d(x[i].to_double(), y[i].to_double()));
    const gv::StereoPoint gu =
        gold.match(lr, rr, Eigen::Vector2d(x[i].to_double(), y[i].to_double()));
    if (gu.status == gv::StereoStatus::kValid) {
      ++u.golden_valid;
      u.kept +=
          st[i] == navion::kernels::sm::kValid && std::abs(d[i].to_double() - gu.disparity) <= 1.0;
    }
    agree += st[i] == static_cast<std::uint8_t>(g.status);
    valid += g.status == gv::StereoStatus::kValid;
    if (st[i] != navion::kernels::sm::kValid || g.status != gv::StereoStatus::kValid) continue;
    ++both;
    const gv::StereoPoint graw =
        gold.match(lr, rr, Eigen::Vector2d(x[i].to_double(), y[i].to_double()));
    if (graw.status == gv::StereoStatus::kValid)
      raw_diff.push_back(std::abs(d[i].to_double() - graw.disparity));
    const double e = std::abs(d[i].to_double() - g.disparity);
    worst = std::max(worst, e);
    within += e <= 0.25;
    if (e > 0.25 && both - within <= 5)
      ADD_FAILURE() << "feature " << i << " at (" << pts[i].x << ", " << pts[i].y << "): kernel "
                    << d[i].to_double() << " px, golden " << g.disparity << " px";
  }
  std::printf(
      "[ measured ] %s frame %d (subpixel %d): %d features, %d valid in golden, %d valid in both; "
      "max |disparity - golden| %.4f px; status agreement %.2f %%; against golden on the "
      "uncompressed pair: median %.3f px, 95th %.3f px; of its %d valid, %d valid in the kernel "
      "within 1 px\n",
      preset, frame, int(subpixel), n, valid, both, worst, 100.0 * agree / n,
      percentile(raw_diff, 0.5), percentile(raw_diff, 0.95), u.golden_valid, u.kept);
  EXPECT_EQ(within, both) << "disparities within 0.25 px of golden";
  EXPECT_GE(agree, n * 98 / 100) << "status agreement";
  EXPECT_GE(both, valid * 9 / 10) << "valid in both";
  return u;
}

}  // namespace

TEST(StereoMatch, MatchesGoldenOnRenderedPair) { run("easy", 12, true); }

TEST(StereoMatch, MatchesGoldenWithoutSubpixel) { run("medium", 30, false); }

// The hard case of issue 26 (item 5): dim, blurred, low-contrast pairs of
// the difficult preset (illumination 0.55, 8 ms exposure, fixed-pattern and
// read noise). On the pixels it reads the kernel
// decides as golden does (run()'s checks); against golden on the
// uncompressed rectified pair the frame buffers' coding costs matches
// (docs/kernels/stereo_match.md, "Dark images"): of golden's valid features,
// those the kernel also finds within 1 px of golden's disparity, summed over
// three frames.
TEST(StereoMatch, DarkDifficultPairsAgainstUncompressedGolden) {
  Uncompressed sum;
  for (const int frame : {20, 40, 60}) {
    const Uncompressed u = run("difficult", frame, true);
    sum.golden_valid += u.golden_valid;
    sum.kept += u.kept;
  }
  std::printf(
      "[ measured ] dark difficult pairs: %d of golden's %d valid kept within 1 px (%.1f %%)\n",
      sum.kept, sum.golden_valid, 100.0 * sum.kept / std::max(1, sum.golden_valid));
  ASSERT_GE(sum.golden_valid, 400);
  EXPECT_GE(sum.kept, sum.golden_valid * kDarkKeptPercent / 100);
}

TEST(StereoMatch, BordersAndFlatTemplates) {
  // A flat left frame is low texture everywhere; features near the edges
  // are out of the image.
  cv::Mat flat(kRows, kCols, CV_8U, cv::Scalar(90));
  std::vector<word> w;
  round_trip(flat, w);
  std::vector<sm_coord> x = {sm_coord(400.0), sm_coord(20.0), sm_coord(400.0), sm_coord(740.0)};
  std::vector<sm_coord> y = {sm_coord(200.0), sm_coord(200.0), sm_coord(1.0), sm_coord(200.0)};
  std::vector<sm_disp> d(4);
  std::vector<std::uint8_t> row(4), st(4, 255);
  const auto prm = navion::kernels::sm::params_from(900, 2, 0.1, 15, true, 435.2, 0.11, 255);
  navion_sm_top(w.data(), w.data(), x.data(), y.data(), d.data(), row.data(), st.data(), 4,
                prm.max_ssd, prm.min_contrast, prm.min_disp, prm.max_disp, prm.subpixel);
  EXPECT_EQ(st[0], navion::kernels::sm::kLowTexture);
  EXPECT_EQ(st[1], navion::kernels::sm::kOutOfImage);
  EXPECT_EQ(st[2], navion::kernels::sm::kOutOfImage);
  EXPECT_EQ(st[3], navion::kernels::sm::kOutOfImage);
}

namespace {

// Kernel against the reference matcher on one pair: every output word equal.
template <int ROWS, int COLS, int TC, int TR, int SC, int SR, int MAXF>
int compare_with_reference(const cv::Mat& l, const cv::Mat& r, const std::vector<sm_coord>& x,
                           const std::vector<sm_coord>& y, const navion::kernels::sm::params& prm,
                           const char* what) {
  std::vector<word> lw(ROWS * COLS / 16), rw(ROWS * COLS / 16);
  navion::kernels::compress_frame<ROWS, COLS>(l.ptr<std::uint8_t>(), lw.data());
  navion::kernels::compress_frame<ROWS, COLS>(r.ptr<std::uint8_t>(), rw.data());
  const int n = static_cast<int>(x.size());
  std::vector<sm_coord> xs(MAXF), ys(MAXF);
  std::copy(x.begin(), x.end(), xs.begin());
  std::copy(y.begin(), y.end(), ys.begin());
  std::vector<sm_disp> da(MAXF), db(MAXF);
  std::vector<std::uint8_t> ra(MAXF), rb(MAXF), sa(MAXF, 255), sb(MAXF, 255);
  navion::kernels::stereo_match<ROWS, COLS, TC, TR, SC, SR, MAXF>(
      lw.data(), rw.data(), xs.data(), ys.data(), da.data(), ra.data(), sa.data(), n, prm);
  reference::reference_stereo_match<ROWS, COLS, TC, TR, SC, SR, MAXF>(
      lw.data(), rw.data(), xs.data(), ys.data(), db.data(), rb.data(), sb.data(), n, prm);
  int differ = 0, valid = 0;
  for (int i = 0; i < n; ++i) {
    const bool same = da[i].raw() == db[i].raw() && ra[i] == rb[i] && sa[i] == sb[i];
    valid += sb[i] == navion::kernels::sm::kValid;
    if (!same && ++differ <= 5)
      ADD_FAILURE() << what << ": feature " << i << " at (" << x[i].to_double() << ", "
                    << y[i].to_double() << "): kernel status " << int(sa[i]) << " disparity raw "
                    << static_cast<long long>(da[i].raw()) << " row " << int(ra[i])
                    << ", reference status " << int(sb[i]) << " disparity raw "
                    << static_cast<long long>(db[i].raw()) << " row " << int(rb[i]);
  }
  std::printf("[ measured ] %s: %d features, %d valid in the reference, %d differ\n", what, n,
              valid, differ);
  return differ;
}

std::vector<sm_coord> random_coords(cv::RNG& rng, int n, double lo, double hi) {
  std::vector<sm_coord> v(n);
  for (auto& e : v) e = sm_coord(rng.uniform(lo, hi));
  return v;
}

}  // namespace

TEST(StereoMatch, SameBitsAsReferenceFullSize) {
  // Textured left frames, right frames shifted by subpixel disparities
  // (plus noise) or unrelated; random positions over the whole frame,
  // borders included (out of image); subpixel on and off; a tight SSD bound
  // (no match) on one pair.
  cv::RNG rng(901);
  int differ = 0;
  for (int pair = 0; pair < 6; ++pair) {
    const cv::Mat l = navion::test::textured_frame(kRows, kCols, 910 + pair);
    cv::Mat r;
    if (pair == 5) {
      r = navion::test::noise_frame(kRows, kCols, 920);
    } else {
      const double shift = 3.7 + 61.3 * pair;
      const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -shift, 0, 1, 0.4 * pair - 0.8);
      cv::warpAffine(l, r, m, l.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
      cv::Mat noise(r.size(), CV_16S);
      rng.fill(noise, cv::RNG::NORMAL, 0, 4);
      cv::Mat r16;
      r.convertTo(r16, CV_16S);
      r16 += noise;
      r16.convertTo(r, CV_8U);
    }
    const auto x = random_coords(rng, kN, -2.0, kCols + 1.0);
    const auto y = random_coords(rng, kN, -2.0, kRows + 1.0);
    auto prm =
        navion::kernels::sm::params_from(900, 2, 0.1, 15, pair % 2 == 0, 435.2047, 0.1101, 255);
    if (pair == 3) prm.max_ssd = 255 * 60;
    char what[64];
    std::snprintf(what, sizeof what, "full-size pair %d", pair);
    differ += compare_with_reference<kRows, kCols, 51, 5, 421, 5, kN>(l, r, x, y, prm, what);
  }
  EXPECT_EQ(differ, 0);
}

TEST(StereoMatch, SameBitsAsReferenceWithRowOffsets) {
  // A search region taller than the template (7 rows, 5-row template: row
  // offsets 0 .. 2) and a narrow one, on a small frame.
  constexpr int R = 48, C = 160, M = 60;
  cv::RNG rng(931);
  int differ = 0;
  for (int pair = 0; pair < 4; ++pair) {
    const cv::Mat l = navion::test::textured_frame(R, C, 940 + pair);
    cv::Mat r;
    const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, -(5.3 + 7 * pair), 0, 1, pair - 1.5);
    cv::warpAffine(l, r, m, l.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
    const auto x = random_coords(rng, M, 0.0, C);
    const auto y = random_coords(rng, M, 0.0, R);
    const auto prm =
        navion::kernels::sm::params_from(900, 2, 0.1, 15, pair != 1, 435.2047, 0.1101, 11 * 5);
    char what[64];
    std::snprintf(what, sizeof what, "11x5 template, 61x7 search, pair %d", pair);
    differ += compare_with_reference<R, C, 11, 5, 61, 7, M>(l, r, x, y, prm, what);
    std::snprintf(what, sizeof what, "7x3 template, 9x3 search, pair %d", pair);
    // Disparities 0 .. 2 px: the lowest accepted one is 1/256 px.
    auto prm3 = navion::kernels::sm::params_from(900, 2, 0.1, 15, true, 435.2047, 0.1101, 21);
    prm3.min_disp = 1;
    differ += compare_with_reference<R, C, 7, 3, 9, 3, M>(l, r, x, y, prm3, what);
  }
  EXPECT_EQ(differ, 0);
}

// params_from at the edges of the configuration's ranges: a focal length of
// 1e6 px with depths of 1 mm and 1 km, a template std of 255, NaN. Every
// threshold stays an int in [0, 2^31 - 1] and keeps its exact value wherever
// that value fits.
TEST(StereoMatch, ParamsFromClampsHugeThresholds) {
  namespace sm = navion::kernels::sm;
  const sm::params big = sm::params_from(65025, 255, 1e-3, 1e3, true, 1e6, 10.0, 255);
  // f b 256 / min_depth = 2.56e12: clamped; / max_depth = 2.56e6 exactly.
  EXPECT_EQ(big.max_disp, 2147483647);
  EXPECT_EQ(big.min_disp, 2560000);
  // 255^2 * 255^2 = 4.2e9 does not fit: clamped; 65025 * 255 fits.
  EXPECT_EQ(big.min_contrast, 2147483647);
  EXPECT_EQ(big.max_ssd, 65025 * 255);
  const sm::params nan = sm::params_from(900, std::nan(""), 0.1, 15, true, 435.2, 0.11, 255);
  EXPECT_EQ(nan.min_contrast, 0);
  const sm::params usual = sm::params_from(900, 2, 0.1, 15, true, 435.2, 0.11, 255);
  EXPECT_EQ(usual.max_disp, static_cast<int>(std::floor(435.2 * 0.11 * 256.0 / 0.1)));
  EXPECT_EQ(usual.min_disp, static_cast<int>(std::ceil(435.2 * 0.11 * 256.0 / 15)));
  EXPECT_EQ(usual.min_contrast, static_cast<int>(std::ceil(4.0 * 255 * 255)));
}
