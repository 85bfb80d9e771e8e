// Shi-Tomasi corner score: the minimum eigenvalue of the 3x3-summed
// structure tensor of 3x3 Sobel gradients, in exact integer arithmetic,
// streamed one pixel per iteration through line buffers.
//
// Per pixel (r, c), with Sobel gradients gx = [-1 0 1; -2 0 2; -1 0 1] * I
// and gy = its transpose, and sums over the 3x3 block around (r, c):
//   A = sum gx^2,  B = sum gx*gy,  C = sum gy^2,
//   lambda_min = (A + C)/2 - sqrt(((A - C)/2)^2 + B^2).
// The kernel computes 2*lambda_min = (A + C) - round(sqrt((A - C)^2 + 4 B^2))
// with every intermediate exact, so the only rounding is the square root's
// (to nearest): the output is within 1/4 of the exact lambda_min.
//
// Relation to OpenCV: cv::cornerMinEigenVal(I, dst, 3, 3) on an 8-bit image
// scales the gradients by 1/(4 * 3 * 255) and returns
// lambda_min / (4 * 3 * 255)^2 in float, with BORDER_REFLECT_101 applied both
// to the image (Sobel) and to the products (box filter). The kernel uses the
// same border rule at both stages (row -1 reads row 1, row ROWS reads row
// ROWS - 2, columns alike), so it matches OpenCV at every pixel, the frame
// border included.
//
// Stream structure. One loop of (ROWS + 2) x (COLS + 2) iterations; each
// iteration reads at most one pixel and writes at most one score. Stage 1
// (Sobel) sees input pixel (i, j) and emits the gradient of (i - 1, j - 1);
// stage 2 (structure tensor, eigenvalue) takes that gradient as its input
// (i - 1, j - 1) and emits the score of (i - 2, j - 2). The extra row and
// column at the end of each stage supply the reflected bottom row and right
// column from data already buffered.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace st {

constexpr int bits_for(long long max_value) {
  int b = 0;
  while (b < 62 && (1LL << b) <= max_value) ++b;
  return b;
}

// Widths of the datapath for PIXEL_BITS-bit unsigned pixels, each derived
// from the largest magnitude it must hold.
template <int PIXEL_BITS>
struct widths {
  static constexpr long long kPixelMax = (1LL << PIXEL_BITS) - 1;
  // 1-2-1 smoothing of three pixels: at most 4 * 255 = 1020 (10 bits).
  static constexpr long long kSmoothMax = 4 * kPixelMax;
  // |gx|, |gy| <= 1020: difference of two smoothed columns, 11 bits signed.
  static constexpr long long kGradMax = kSmoothMax;
  // gx^2 <= 1,040,400: 20 bits unsigned; gx*gy one more for the sign.
  static constexpr long long kSquareMax = kGradMax * kGradMax;
  // Three rows of a column: 3,121,200, 22 bits.
  static constexpr long long kColumnMax = 3 * kSquareMax;
  // The 3x3 block: A, C <= 9,363,600 (24 bits), |B| <= the same.
  static constexpr long long kBoxMax = 9 * kSquareMax;
  // A + C <= 18,727,200: 25 bits. Also the bound of 2 * lambda_min.
  static constexpr long long kTraceMax = 2 * kBoxMax;

  static constexpr int kPixelBits = PIXEL_BITS;
  static constexpr int kSmoothBits = bits_for(kSmoothMax);
  static constexpr int kGradBits = bits_for(kGradMax) + 1;
  static constexpr int kSquareBits = bits_for(kSquareMax);
  static constexpr int kCrossBits = kSquareBits + 1;
  static constexpr int kColumnBits = bits_for(kColumnMax);
  static constexpr int kBoxBits = bits_for(kBoxMax);
  static constexpr int kTraceBits = bits_for(kTraceMax);
  // (A - C)^2 + 4 B^2 <= (A + C)^2, because B^2 <= A*C (Cauchy-Schwarz on
  // the block's gradients): the radicand fits in twice the trace's width,
  // which is also even, as the digit-by-digit square root wants.
  static constexpr int kRadicandBits = 2 * kTraceBits;
  static constexpr int kRootBits = kRadicandBits / 2 + 1;
  // 2 * lambda_min lies in [0, A + C]: the trace's width; one fraction bit
  // carries the halving, so the score is lambda_min itself.
  static constexpr int kScoreBits = kTraceBits;

