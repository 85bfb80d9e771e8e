// FT: the per-level pieces of pyramidal Lucas-Kanade in fixed point —
// bilinear sampling of a compressed level, the template window with its
// Scharr gradients, the 2x2 gradient matrix G with its least eigenvalue, and
// the Gauss-Newton step G^-1 b. ft_track.h runs them over levels and
// features. The formulation is the golden one (golden/vfe/src/lk_tracker.cpp,
// Bouguet's): G and the template once per level, b once per iteration.
//
// Number formats (raw integers, the scale named next to each):
//   position   8 fraction bits (1/256 px: 25x finer than the 0.1 px
//              tolerance against golden); bilinear weights are products of
//              the 8-bit fractions, 16 fraction bits, summing to 2^16.
//   intensity  template and warped window at 4 fraction bits (grey / 16):
//              12 bits unsigned, 0 .. 4080.
//   gradient   Scharr 3-10-3 sums = 32 x the golden gradient (grey / px):
//              |g| <= 16 * 255 = 4080, 13 bits signed; interpolated values
//              are rounded back to that grid.
//   G          sums of g^2 over the window: <= 225 * 4080^2 < 2^32.
//   b          sums of (T - J) g: |.| <= 225 * 4095 * 4080 < 2^33, 34 bits.
// The solve normalizes G and b by the same power of two so that G's diagonal
// fits 22 bits (a count-leading-zeros and a shift in hardware); the step
// G^-1 b does not change under that scaling, and every intermediate of the
// solve, the divider's included, stays within 64 bits (22 bits keep G to
// 2.4e-7 relative, far below the 8-bit step resolution).
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/fc/fc_decompress.h"
#include "navion/fd/fd_score.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace lk {

inline constexpr int kPosFrac = 8;    // position fraction bits
inline constexpr int kIntFrac = 4;    // intensity fraction bits
inline constexpr int kNormBits = 22;  // G's diagonal after normalization

// Position of a feature at the interface: 12 integer bits (+-2048 px: a
// 752-pixel frame and predictions that fall outside it), 8 fraction bits.
using coord = fixed<20, 12, true, TRN, SAT>;
// Position inside the tracker: the estimate may run up to one clamped step
// (1024 px) outside a level before the bounds check stops it, and doubles at
// each level: 16 integer bits hold it (+-32768 px).
using pos = integer<24, true>;
using frac = integer<kPosFrac + 1, false>;        // 0 .. 256 (1 - a needs the 9th bit)
using weight = integer<2 * kPosFrac + 1, false>;  // (256 - a)(256 - b) <= 65,536
using pixel = integer<8, false>;
using inten = integer<12, false>;         // grey * 16
using idiff = integer<13, true>;          // T - J, grey * 16
using grad = integer<13, true>;           // Scharr sum, 32 x grey / px
using gsq = integer<32, false>;           // sum of g^2 over the window
using gcross = integer<33, true>;         // sum of gx gy
using bsum = integer<34, true>;           // sum of (T - J) g
using gnorm = integer<kNormBits, false>;  // normalized diagonal of G
using gnorm_x = integer<kNormBits + 1, true>;
// |b| <= sqrt(gxx) * sqrt(sum (T - J)^2) <= sqrt(gxx) * 15 * 4095 (Cauchy-
// Schwarz on the window's integers): after normalization < 2^11 * 2^16.
using bnorm = integer<29, true>;
using det_t = integer<46, true>;   // gxx' gyy' - gxy'^2 < 2^44 (may dip below 0 by rounding)
using num_t = integer<53, true>;   // gyy' bx' - gxy' by': |.| < 2^50
using step_t = integer<20, true>;  // a step, 8 fraction bits, clamped to +-1024 px
using sad_t = integer<20, false>;  // sum |T - J| <= 225 * 4080

enum status : std::uint8_t {  // same order as golden::vfe::TrackStatus
  kTracked = 0,
  kOutOfBounds = 1,
  kLowTexture = 2,
  kMismatch = 3,
};

