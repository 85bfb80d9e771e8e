// SM: stereo template matching (paper section 2.1) on the compressed
// rectified frame buffers, as golden's StereoMatcher
// (golden/vfe/src/stereo_match.cpp): a TC x TR template centred on the left
// feature's rounded position slides along the same rows of the right frame
// over a search region SC wide whose right edge is at zero disparity
// (disparities 0 .. SC - TC), and SR - TR + 1 row offsets; sum of squared
// differences, the first minimum in scan order, a parabola through its two
// neighbours for the subpixel position, then the template-contrast,
// SSD and disparity-range checks. The SSDs are exact integers, so only the
// parabola's division rounds (to 1/256 px).
//
// Depth checks are disparity checks: depth f b / d lies in [min, max] when
// d lies in [f b / max, f b / min]; the host turns the metric range into the
// two raw disparity bounds (sm::params_from), and turns valid disparities
// into 3D points (golden does the same arithmetic in double).
//
// Hardware structure per feature: the template (TC x TR pixels) and the
// search band (SC x SR pixels) are read once from the compressed buffers
// into local memories (one 26-bit word read per pixel); the SSD curve is
// then one multiply-accumulate per template pixel and candidate, and the
// minimum with its two neighbours is tracked on the fly, so the curve itself
// is never stored.
#pragma once

#include <cmath>
#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/fc/fc_decompress.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace sm {

// Feature position (the FT/FD coordinate format): 8 fraction bits.
using coord = fixed<20, 12, true, TRN, SAT>;
// Disparity: 0 .. 370 px at the maximum search, 8 fraction bits from the
// parabola, signed for the "too far" side: 10 integer bits.
using disp = fixed<18, 10, true>;
using pixel = integer<8, false>;

enum status : std::uint8_t {  // same order as golden::vfe::StereoStatus
  kValid = 0,
  kOutOfImage = 1,
  kLowTexture = 2,
  kNoMatch = 3,
  kTooFar = 4,
  kTooNear = 5,
};

// Runtime parameters in raw units.
struct params {
  int max_ssd;       // no match when the best SSD exceeds this (max_mean_ssd * area)
  int min_contrast;  // low texture when area * sum p^2 - (sum p)^2 < this
  int min_disp;      // too far when the disparity (8 fraction bits) is below this
  int max_disp;      // too near when it is above this
  int subpixel;      // parabola refinement on (1) or off (0)
};

#if !defined(NAVION_SYNTHESIS)
// From golden's SmParams fields and the rectified focal length (px) and
// baseline (m). Host-side (double arithmetic).
inline params params_from(double max_mean_ssd, double min_template_std, double min_depth,
                          double max_depth, bool subpixel, double focal, double baseline,
                          int area) {
  // Every threshold is clamped to [0, 2^31 - 1] before the conversion (a
  // huge focal length, or sm.min_template_std above 181, would overflow int;
  // the chip's decode clamps alike). No value the kernel compares with them
  // comes near: SSD < 2^24, raw disparity < 421 * 256, contrast = area^2 *
  // variance <= area^2 * 127.5^2 (about 1.06e9 for 51 x 5), so the clamped
  // threshold decides as the exact one would.
  const auto to_int = [](double v) {
    constexpr double kMax = 2147483647.0;
    return static_cast<int>(v != v ? 0.0 : std::min(std::max(v, 0.0), kMax));
  };
  params p;
  p.max_ssd = to_int(std::floor(max_mean_ssd * area));
  p.min_contrast = to_int(std::ceil(min_template_std * min_template_std * area * area));
  const double fb = focal * baseline * 256.0;
  // depth > max  <=>  d < f b / max: the smallest accepted raw disparity is
  // the ceiling; also d > 0 (zero disparity is infinitely far).
  p.min_disp = to_int(std::max(1.0, std::ceil(fb / max_depth)));
  // depth < min  <=>  d > f b / min.
  p.max_disp = to_int(std::floor(fb / min_depth));
  p.subpixel = subpixel ? 1 : 0;
  return p;
}
#endif