  using pixel = integer<kPixelBits, false>;
  using smooth = integer<kSmoothBits, false>;
  using grad = integer<kGradBits, true>;
  using square = integer<kSquareBits, false>;
  using cross = integer<kCrossBits, true>;
  using column = integer<kColumnBits, false>;
  using column_cross = integer<kColumnBits + 1, true>;
  using box = integer<kBoxBits, false>;
  using box_cross = integer<kBoxBits + 1, true>;
  using trace = integer<kTraceBits, false>;
  using diff = integer<kBoxBits + 1, true>;
  using radicand = integer<kRadicandBits, false>;
  using root = integer<kRootBits, false>;
  using score = fixed<kScoreBits, kScoreBits - 1, false>;
};

// Square root of an unsigned W-bit integer, rounded to nearest, by the
// restoring digit-by-digit (bit-serial) recurrence: one root bit per step,
// from the top; `rem` is x's prefix minus root^2 and never exceeds 2 * root,
// so W/2 + 2 bits hold it. Unrolled, the W/2 steps become W/2 chained
// compare-subtract stages that the pixel loop's pipeline spreads over cycles.
// The result has W/2 + 1 bits because rounding can carry past W/2 bits.
template <int W>
NAVION_INLINE integer<W / 2 + 1, false> isqrt_round(const integer<W, false>& x) {
  static_assert(W % 2 == 0, "radicand width must be even");
  constexpr int R = W / 2;
  integer<R, false> q = 0;
  integer<R + 2, false> rem = 0;
sqrt_digits:
  NAVION_UNROLL_FULL
  for (int k = R - 1; k >= 0; --k) {
    rem = rem << 2;
    rem.set_slc(0, x.template slc<2>(2 * k));
    integer<R + 2, false> trial = q;
    trial = trial << 2;
    trial.set_slc(0, integer<1, false>(1));
    q = q << 1;
    if (rem >= trial) {
      rem = rem - trial;
      q.set_slc(0, integer<1, false>(1));
    }
  }
  // sqrt(x) >= q + 1/2  <=>  x >= q^2 + q + 1/4  <=>  x - q^2 > q.
  integer<R + 1, false> out = q;
  if (rem > q) out = out + integer<1, false>(1);
  return out;
}

// One column of three values (top, middle, bottom row).
template <class T>
struct column3 {
  T t, m, b;
};

template <class W>
NAVION_INLINE typename W::smooth smooth121(const typename W::pixel& a, const typename W::pixel& b,
                                           const typename W::pixel& c) {
  using S = typename W::smooth;
  return S(S(a) + S(S(b) << 1) + S(c));
}

}  // namespace st