// Runtime parameters in raw units (see lk_params_from in ft_track.h).
struct params {
  int max_iterations;  // per level, at most the kernel's MAX_ITER
  int eps2;            // stop when step_x^2 + step_y^2 <= eps2 (raw, 16 fraction bits)
  int min_eig2;        // low texture when 2 * lambda_min(G) < min_eig2 (raw G units)
  int max_sad;         // mismatch when sum |T - J| > max_sad (raw); 0 = off
};

// Bilinear sampling position: integer part and the two 8-bit fractions.
struct sample {
  int ix, iy;
  weight w00, w01, w10, w11;
};

NAVION_INLINE sample sample_at(const pos& x, const pos& y) {
  sample s;
  s.ix = static_cast<int>((x >> kPosFrac).to_int64());
  s.iy = static_cast<int>((y >> kPosFrac).to_int64());
  // The fraction bits read as unsigned (a slice of a signed value is signed).
  const frac a = integer<kPosFrac, false>(x.template slc<kPosFrac>(0));
  const frac b = integer<kPosFrac, false>(y.template slc<kPosFrac>(0));
  const frac one = frac(1 << kPosFrac);
  const frac na = frac(one - a);
  const frac nb = frac(one - b);
  s.w00 = weight(na * nb);
  s.w01 = weight(a * nb);
  s.w10 = weight(na * b);
  s.w11 = weight(a * b);
  return s;
}

// The window of side WIN at (ix, iy) plus the bilinear neighbour column and
// row lie inside a level of lrows x lcols (the golden bounds rule).
template <int WIN>
NAVION_INLINE bool inside(const sample& s, int lrows, int lcols) {
  return s.ix >= 0 && s.iy >= 0 && s.ix + WIN < lcols && s.iy + WIN < lrows;
}

// Bilinear intensity at 4 fraction bits, rounded: sum w p <= 2^16 * 255.
NAVION_INLINE inten interp_pixel(const sample& s, const pixel& p00, const pixel& p01,
                                 const pixel& p10, const pixel& p11) {
  using acc = integer<25, false>;
  const acc sum = acc(acc(s.w00 * p00) + acc(s.w01 * p01) + acc(s.w10 * p10) + acc(s.w11 * p11) +
                      acc(1 << (2 * kPosFrac - kIntFrac - 1)));
  return inten(sum >> (2 * kPosFrac - kIntFrac));
}

// Bilinear gradient, rounded back to the Scharr grid: |sum w g| <= 2^16 * 4080.
NAVION_INLINE grad interp_grad(const sample& s, const grad& g00, const grad& g01, const grad& g10,
                               const grad& g11) {
  using acc = integer<30, true>;
  const acc sum = acc(acc(s.w00 * g00) + acc(s.w01 * g01) + acc(s.w10 * g10) + acc(s.w11 * g11) +
                      acc(1 << (2 * kPosFrac - 1)));
  return grad(sum >> (2 * kPosFrac));
}

// Pixel (r, c) of pyramid level `level`: level 0 from the compressed frame
// buffer, levels 1 and 2 8-bit (ft_pyramid.h).
template <int ROWS, int COLS>
NAVION_INLINE pixel level_pixel(const fc::word l0[], const std::uint8_t l1[],
                                const std::uint8_t l2[], int level, int r, int c) {
  if (level == 0) return fc::read_pixel<ROWS, COLS>(l0, r, c);
  if (level == 1) return pixel(l1[r * (COLS / 2) + c]);
  return pixel(l2[r * (COLS / 4) + c]);
}

// Reflect (101) an index that is at most one outside [0, n).
NAVION_INLINE int reflect1(int i, int n) { return i < 0 ? 1 : (i >= n ? n - 2 : i); }

// Clamp an index into [0, n) (the smoothing of level 0 replicates the border).
NAVION_INLINE int clamp_index(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }

