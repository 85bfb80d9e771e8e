// FD subpixel refinement (fd_grid.h has the overview): the selected
// corners refined as golden's ShiTomasiDetector::refine, in integer
// arithmetic.
#pragma once

#include <cstdint>

#include "navion/fd/fd_grid.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

// ---- Subpixel refinement (golden's ShiTomasiDetector::refine) ----------
//
// Per selected corner, up to `iterations` steps of the cornerSubPix-like
// fixed point: a (2 HW + 3)^2 bilinear patch centred on the estimate p, the
// central-difference gradients g of its (2 HW + 1)^2 inner pixels weighted by
// w = exp(-dx^2 / HW^2) exp(-dy^2 / HW^2), the 2x2 system
//   A = sum w g g^T,  b = sum w g g^T (dx, dy)^T,  p += A^-1 b,
// stopping when A is singular (det <= 1e-9 trace^2), when the step is below
// epsilon, or returning the start when p leaves the window. Integer
// arithmetic throughout; the widths and their reasons:
namespace fd {

inline constexpr int kRefineFrac = 12;  // position and step: 2^-12 px (0.00024 px),
                                        // below the 0.001 px epsilon and the
                                        // output's 2^-8
inline constexpr int kWeightFrac = 16;  // window weights at 2^-16 (17 bits with 1.0)
inline constexpr int kGradDrop = 6;     // gradients keep 6 of the patch's 12
                                        // fraction bits: 1/64 grey level, far
                                        // below the 8-bit image's own step,
                                        // and products stay inside 64 bits
inline constexpr int kNormBits = 24;    // A, b normalised to 24 significant bits
                                        // before the solve (A^-1 b does not
                                        // change when A and b scale together)

// exp(-t) for 0 <= t <= 2 at compile time (Taylor series, 40 terms: the
// remainder is below 2^-60).
constexpr double exp_neg(double t) {
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 40; ++k) {
    term *= -t / k;
    sum += term;
  }
  return sum;
}

template <int HW>
struct refine_weights {
  static constexpr int kSide = 2 * HW + 1;
  // w[dy + HW][dx + HW] = round(2^16 exp(-dy^2/HW^2) exp(-dx^2/HW^2)), in
  // float first as golden forms each factor.
  std::uint32_t w[kSide * kSide];
  constexpr refine_weights() : w{} {
    for (int dy = -HW; dy <= HW; ++dy)
      for (int dx = -HW; dx <= HW; ++dx) {
        const float wy = static_cast<float>(exp_neg(double(dy * dy) / double(HW * HW)));
        const float wx = static_cast<float>(exp_neg(double(dx * dx) / double(HW * HW)));
        const double v = double(wy * wx) * double(1 << kWeightFrac) + 0.5;
        w[(dy + HW) * kSide + dx + HW] = static_cast<std::uint32_t>(v);
      }
  }
};

// The same weights laid out for the streaming loop: L window pixels per
// step, kSteps = ceil((2 HW + 4) / L) steps per window row; pixel (r, c)
// (c = L step + lane) forms the gradient centred on patch pixel (r - 2,
// c - 2). One word per step holds the L lanes' weights, 17 bits each (one
// ROM read per step), 0 where that centre is outside the inner
// (2 HW + 1)^2 (or c is past the window), so those terms vanish without a
// branch.
inline constexpr int kWeightBits = kWeightFrac + 1;
template <int HW, int L>
struct refine_stream_weights {
  static constexpr int kWin = 2 * HW + 4;
  static constexpr int kSteps = (kWin + L - 1) / L;
  static_assert(L * kWeightBits <= 64, "the lanes' weights fit one 64-bit word");
  std::uint64_t w[kWin * kSteps];
  constexpr refine_stream_weights() : w{} {
    const refine_weights<HW> base{};
    for (int r = 0; r < kWin; ++r)
      for (int c = 0; c < kSteps * L; ++c) {
        const int dy = r - HW - 3, dx = c - HW - 3;
        const bool inside = dy >= -HW && dy <= HW && dx >= -HW && dx <= HW;
        const std::uint64_t v = inside ? base.w[(dy + HW) * (2 * HW + 1) + dx + HW] : 0u;
        w[r * kSteps + c / L] |= v << (kWeightBits * (c % L));
      }
  }
};