// Score of every pixel of a ROWS x COLS frame, streamed: `sink(score)` is
// called once per pixel, in raster order, from inside the pixel loop (a
// consumer such as FD's non-maximum suppression then needs only line
// buffers, not a score frame).
//
// Held iterations: the loop runs EXTRA iterations more than the stream
// needs, and `hold()` is called first in every iteration; when it returns
// true the iteration leaves the stream untouched (no pixel read, no score)
// and the consumer uses it for work of its own (FD writes out a finished
// band of candidates), still in the one pipelined loop. `hold` must return
// true exactly EXTRA times, and should decide from its own counters (not
// from what the sink computed late in the previous iteration), so that the
// decision is a short recurrence at the start of the pipeline.
template <int ROWS, int COLS, int EXTRA, int PIXEL_BITS = 8, class Hold, class Sink>
void shi_tomasi_stream_held(const std::uint8_t in[ROWS * COLS], Hold& hold, Sink& sink) {
  static_assert(ROWS >= 3 && COLS >= 3, "the 3x3 windows need at least 3 rows and columns");
  using W = st::widths<PIXEL_BITS>;
  using pixel = typename W::pixel;
  using grad = typename W::grad;
  using column = typename W::column;
  using column_cross = typename W::column_cross;
  using box = typename W::box;
  using box_cross = typename W::box_cross;
  using score = typename W::score;

  // Stage 1 line buffers: image rows i-2 and i-1.
  pixel lbp0[COLS];
  pixel lbp1[COLS];
  // Stage 2 line buffers: gradient rows i2-2 and i2-1.
  grad lbx0[COLS];
  grad lbx1[COLS];
  grad lby0[COLS];
  grad lby1[COLS];

  // Stage 1 window: three pixel columns (oldest first).
  st::column3<pixel> p0{0, 0, 0}, p1{0, 0, 0}, p2{0, 0, 0};
  // Stage 2 window: the column sums of gx^2, gx*gy, gy^2 of three columns.
  column sxx0 = 0, sxx1 = 0, sxx2 = 0;
  column_cross sxy0 = 0, sxy1 = 0, sxy2 = 0;
  column syy0 = 0, syy1 = 0, syy2 = 0;

  int i = 0, j = 0;  // stage 1 coordinates; stage 2 runs at (i - 1, j - 1)
  int in_addr = 0;

score_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < (ROWS + 2) * (COLS + 2) + EXTRA; ++n) {
    // Not a `continue`: a skip over the whole body would make every
    // register's next value wait for the body's last block; gating each
    // part keeps the merges local, as without held iterations.
    const bool run = !hold();
    // ---- stage 1: Sobel gradient of pixel (i - 1, j - 1) ----
    bool g_valid = false;
    grad gx = 0, gy = 0;
    if (run && i <= ROWS && j <= COLS) {
      st::column3<pixel> col;
      if (j < COLS) {
        pixel b = 0;
        if (i < ROWS) {
          b = pixel(in[in_addr]);
          ++in_addr;
        }
        // The line buffers take the pixel as read (the reflections below
        // only happen on rows that store nothing), so that no store depends
        // on a line-buffer read of the same bank.
        const pixel fresh = b;
        pixel m = b;
        pixel t = b;
        if (i >= 1) m = lbp1[j];
        if (i >= 2) t = lbp0[j];
        if (i == ROWS) b = t;  // row ROWS reflects to row ROWS - 2
        if (i == 1) t = b;     // row -1 reflects to row 1
        if (i < ROWS) {
          lbp0[j] = m;
          lbp1[j] = fresh;
        }
        col = {t, m, b};
      } else {
        col = p1;  // column COLS reflects to column COLS - 2
      }
      p0 = p1;
      p1 = p2;
      p2 = col;
      if (i >= 1 && j >= 1) {
        // column -1 is column 1
        const bool first = (j == 1);
        const pixel lt = first ? p2.t : p0.t;
        const pixel lm = first ? p2.m : p0.m;
        const pixel lb = first ? p2.b : p0.b;
        const typename W::smooth sl = st::smooth121<W>(lt, lm, lb);
        const typename W::smooth sr = st::smooth121<W>(p2.t, p2.m, p2.b);
        const typename W::smooth st_ = st::smooth121<W>(lt, p1.t, p2.t);
        const typename W::smooth sb = st::smooth121<W>(lb, p1.b, p2.b);
        gx = grad(sr - sl);
        gy = grad(sb - st_);
        g_valid = true;
      }
    }

    // ---- stage 2: structure tensor and eigenvalue of pixel (i - 2, j - 2) ----
    const int i2 = i - 1;
    const int j2 = j - 1;
    if (run && i2 >= 0 && j2 >= 0) {
      if (j2 < COLS) {
        grad bx = gx, by = gy;  // g_valid holds exactly when i2 < ROWS here
        grad mx = bx, my = by, tx = bx, ty = by;
        if (i2 >= 1) {
          mx = lbx1[j2];
          my = lby1[j2];
        }
        if (i2 >= 2) {
          tx = lbx0[j2];
          ty = lby0[j2];
        }
        if (!g_valid) {
          bx = tx;
          by = ty;
        }
        if (i2 == 1) {
          tx = bx;
          ty = by;
        }
        if (g_valid) {
          // bx, by equal gx, gy here (no reflection when g_valid).
          lbx0[j2] = mx;
          lbx1[j2] = gx;
          lby0[j2] = my;
          lby1[j2] = gy;
        }
        sxx0 = sxx1;
        sxx1 = sxx2;
        sxx2 = column(typename W::square(tx * tx) + typename W::square(mx * mx) +
                      typename W::square(bx * bx));
        sxy0 = sxy1;
        sxy1 = sxy2;
        sxy2 = column_cross(typename W::cross(tx * ty) + typename W::cross(mx * my) +
                            typename W::cross(bx * by));
        syy0 = syy1;
        syy1 = syy2;
        syy2 = column(typename W::square(ty * ty) + typename W::square(my * my) +
                      typename W::square(by * by));
      } else {
        // column COLS reflects to column COLS - 2
        const column rxx = sxx1;
        const column_cross rxy = sxy1;
        const column ryy = syy1;
        sxx0 = sxx1;
        sxx1 = sxx2;
        sxx2 = rxx;
        sxy0 = sxy1;
        sxy1 = sxy2;
        sxy2 = rxy;
        syy0 = syy1;
        syy1 = syy2;
        syy2 = ryy;
      }
      if (i2 >= 1 && j2 >= 1) {
        const bool first = (j2 == 1);  // column -1 is column 1
        const box a = box((first ? sxx2 : sxx0) + sxx1 + sxx2);
        const box_cross b = box_cross((first ? sxy2 : sxy0) + sxy1 + sxy2);
        const box c = box((first ? syy2 : syy0) + syy1 + syy2);
        const typename W::trace tr = typename W::trace(a + c);
        const typename W::diff d = typename W::diff(a - c);
        const typename W::radicand dd = typename W::radicand(d * d);
        const typename W::radicand bb = typename W::radicand(b * b);
        const typename W::radicand rad = typename W::radicand(dd + (bb << 2));
        const typename W::root q = st::isqrt_round<W::kRadicandBits>(rad);
        const score s = score::from_raw(typename W::trace(tr - q).raw());
        sink(s);
      }
    }

    // Selects, not an if (run): the counters' next values must not wait for
    // the predicate of the body's last block.
    const bool wrap = j == COLS + 1;
    const int j_next = wrap ? 0 : j + 1;
    const int i_next = wrap ? i + 1 : i;
    j = run ? j_next : j;
    i = run ? i_next : i;
  }
}

// The stream without held iterations.
template <int ROWS, int COLS, int PIXEL_BITS = 8, class Sink>
void shi_tomasi_stream(const std::uint8_t in[ROWS * COLS], Sink& sink) {
  auto never = [] { return false; };
  shi_tomasi_stream_held<ROWS, COLS, 0, PIXEL_BITS>(in, never, sink);
}

// Score of every pixel of a ROWS x COLS frame (raster order in and out);
// returns the largest score, which a detector's quality threshold is
// relative to.
template <int ROWS, int COLS, int PIXEL_BITS = 8>
typename st::widths<PIXEL_BITS>::score shi_tomasi_score(
    const std::uint8_t in[ROWS * COLS], typename st::widths<PIXEL_BITS>::score out[ROWS * COLS]) {
  using score = typename st::widths<PIXEL_BITS>::score;
  score best = 0;
  int out_addr = 0;
  auto to_frame = [&](const score& s) {
    out[out_addr] = s;
    ++out_addr;
    if (s > best) best = s;
  };
  shi_tomasi_stream<ROWS, COLS, PIXEL_BITS>(in, to_frame);
  return best;
}

}  // namespace navion::kernels

NAVION_KERNEL_END