// Level 0 is tracked through a 3 x 3 binomial smoothing ([1 2 1] / 4 both
// ways, rounded to 8 bits, borders replicated) of the decompressed frame
// buffer: the 1-bit blocks of the compression have edges on a fixed 4-pixel
// grid that does not move with the scene, and their steps pull the
// Gauss-Newton estimate towards the grid; smoothing spreads each step over
// three pixels. Measured on the 60 s easy sequences with FT alone in C-sim:
// 0.154 -> 0.094 % (seed 3), 0.095 -> 0.060 % (seed 5); a 5 x 5 binomial
// (0.093 %) gains nothing more, a 2 x 2 box (0.130 %) less
// (docs/kernels/lk_track.md). In the passes below the smoothing is one more
// streaming stage in front of the pixel logic: two line buffers of raw
// pixels give the vertical sums (10 bits: 4 x 255), two registers the
// horizontal taps (12 bits: 16 x 255), one row and column behind the read.
inline constexpr int kSmoothBorder = 1;  // raw pixels on each side of a smoothed one
using vsum = integer<10, false>;         // p(i - 2) + 2 p(i - 1) + p(i) <= 1020

NAVION_INLINE vsum smooth_column(const pixel& up2, const pixel& up, const pixel& p) {
  return vsum(up2 + vsum(up + up) + p);
}

NAVION_INLINE pixel smooth_row(const vsum& v2, const vsum& v1, const vsum& v) {
  using hsum = integer<12, false>;  // <= 4080
  const hsum h = hsum(v2 + hsum(v1 + v1) + v + hsum(8));
  return pixel(h >> 4);
}

// One raw pixel of a pass's stream into the smoothing stage. sa / sb hold raw
// rows ri - 1 / ri - 2 (one read and one write each per pixel), v1 / v2 the
// vertical sums at raw columns rj - 1 / rj - 2, (ri, rj) the raw position in
// rows of `side` pixels. Returns whether a pixel comes out in `out`: without
// smoothing every raw pixel itself, with it the smoothed pixel one row and
// column behind the read, from raw row and column 2 on.
NAVION_INLINE bool smooth_step(const pixel& raw, bool smooth, int side, pixel sa[], pixel sb[],
                               vsum& v1, vsum& v2, int& ri, int& rj, pixel& out) {
  const pixel rup = ri > 0 ? pixel(sa[rj]) : pixel(0);
  const pixel rup2 = ri > 1 ? pixel(sb[rj]) : pixel(0);
  sb[rj] = rup;
  sa[rj] = raw;
  const vsum v = smooth_column(rup2, rup, raw);
  const bool valid = !smooth || (ri >= 2 && rj >= 2);
  out = smooth ? smooth_row(v2, v1, v) : raw;
  v2 = v1;
  v1 = v;
  ++rj;
  if (rj == side) {
    rj = 0;
    ++ri;
  }
  return valid;
}

// The template of one level: per window pixel its intensity and gradients at
// the bilinear position of the previous frame, three local memories (one
// read each per pixel of a tracking pass).
template <int WIN>
struct tmpl_ref {
  inten* t;
  grad* gx;
  grad* gy;
};

// G summed over the template window.
struct gmatrix {
  gsq gxx;
  gcross gxy;
  gsq gyy;
};

