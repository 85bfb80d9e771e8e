// FT: pyramidal Lucas-Kanade feature tracking (paper sections 2.1, 3.2) in
// fixed point, reading both frames' pyramids (ft_pyramid.h builds
// them): level 0 from the compressed frame buffers (fc_format.h).
//
// Per feature, from the top level down: the estimate doubles between levels;
// the template window (WIN x WIN, bilinear at the previous position) with its
// Scharr gradients and G is formed once per level; then up to MAX_ITER
// Gauss-Newton steps, each one pass over the (WIN + 1)^2 pixels of the next
// frame under the window. A level stops when the step is within epsilon or
// undoes the previous one (the estimate then settles half-way back), as the
// golden tracker (golden/vfe/src/lk_tracker.cpp) does. Status at level 0:
// the window left the frame, the gradient matrix is too weak, or the mean
// absolute difference at the final position exceeds the residual bound.
//
// Initial positions (e.g. the gyro prediction) come in next_x/next_y; the
// prediction itself is the camera model's job outside this kernel.
//
// Hardware structure: one feature at a time, each pass one loop streaming one
// pixel per iteration from a pyramid level (at level 0 one 26-bit compressed
// word read per pixel): the template pass over (WIN + 3)^2 pixels, each
// Gauss-Newton pass over (WIN + 1)^2; at level 0 two more rows and columns
// for the 3 x 3 smoothing the passes apply to the compressed level
// (ft_solve.h, kSmoothBorder). The template (WIN^2 x (12 + 13 + 13)
// bits, three memories) and line buffers of a patch row are the local memories; the solve
// is two 63/50-bit divides per iteration.
#pragma once

#include <cmath>
#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/fc/fc_format.h"
#include "navion/ft/ft_solve.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace lk {

// Raw runtime parameters from the golden ones (FtParams: epsilon in px,
// min_eigen per window pixel in (grey/px)^2, max_residual as mean grey).
// Host-side helper (double arithmetic), not part of the datapath.
#if !defined(NAVION_SYNTHESIS)
inline params params_from(int max_iterations, double epsilon, double min_eigen, double max_residual,
                          int win) {
  params p;
  p.max_iterations = max_iterations;
  const double one = static_cast<double>(1 << kPosFrac);
  p.eps2 = static_cast<int>(std::floor(epsilon * epsilon * one * one));
  // lambda_min per pixel = lambda_raw / (32^2 * area); 2 lambda_raw compared.
  const double area = static_cast<double>(win * win);
  p.min_eig2 = static_cast<int>(std::ceil(2.0 * min_eigen * 1024.0 * area));
  const double sixteenth = static_cast<double>(1 << kIntFrac);
  p.max_sad = max_residual > 0 ? static_cast<int>(std::floor(max_residual * sixteenth * area)) : 0;
  return p;
}
#endif

// A step that undoes the previous one to within 0.01 px (golden's settle
// rule): |s + s_prev| < 2.56 raw, i.e. <= 2.
inline constexpr int kSettle = 2;

struct match {
  bsum bx, by;
  sad_t sad;
};

// One pass over the next frame under the window at `s`: b = sum (T - J) g and
// sum |T - J|. The (WIN + 1)^2 pixels stream in raster order as one loop, one
// read per iteration; a one-row buffer (read and rewritten at the same column)
// and two registers give each bilinear sample its four pixels, and the
// template memory is read once per window pixel. At level 0 the stream is
// (WIN + 3)^2 raw pixels through the 3 x 3 smoothing in front.
template <int ROWS, int COLS, int WIN>
match match_window(const fc::word l0[], const std::uint8_t l1[], const std::uint8_t l2[], int level,
                   const sample& s, const inten wt[WIN * WIN], const grad wgx[WIN * WIN],
                   const grad wgy[WIN * WIN]) {
  constexpr int S = WIN + 1;
  constexpr int E = S + 2 * kSmoothBorder;
  const bool smooth = level == 0;  // level 0 through the 3 x 3 smoothing (ft_solve.h)
  const int lrows = ROWS >> level;
  const int lcols = COLS >> level;
  const int side = smooth ? E : S;
  const int count = smooth ? E * E : S * S;
  pixel sa[E];  // raw row ri - 1 (level 0)
  pixel sb[E];  // raw row ri - 2
  vsum v1 = 0, v2 = 0;
  int ri = 0, rj = 0;
  pixel prow[S];
  pixel left = 0, upleft = 0;
  bsum bx = 0, by = 0;
  sad_t sad = 0;
  int i = 0, j = 0, k = 0;
match_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < count; ++n) {
    const int r = smooth ? clamp_index(s.iy - kSmoothBorder + ri, lrows) : s.iy + ri;
    const int c = smooth ? clamp_index(s.ix - kSmoothBorder + rj, lcols) : s.ix + rj;
    const pixel raw = level_pixel<ROWS, COLS>(l0, l1, l2, level, r, c);
    pixel p = 0;
    if (!smooth_step(raw, smooth, side, sa, sb, v1, v2, ri, rj, p)) continue;
    const pixel up = i > 0 ? pixel(prow[j]) : pixel(0);
    prow[j] = p;
    if (i > 0 && j > 0) {
      const inten jv = interp_pixel(s, upleft, up, left, p);
      const idiff d = idiff(wt[k] - jv);
      bx = bsum(bx + d * wgx[k]);
      by = bsum(by + d * wgy[k]);
      ++k;
      sad = sad_t(sad + (d < idiff(0) ? idiff(-d) : d));
    }
    upleft = up;
    left = p;
    ++j;
    if (j == S) {
      j = 0;
      ++i;
    }
  }
  return {bx, by, sad};
}

}  // namespace lk