template <int TC, int TR>
struct widths {
  static constexpr int kArea = TC * TR;
  // SSD of the template: at most area * 255^2 (16,581,375 for 51 x 5): 24
  // bits; 25 for the sums of two, 26 for the parabola's denominator.
  static constexpr int kSsdBits = 24;
  static_assert(static_cast<long long>(kArea) * 255 * 255 < (1LL << kSsdBits), "SSD width");
  using ssd = integer<kSsdBits, false>;
  using sum = integer<16, false>;   // sum of template pixels <= 65,025
  using sum2 = integer<24, false>;  // sum of squares <= 16,581,375
};

}  // namespace sm

namespace sm {

// Adder tree over v[0 .. 2S): v[0] becomes the sum (levels of S, S/2, .. 1
// adders, each a constant-index pairwise add).
template <int S, typename T>
NAVION_INLINE void tree_sum(T* v) {
sm_tree_level:
  NAVION_UNROLL_FULL
  for (int i = 0; i < S; ++i) v[i] = T(v[i] + v[i + S]);
  if constexpr (S > 1) tree_sum<S / 2>(v);
}

constexpr int pow2_at_least(int n) {
  int p = 1;
  while (p < n) p *= 2;
  return p;
}

}  // namespace sm

// Matches `count` (<= MAXF) features, given at their rectified left
// positions, between the compressed rectified frames `left` and `right`.
//
// Schedule per feature: the template is read column by column (TR pixels
// per step) into TR shift registers of TC pixels; the search band is read
// column by column into SR row banks (band[c * SRP + r], cyclic over SRP
// banks: bank r holds row r); then one pipelined loop per row offset walks
// the band one column per step, shifts that column into a TR x TC window
// of registers and, once the window is full, computes the SSD of one
// candidate in the step: TR * TC squared differences and an adder tree. The
// running minimum and its neighbours are updated with selects only.
template <int ROWS, int COLS, int TC, int TR, int SC, int SR, int MAXF>
void stereo_match(const fc::word left[fc::grid<ROWS, COLS>::kBlocks],
                  const fc::word right[fc::grid<ROWS, COLS>::kBlocks], const sm::coord x[MAXF],
                  const sm::coord y[MAXF], sm::disp disparity[MAXF], std::uint8_t row_offset[MAXF],
                  std::uint8_t status[MAXF], int count, const sm::params& prm) {
  static_assert(TC % 2 == 1 && TR % 2 == 1 && SC >= TC && SR >= TR && (SR - TR) % 2 == 0,
                "odd template sides, search region at least the template");
  using namespace sm;
  using W = widths<TC, TR>;
  using ssd = typename W::ssd;
  constexpr int HTC = TC / 2;
  constexpr int HTR = TR / 2;
  constexpr int EXTRA = (SR - TR) / 2;
  constexpr int MAXD = SC - TC;
  constexpr int AREA = TC * TR;
  constexpr int TREE = pow2_at_least(AREA);  // adder-tree leaves (256 for 51 x 5)
  constexpr int SRP = pow2_at_least(SR);     // band row banks (8 for 5 rows, 5 used)
  std::uint8_t tmpl[AREA] = {};              // tmpl[r * TC + c]
  std::uint8_t win[AREA] = {};               // win[r * TC + c]: the candidate's window
  NAVION_ARRAY_PARTITION(tmpl, complete, 0);
  NAVION_ARRAY_PARTITION(win, complete, 0);
  std::uint8_t band[SC * SRP];  // band[c * SRP + r]
  NAVION_ARRAY_PARTITION(band, cyclic, SRP);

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
    // Template and its contrast: one column of TR pixels per step, shifted
    // into the template's row registers.
    typename W::sum s1 = 0;
    typename W::sum2 s2 = 0;
  sm_template_cols:
    NAVION_PIPELINE(1)
    for (int c = 0; c < TC; ++c) {
    sm_template_shift:
      NAVION_UNROLL_FULL
      for (int i = 0; i + 1 < AREA; ++i) tmpl[i] = tmpl[i + 1];
    sm_template_rows:
      NAVION_UNROLL_FULL
      for (int r = 0; r < TR; ++r) {
        const pixel p = fc::read_pixel<ROWS, COLS>(left, yi - HTR + r, xi - HTC + c);
        // Row r's last register; the shift above moved row r + 1's first
        // pixel into row r's last slot, which this overwrites.
        s1 = typename W::sum(s1 + p);
        s2 = typename W::sum2(s2 + p * p);
        tmpl[r * TC + TC - 1] = static_cast<std::uint8_t>(p.to_int64());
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
    const int m = n + TC - 1;  // band columns
  sm_band_cols:
    NAVION_PIPELINE(1)
    for (int c = 0; c < m; ++c) {
    sm_band_rows:
      NAVION_UNROLL_FULL
      for (int r = 0; r < SR; ++r)
        band[c * SRP + r] = static_cast<std::uint8_t>(
            fc::read_pixel<ROWS, COLS>(right, yi - HTR - EXTRA + r, x_first - HTC + c).to_int64());
    }
    // SSD curve, scanned row offset by row offset: the first minimum, and
    // the values left and right of it.
    ssd best = ssd::max();
    ssd best_m = 0, best_p = 0;
    int best_o = 0, best_k = 0;
  sm_offsets:
    for (int o = 0; o <= 2 * EXTRA; ++o) {
      ssd prev = 0;
      bool take_next = false;
      // The SSD of step j's window is compared in step j + 1 (from a
      // register, so the minimum's recurrence is one compare and a select
      // per step): m + 1 steps, the last one only compares.
      ssd acc_d = 0;
    sm_candidates:
      NAVION_PIPELINE(1)
      for (int j = 0; j <= m; ++j) {
        // Column j of the band (the last step re-reads column m - 1), rows
        // o .. o + TR - 1, into the window.
        const int jr = j < m ? j : m - 1;
        std::uint8_t col[SR];
      sm_col_read:
        NAVION_UNROLL_FULL
        for (int r = 0; r < SR; ++r) col[r] = band[jr * SRP + r];
      sm_win_shift:
        NAVION_UNROLL_FULL
        for (int i = 0; i + 1 < AREA; ++i) win[i] = win[i + 1];
      sm_win_in:
        NAVION_UNROLL_FULL
        for (int r = 0; r < TR; ++r) {
          std::uint8_t p = col[r];
        sm_row_select:
          NAVION_UNROLL_FULL
          for (int e = 1; e <= 2 * EXTRA; ++e) p = o == e ? col[r + e] : p;
          win[r * TC + TC - 1] = p;
        }
        // SSD of the window (columns j - TC + 1 .. j).
        ssd v[TREE];
      sm_sq:
        NAVION_UNROLL_FULL
        for (int i = 0; i < TREE; ++i) {
          if (i < AREA) {
            const integer<9, true> d =
                integer<9, true>(integer<8, false>(tmpl[i]) - integer<8, false>(win[i]));
            const integer<8, false> a =
                d < integer<9, true>(0) ? integer<8, false>(-d) : integer<8, false>(d);
            v[i] = ssd(a * a);
          } else {
            v[i] = 0;
          }
        }
        tree_sum<TREE / 2>(v);
        // Candidate k = j - TC: the previous step's window.
        const int k = j - TC;
        const bool valid = j >= TC;
        const bool better = valid & (acc_d < best);
        best_p = (valid & take_next) ? acc_d : best_p;
        best = better ? acc_d : best;
        best_o = better ? o : best_o;
        best_k = better ? k : best_k;
        best_m = better ? prev : best_m;
        take_next = valid ? better : take_next;
        prev = valid ? acc_d : prev;
        acc_d = v[0];
      }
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

}  // namespace navion::kernels

NAVION_KERNEL_END