// One pass over the (WIN + 3)^2 pixels around the window (one row and column
// beyond each side for the Scharr taps), in raster order, one pixel read per
// iteration: two patch line buffers and a 3 x 3 tap register window give the
// Scharr gradients of the (WIN + 1)^2 integer positions the bilinear samples
// need, one per iteration two rows and columns behind the read; a line buffer
// of the previous gradient row and two registers give each window pixel its
// 2 x 2 gradients and pixels one row and column later, so the template entry
// of window pixel (i - 3, j - 3) is written at patch pixel (i, j).
//
// At level 0 the patch is smoothed on the way in (see kSmoothBorder): the
// stream covers (P + 2)^2 raw pixels at replicated-border positions, and the
// pixel logic advances on each smoothed pixel, (P)^2 of them in raster order.
template <int ROWS, int COLS, int WIN>
gmatrix load_template(const fc::word l0[], const std::uint8_t l1[], const std::uint8_t l2[],
                      int level, const sample& s, const tmpl_ref<WIN>& w) {
  constexpr int P = WIN + 3;  // patch side
  constexpr int E = P + 2 * kSmoothBorder;
  const int lrows = ROWS >> level;
  const int lcols = COLS >> level;
  const bool smooth = level == 0;
  const int side = smooth ? E : P;
  const int count = smooth ? E * E : P * P;
  using gpair = integer<26, false>;  // qx at [12:0], qy at [25:13]
  pixel sa[E];                       // raw row ri - 1 (level 0)
  pixel sb[E];                       // raw row ri - 2
  vsum v1 = 0, v2 = 0;               // vertical sums at raw columns rj - 1, rj - 2
  int ri = 0, rj = 0;
  pixel la[P];        // patch row i - 1
  pixel lb[P];        // patch row i - 2
  gpair lq[WIN + 1];  // gradient row gi - 1
  // Taps of rows i - 2 (a), i - 1 (b), i (c) at columns j - 2 (0), j - 1 (1).
  pixel a0 = 0, a1 = 0, b0 = 0, b1 = 0, c0 = 0, c1 = 0;
  grad qxl = 0, qyl = 0, qxul = 0, qyul = 0;  // gradients at (gi, gj - 1), (gi - 1, gj - 1)
  gsq axx = 0;
  gcross axy = 0;
  gsq ayy = 0;
  int i = 0, j = 0, k = 0;
tmpl_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < count; ++n) {
    const int r =
        smooth ? clamp_index(s.iy - 1 - kSmoothBorder + ri, lrows) : reflect1(s.iy - 1 + ri, lrows);
    const int c =
        smooth ? clamp_index(s.ix - 1 - kSmoothBorder + rj, lcols) : reflect1(s.ix - 1 + rj, lcols);
    const pixel raw = level_pixel<ROWS, COLS>(l0, l1, l2, level, r, c);
    pixel p = 0;
    if (!smooth_step(raw, smooth, side, sa, sb, v1, v2, ri, rj, p)) continue;
    const pixel up = i > 0 ? pixel(la[j]) : pixel(0);
    const pixel up2 = i > 1 ? pixel(lb[j]) : pixel(0);
    lb[j] = up;
    la[j] = p;
    if (i >= 2 && j >= 2) {
      // Scharr sums at grid (i - 2, j - 2): columns j - 2 / j, rows i - 2 / i.
      using t3 = integer<10, false>;    // 3 p <= 765
      using side = integer<12, false>;  // 3 p + 10 q + 3 r <= 4080
      const side lx =
          side(t3(a0 * pixel(3)) + side(b0 * integer<4, false>(10)) + t3(c0 * pixel(3)));
      const side rx =
          side(t3(up2 * pixel(3)) + side(up * integer<4, false>(10)) + t3(p * pixel(3)));
      const side ty =
          side(t3(a0 * pixel(3)) + side(a1 * integer<4, false>(10)) + t3(up2 * pixel(3)));
      const side by = side(t3(c0 * pixel(3)) + side(c1 * integer<4, false>(10)) + t3(p * pixel(3)));
      const grad qx = grad(rx - lx);
      const grad qy = grad(by - ty);
      const int gj = j - 2;
      const gpair above = i >= 3 ? gpair(lq[gj]) : gpair(0);
      gpair cur = 0;
      cur.set_slc(0, qx);
      cur.set_slc(13, qy);
      lq[gj] = cur;
      const grad qxu = grad(above.template slc<13>(0));
      const grad qyu = grad(above.template slc<13>(13));
      if (i >= 3 && j >= 3) {
        // Window pixel (i - 3, j - 3): patch (i - 2 .. i - 1, j - 2 .. j - 1),
        // gradients (gi - 1 .. gi, gj - 1 .. gj).
        const inten t = interp_pixel(s, a0, a1, b0, b1);
        const grad dx = interp_grad(s, qxul, qxu, qxl, qx);
        const grad dy = interp_grad(s, qyul, qyu, qyl, qy);
        w.t[k] = t;
        w.gx[k] = dx;
        w.gy[k] = dy;
        ++k;
        axx = gsq(axx + dx * dx);
        axy = gcross(axy + dx * dy);
        ayy = gsq(ayy + dy * dy);
      }
      qxul = qxu;
      qyul = qyu;
      qxl = qx;
      qyl = qy;
    }
    a0 = a1;
    a1 = up2;
    b0 = b1;
    b1 = up;
    c0 = c1;
    c1 = p;
    ++j;
    if (j == P) {
      j = 0;
      ++i;
    }
  }
  return {axx, axy, ayy};
}

// G normalized: the shift that brings max(gxx, gyy) below 2^24, the shifted
// entries, det, and whether the window has enough texture.
struct solver {
  int shift;
  gnorm a, c;  // gxx', gyy'
  gnorm_x b;   // gxy'
  det_t det;
  bool textured;
};