struct refine_params {
  int iterations;  // at most kMaxRefineIterations
  int eps2_raw;    // epsilon^2 at 2 kRefineFrac fraction bits
};
inline constexpr int kMaxRefineIterations = 64;

// Bits of v (0 for 0): one count-leading-zeros.
NAVION_INLINE int bit_length(std::uint64_t v) { return v == 0 ? 0 : 64 - __builtin_clzll(v); }

}  // namespace fd

// Refines the n (<= MAXF) integer corners (x, y) on the frame `in`;
// positions out at 8 fraction bits (the FT coordinate format), rounded.
template <int ROWS, int COLS, int HW, int MAXF>
void fd_refine(const std::uint8_t in[ROWS * COLS], const std::uint16_t x[MAXF],
               const std::uint16_t y[MAXF], int n, fd::coord out_x[MAXF], fd::coord out_y[MAXF],
               const fd::refine_params& prm) {
  using namespace fd;
  constexpr int kSide = 2 * HW + 3;  // patch side: the window and one pixel each side
  constexpr int kWin = kSide + 1;    // pixels the bilinear patch reads per side
  constexpr int kOne = 1 << kRefineFrac;
  constexpr int kLanes = 2;  // window pixels per step
  constexpr int kLaneBits = kLanes == 4 ? 2 : (kLanes == 2 ? 1 : 0);
  static_assert((1 << kLaneBits) == kLanes, "lanes: 1, 2 or 4");
  constexpr int kSteps = (kWin + kLanes - 1) / kLanes;  // steps per window row
  constexpr int kPitch = kSteps * kLanes;               // pixels per row in the shift registers
  // The estimate stays within HW of the corner (else it has left), so every
  // window of the corner lies in a (2 HW + kWin) x (2 HW + kPitch) region
  // around it, loaded once per corner (edge pixels replicated: golden
  // clamps each index) into kLanes banks by column.
  constexpr int kRegRows = 2 * HW + kWin;
  constexpr int kRegCols = (2 * HW + kPitch + kLanes - 1) / kLanes * kLanes;
  static constexpr refine_stream_weights<HW, kLanes> kW{};
  std::uint8_t region[kRegRows * kRegCols];
  NAVION_ARRAY_PARTITION(region, cyclic, kLanes);
  // Shift registers of the streaming window loop (raster order at kPitch
  // pixels per row, newest at index 0): the last kPitch + kLanes + 1 pixels
  // (the bilinear patch pixel needs the one above-left of each new one) and
  // as many patch values over two rows (a pixel in column 0 makes one that
  // no weighted term uses). Cleared once, so every read is defined.
  std::uint8_t sw[kPitch + kLanes + 1] = {};
  std::uint32_t sp[2 * kPitch + kLanes + 1] = {};  // pixel at 12 fraction bits: < 255 2^12, 20 bits
  NAVION_ARRAY_PARTITION(sw, complete, 0);
  NAVION_ARRAY_PARTITION(sp, complete, 0);
fd_refine_features:
  for (int f = 0; f < MAXF; ++f) {
    if (f >= n) break;
    const std::int32_t x0 = std::int32_t(x[f]) << kRefineFrac;  // 22 bits: 751 2^12
    const std::int32_t y0 = std::int32_t(y[f]) << kRefineFrac;
    std::int32_t px = x0, py = y0;
    bool left = false;
    const int rx0 = int(x[f]) - 2 * HW - 1, ry0 = int(y[f]) - 2 * HW - 1;  // region origin
    int lr = 0, lc = 0;
  fd_refine_load:
    NAVION_PIPELINE(1)
    for (int k = 0; k < kRegRows * kRegCols; ++k) {
      int rr = ry0 + lr, cc = rx0 + lc;
      rr = rr < 0 ? 0 : (rr > ROWS - 1 ? ROWS - 1 : rr);
      cc = cc < 0 ? 0 : (cc > COLS - 1 ? COLS - 1 : cc);
      region[k] = in[rr * COLS + cc];
      const bool eol = lc == kRegCols - 1;
      lc = eol ? 0 : lc + 1;
      lr = eol ? lr + 1 : lr;
    }
  fd_refine_iterations:
    for (int it = 0; it < kMaxRefineIterations; ++it) {
      if (it >= prm.iterations) break;
      const int fx = px >> kRefineFrac, fy = py >> kRefineFrac;  // floor (arithmetic shift)
      const std::uint32_t a = std::uint32_t(px & (kOne - 1)), b = std::uint32_t(py & (kOne - 1));
      const int ix = fx - HW - 1, iy = fy - HW - 1;
      // One pipelined loop over the kWin x kWin window, kLanes pixels per
      // step (one from each bank of the region). Pixel (r, c) makes the
      // bilinear patch pixel (r - 1, c - 1): rows interpolated at 2^-12
      // (255 2^12 < 2^20), then columns (255 2^24 < 2^32), truncated back
      // to 12 fraction bits; the exact weights sum to 1 (2^12 each way). It
      // also forms the gradients centred on patch pixel (r - 2, c - 2),
      // whose four neighbours are then in sp, and adds their weighted
      // terms. Gradients are twice golden's (the difference without the
      // 1/2: A and b scale by 4 together, A^-1 b does not change), rounded
      // to 6 fraction bits: |g| < 2^14, g^2 < 2^28, w g^2 < 2^45, 121 terms
      // < 2^52; b's terms carry |dx|, |dy| <= HW as well: < 2^56. The sums
      // are exact, so their order is free.
      const int ox = ix - rx0, oy = iy - ry0;  // window in the region: 0 .. 2 HW
      std::int64_t a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
      int r = 0, cs = 0;
    fd_refine_window:
      NAVION_PIPELINE(1)
      for (int k = 0; k < kWin * kSteps; ++k) {
        // Lane t reads region column ox + kLanes cs + t, in bank
        // (ox + t) % kLanes: bank b serves lane (b - ox) % kLanes.
        const int base = (oy + r) * kRegCols + (cs << kLaneBits);
        std::uint8_t v[kLanes];
      fd_refine_banks:
        NAVION_UNROLL_FULL
        for (int bk = 0; bk < kLanes; ++bk) {
          const int t = (bk - ox) & (kLanes - 1);
          v[bk] = region[base + (((ox + t) >> kLaneBits) << kLaneBits) + bk];
        }
      fd_refine_shift_pixels:
        NAVION_UNROLL_FULL
        for (int j = kPitch + kLanes; j >= kLanes; --j) sw[j] = sw[j - kLanes];
      fd_refine_lane_pixels:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) {
          std::uint8_t pix = v[0];
        fd_refine_lane_mux:
          NAVION_UNROLL_FULL
          for (int bk = 1; bk < kLanes; ++bk) pix = ((ox + t) & (kLanes - 1)) == bk ? v[bk] : pix;
          sw[kLanes - 1 - t] = pix;
        }
        std::uint32_t pv[kLanes];
      fd_refine_lane_patch:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) {
          const int u = kLanes - 1 - t;  // lane t's pixel, u pixels back
          const std::uint32_t h0 =
              std::uint32_t(sw[u + kPitch + 1]) * (kOne - a) + std::uint32_t(sw[u + kPitch]) * a;
          const std::uint32_t h1 = std::uint32_t(sw[u + 1]) * (kOne - a) + std::uint32_t(sw[u]) * a;
          const std::uint64_t pval = std::uint64_t(h0) * (kOne - b) + std::uint64_t(h1) * b;
          pv[t] = static_cast<std::uint32_t>(pval >> kRefineFrac);
        }
      fd_refine_shift_patch:
        NAVION_UNROLL_FULL
        for (int j = 2 * kPitch + kLanes; j >= kLanes; --j) sp[j] = sp[j - kLanes];
      fd_refine_lane_store:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) sp[kLanes - 1 - t] = pv[t];
        const std::uint64_t wstep = kW.w[k];
      fd_refine_lane_sums:
        NAVION_UNROLL_FULL
        for (int t = 0; t < kLanes; ++t) {
          const int u = kLanes - 1 - t;
          // Centre (r - 2, c - 2): right neighbour one row back, left two
          // pixels further, below one pixel back, above two rows and one
          // pixel back.
          const std::int32_t gx = (std::int32_t(sp[u + kPitch]) - std::int32_t(sp[u + kPitch + 2]) +
                                   (1 << (kGradDrop - 1))) >>
                                  kGradDrop;
          const std::int32_t gy = (std::int32_t(sp[u + 1]) - std::int32_t(sp[u + 2 * kPitch + 1]) +
                                   (1 << (kGradDrop - 1))) >>
                                  kGradDrop;
          const int dy = r - HW - 3, dx = (cs << kLaneBits) + t - HW - 3;
          const std::int64_t w =
              std::int64_t((wstep >> (kWeightBits * t)) & ((std::uint64_t(1) << kWeightBits) - 1));
          const std::int64_t gxx = w * (std::int64_t(gx) * gx);
          const std::int64_t gxy = w * (std::int64_t(gx) * gy);
          const std::int64_t gyy = w * (std::int64_t(gy) * gy);
          const std::int64_t t1 = gxx * dx + gxy * dy;
          const std::int64_t t2 = gxy * dx + gyy * dy;
          a11 += gxx;
          a12 += gxy;
          a22 += gyy;
          b1 += t1;
          b2 += t2;
        }
        const bool eol = cs == kSteps - 1;
        cs = eol ? 0 : cs + 1;
        r = eol ? r + 1 : r;
      }
      // Normalise to kNormBits significant bits of the larger diagonal
      // (arithmetic shifts, all five by the same amount).
      const std::uint64_t big = std::uint64_t(a11 > a22 ? a11 : a22);
      const int bl = bit_length(big);
      const int s = bl > kNormBits ? bl - kNormBits : 0;
      const std::int64_t n11 = a11 >> s, n12 = a12 >> s, n22 = a22 >> s;
      const std::int64_t m1 = b1 >> s, m2 = b2 >> s;
      // Bounds (every value exact, so the widths only need to hold them):
      // n11, n22 < 2^24; |n12| <= sqrt(n11 n22) + 1 (Cauchy-Schwarz, the
      // weights are positive); |b| <= HW (a11 + |a12|) <= 2 HW max(a11,
      // a22), so |m| < 2^28. det, trace^2 < 2^50 (64 bits); det * 10^9 <
      // 2^78 is compared in 80 bits.
      const std::int64_t det = n11 * n22 - n12 * n12;
      const std::int64_t tr = n11 + n22;
      using det_wide = integer<80, true>;
      if (!(det_wide(det_wide(det) * det_wide(1000000000)) > det_wide(tr * tr)))
        break;  // no corner: keep the estimate (det <= 0 too)
      // Step at 12 fraction bits, rounded to nearest, truncated towards 0
      // as a division would: q = sign(N) floor(|N| / det), N = (numerator
      // << 12) +- det / 2, |numerator| < 2^53, |N| < 2^66. A step longer
      // than 2 HW (|q| > lim, i.e. |N| >= (lim + 1) det) leaves the window
      // whatever p was; otherwise |q| <= lim < 2^16 and 16 restoring steps
      // give it (no divider: a 72-bit one takes 73 cycles per division).
      using wide = integer<72, true>;
      const wide wdet = wide(det);
      const wide half = wide(det >> 1);
      const std::int64_t tx = n22 * m1 - n12 * m2, ty = n11 * m2 - n12 * m1;
      const wide nx = wide(wide(tx) << kRefineFrac), ny = wide(wide(ty) << kRefineFrac);
      const bool negx = tx < 0, negy = ty < 0;
      wide rx = wide(negx ? wide(half - nx) : wide(nx + half));  // |N|
      wide ry = wide(negy ? wide(half - ny) : wide(ny + half));
      constexpr std::int64_t lim = std::int64_t(2 * HW) << kRefineFrac;
      static_assert(lim < (std::int64_t(1) << 16), "the step's restoring division has 16 steps");
      const wide out_lim = wide(wdet * wide(lim + 1));
      if (rx >= out_lim || ry >= out_lim) {
        left = true;
        break;
      }
      std::int64_t ux = 0, uy = 0;
    fd_refine_divide:
      NAVION_UNROLL_FULL
      for (int k = 15; k >= 0; --k) {
        const wide d = wide(wdet << k);
        const bool take_x = rx >= d, take_y = ry >= d;
        rx = take_x ? wide(rx - d) : rx;
        ry = take_y ? wide(ry - d) : ry;
        ux |= std::int64_t(take_x) << k;
        uy |= std::int64_t(take_y) << k;
      }
      const std::int64_t sx = negx ? -ux : ux, sy = negy ? -uy : uy;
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

}  // namespace navion::kernels

NAVION_KERNEL_END