// Tracks `count` (<= MAXF) features from the previous pyramid (p0..p2) into
// the next (n0..n2). Levels: ROWS x COLS, then halves; unused level buffers
// (LEVELS < 3) are never read.
template <int ROWS, int COLS, int LEVELS, int WIN, int MAXF, int MAX_ITER>
void lk_track(const fc::word p0[], const std::uint8_t p1[], const std::uint8_t p2[],
              const fc::word n0[], const std::uint8_t n1[], const std::uint8_t n2[],
              const lk::coord prev_x[MAXF], const lk::coord prev_y[MAXF], lk::coord next_x[MAXF],
              lk::coord next_y[MAXF], std::uint8_t status[MAXF], int count, const lk::params& prm) {
  static_assert(LEVELS >= 1 && LEVELS <= 3, "one to three pyramid levels");
  static_assert(WIN % 2 == 1 && WIN >= 3, "odd window side");
  static_assert(ROWS % 4 == 0 && COLS % 4 == 0 && (ROWS >> (LEVELS - 1)) > WIN &&
                    (COLS >> (LEVELS - 1)) > WIN,
                "4x4 compressed blocks at level 0, every level larger than the window");
  using namespace lk;
  constexpr int kTop = LEVELS - 1;
  const pos half = pos(pos(WIN / 2) << kPosFrac);
  using sq_t = integer<38, false>;  // step^2 with |step| <= 2^18
  using settle_t = integer<21, true>;

track_features:
  for (int k = 0; k < MAXF; ++k) {
    if (k >= count) break;
    const pos px0 = pos(prev_x[k].template slc<20>(0));
    const pos py0 = pos(prev_y[k].template slc<20>(0));
    pos qx = pos(next_x[k].template slc<20>(0)) >> kTop;
    pos qy = pos(next_y[k].template slc<20>(0)) >> kTop;
    std::uint8_t st = kTracked;
    inten wt[WIN * WIN];
    grad wgx[WIN * WIN];
    grad wgy[WIN * WIN];
  track_levels:
    for (int level = kTop; level >= 0; --level) {
      if (level != kTop) {
        qx = qx << 1;
        qy = qy << 1;
      }
      const int lrows = ROWS >> level;
      const int lcols = COLS >> level;
      const sample sp = sample_at(pos((px0 >> level) - half), pos((py0 >> level) - half));
      if (!inside<WIN>(sp, lrows, lcols)) {
        if (level == 0) st = kOutOfBounds;
        continue;
      }
      const gmatrix g =
          load_template<ROWS, COLS, WIN>(p0, p1, p2, level, sp, tmpl_ref<WIN>{wt, wgx, wgy});
      const solver sv = make_solver(g.gxx, g.gxy, g.gyy, prm.min_eig2);
      if (!sv.textured) {
        if (level == 0) st = kLowTexture;
        continue;
      }
      step_t psx = 0, psy = 0;
    track_iterations:
      for (int it = 0; it < MAX_ITER; ++it) {
        if (it >= prm.max_iterations) break;
        const sample sq = sample_at(pos(qx - half), pos(qy - half));
        if (!inside<WIN>(sq, lrows, lcols)) {
          if (level == 0) st = kOutOfBounds;
          break;
        }
        const match m = match_window<ROWS, COLS, WIN>(n0, n1, n2, level, sq, wt, wgx, wgy);
        const step_t sx = solve_step(sv, m.bx, m.by, false);
        const step_t sy = solve_step(sv, m.bx, m.by, true);
        qx = pos(qx + sx);
        qy = pos(qy + sy);
        if (sq_t(sq_t(sx * sx) + sq_t(sy * sy)) <= sq_t(prm.eps2)) break;
        const settle_t ux = settle_t(sx + psx);
        const settle_t uy = settle_t(sy + psy);
        if (it > 0 && ux <= settle_t(kSettle) && ux >= settle_t(-kSettle) &&
            uy <= settle_t(kSettle) && uy >= settle_t(-kSettle)) {
          qx = pos(qx - (sx >> 1));
          qy = pos(qy - (sy >> 1));
          break;
        }
        psx = sx;
        psy = sy;
      }
      if (level == 0 && st == kTracked) {
        // Photometric check at the final position.
        const sample sq = sample_at(pos(qx - half), pos(qy - half));
        if (!inside<WIN>(sq, lrows, lcols)) {
          st = kOutOfBounds;
        } else if (prm.max_sad > 0) {
          const match m = match_window<ROWS, COLS, WIN>(n0, n1, n2, level, sq, wt, wgx, wgy);
          if (m.sad > sad_t(prm.max_sad)) st = kMismatch;
        }
      }
    }
    using wide_pos = fixed<24, 24 - kPosFrac, true>;
    next_x[k] = coord(wide_pos::from_raw(qx.raw()));
    next_y[k] = coord(wide_pos::from_raw(qy.raw()));
    status[k] = st;
  }
}

}  // namespace navion::kernels

NAVION_KERNEL_END