NAVION_INLINE solver make_solver(const gsq& gxx, const gcross& gxy, const gsq& gyy, int min_eig2) {
  solver s;
  const gsq m = gxx > gyy ? gxx : gyy;
  int sh = 0;
norm_shift:
  NAVION_UNROLL_FULL
  for (int k = 0; k < 32 - kNormBits; ++k)
    if ((m >> (kNormBits + k)) != gsq(0)) sh = k + 1;
  s.shift = sh;
  s.a = gnorm(gxx >> sh);
  s.c = gnorm(gyy >> sh);
  s.b = gnorm_x(gxy >> sh);
  s.det = det_t(s.a * s.c - s.b * s.b);
  // 2 lambda_min = (a + c) - sqrt((a - c)^2 + 4 b^2); (a + c)^2 < 2^46, the
  // radicand is kept in 48 bits for the rounding slack of the shifted b.
  using rad_t = integer<2 * kNormBits + 4, false>;
  const integer<kNormBits + 2, true> d = s.a - s.c;
  const rad_t rad = rad_t(rad_t(d * d) + rad_t(rad_t(s.b * s.b) << 2));
  const integer<kNormBits + 3, false> root = st::isqrt_round<2 * kNormBits + 4>(rad);
  const integer<kNormBits + 1, false> tr = s.a + s.c;
  const integer<kNormBits + 4, true> lam2 = tr - root;
  const integer<40, true> lam2_full = integer<40, true>(lam2) << sh;
  s.textured = s.det > det_t(0) && lam2_full >= integer<40, true>(min_eig2);
  return s;
}

// Gauss-Newton step (8 fraction bits) from b: 2 adj(G) b / det in pixels,
// that is (adj(G') b' << 9) / det', rounded to nearest, clamped to +-1024 px.
NAVION_INLINE step_t solve_step(const solver& s, const bsum& b1, const bsum& b2, bool second) {
  const bnorm x = bnorm(b1 >> s.shift);
  const bnorm y = bnorm(b2 >> s.shift);
  // second == false: x component gyy' bx - gxy' by; true: y: gxx' by - gxy' bx.
  const num_t num = second ? num_t(s.a * y - s.b * x) : num_t(s.c * x - s.b * y);
  // |num| < 2^50, so num << 9 plus half of det fits 61 bits; a 61-bit
  // dividend keeps the divider's own intermediates at 64 bits.
  using wide = integer<61, true>;
  const wide scaled = wide(num) << (kPosFrac + 1);
  const wide half = wide(s.det >> 1);
  const wide rounded = scaled >= wide(0) ? wide(scaled + half) : wide(scaled - half);
  // Quotient truncated toward zero and clamped, |rounded| / det on magnitudes
  // (callers divide only when det > 0): a quotient of 2^19 or more clamps
  // anyway, so one compare decides that and 19 restoring steps give the
  // rest (a divider of the full 61 bits would take 62 cycles).
  constexpr int QB = 19;             // 2^19 > 1024 << 8
  using mag_t = integer<61, false>;  // |rounded| <= 2^60
  using rem_t = integer<66, false>;  // det << 19 < 2^65
  using qmag_t = integer<QB, false>;
  const bool neg = rounded < wide(0);
  const mag_t a = neg ? mag_t(-rounded) : mag_t(rounded);
  const rem_t d = rem_t(s.det);
  const qmag_t lim = qmag_t(1024 << kPosFrac);
  qmag_t m = lim;
  if (rem_t(a) < rem_t(d << QB)) {
    rem_t rem = rem_t(a);
    qmag_t qa = 0;
  div_steps:
    NAVION_UNROLL_FULL
    for (int k = QB - 1; k >= 0; --k) {
      const rem_t t = rem_t(d << k);
      if (rem >= t) {
        rem = rem_t(rem - t);
        qa.set_slc(k, integer<1, false>(1));
      }
    }
    if (qa < lim) m = qa;
  }
  return neg ? step_t(-m) : step_t(m);
}

}  // namespace lk

}  // namespace navion::kernels

NAVION_KERNEL_END
