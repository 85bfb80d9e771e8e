// UR: undistort and rectify (paper section 2.1) in fixed point. For every
// pixel of the rectified frame, the raw-frame position it comes from is
// interpolated from a coarse remap grid, and the raw frame (read from its
// compressed frame buffer) is sampled bilinearly there, as golden's
// remap_bilinear (golden/vfe/src/rectify.cpp) does with its full float
// tables: sources outside the frame give 0, the result is rounded to nearest.
//
// Remap grid: the source position of every (2^G)-th rectified pixel in both
// directions, (ROWS / 2^G + 1) x (COLS / 2^G + 1) nodes (61 x 95 = 5,795 at
// G = 3 for 752 x 480), each coordinate 20 bits with 8 fraction bits. It
// replaces a full table of 360,960 entries: 232 kbit instead of 12.3 Mbit.
// The lens map is smooth, so bilinear interpolation between nodes 8 pixels
// apart stays within a few hundredths of a pixel of the exact map
// (measured in hls_undistort_rectify_test). The grid comes from the golden
// tables (make_remap_table on a frame one pixel larger, so the last node
// row and column exist); ur::to_node converts.
//
// Streaming structure: one rectified pixel per iteration in raster order; the
// four nodes around the pixel (registers, each node read once per pixel row
// that uses it, ahead of its cell) give its source position by the bilinear
// weights (r mod 2^G, c mod 2^G), small products; four source pixels are read
// per output pixel (a 2x2 neighbourhood of the compressed frame: up to four
// block words, one read of the frame port each).
#pragma once

#include <cmath>
#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/kernels/frame_compress.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace ur {

inline constexpr int kNodeFrac = 8;  // node coordinates at 1/256 px
// A node coordinate: 12 integer bits (+-2048 px covers sources well outside
// a 752-pixel frame, which the lens map reaches near the corners).
using node = integer<20, true>;
// Sample fraction: 6 bits (1/64 px); a bilinear weight product then has 12
// fraction bits and the 8-bit result at most 255 * 2^12 before rounding.
inline constexpr int kSampleFrac = 6;
using sfrac = integer<kSampleFrac + 1, false>;
using sweight = integer<2 * kSampleFrac + 1, false>;  // <= 4096

#if !defined(NAVION_SYNTHESIS)
// Host-side: a source coordinate in pixels to a node value (rounded).
inline node to_node(double px) {
  return node(static_cast<long long>(std::llround(px * (1 << kNodeFrac))));
}
#endif

template <int ROWS, int COLS, int G>
struct grid_dims {
  static_assert(ROWS % (1 << G) == 0 && COLS % (1 << G) == 0,
                "frame sides are whole numbers of grid cells");
  static constexpr int kRows = ROWS / (1 << G) + 1;
  static constexpr int kCols = COLS / (1 << G) + 1;
  static constexpr int kNodes = kRows * kCols;
};

}  // namespace ur

// Rectifies the compressed ROWS x COLS frame `src` into the 8-bit raster
// frame `out` through the remap grid (map_x, map_y: nodes in raster order).
template <int ROWS, int COLS, int G>
void undistort_rectify(const fc::word src[fc::grid<ROWS, COLS>::kBlocks],
                       const ur::node map_x[ur::grid_dims<ROWS, COLS, G>::kNodes],
                       const ur::node map_y[ur::grid_dims<ROWS, COLS, G>::kNodes],
                       std::uint8_t out[ROWS * COLS]) {
  using namespace ur;
  static_assert(G >= 3, "the node prefetch uses five pixels of a cell");
  constexpr int NC = grid_dims<ROWS, COLS, G>::kCols;
  constexpr int CELL = 1 << G;
  constexpr int LAST_CELL = COLS / CELL - 1;
  // Interpolated source position: nodes (8 fraction bits) times weights
  // summing to 2^(2G): |.| <= 2^11 * 2^(8 + 2G), 12 + 8 + 2G bits signed.
  using pacc = integer<12 + kNodeFrac + 2 * G, true>;
  using wg = integer<G + 1, false>;                     // 0 .. 2^G
  using acc = integer<8 + 2 * kSampleFrac + 1, false>;  // sum w p <= 4096 * 255
  // The four nodes of the current cell (x, y each): top row gc, gc + 1 and
  // bottom row gc, gc + 1. The node column the next cell adds is read during
  // this cell (top at pixel 1 of the cell, bottom at pixel 2), and the four
  // nodes the next pixel row starts with during the row's last cell (pixels
  // 1 to 4), so each map port gives one read per pixel at most.
  node x00 = 0, x01 = 0, x10 = 0, x11 = 0, y00 = 0, y01 = 0, y10 = 0, y11 = 0;
  node nxt = 0, nxb = 0, nyt = 0, nyb = 0;  // next cell's new column
  // Start of the next row; before the loop, of row 0.
  node sx00 = map_x[0], sx01 = map_x[1], sx10 = map_x[NC], sx11 = map_x[NC + 1];
  node sy00 = map_y[0], sy01 = map_y[1], sy10 = map_y[NC], sy11 = map_y[NC + 1];
  int r = 0, c = 0;
  int row_base = 0;  // node index of the grid row above the current pixel row
  int oaddr = 0;
ur_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < ROWS * COLS; ++n) {
    const int gc = c >> G;
    const int sub = c & (CELL - 1);
    if (c == 0) {
      x00 = sx00;
      x01 = sx01;
      x10 = sx10;
      x11 = sx11;
      y00 = sy00;
      y01 = sy01;
      y10 = sy10;
      y11 = sy11;
    } else if (sub == 0) {
      x00 = x01;
      x01 = nxt;
      x10 = x11;
      x11 = nxb;
      y00 = y01;
      y01 = nyt;
      y10 = y11;
      y11 = nyb;
    }
    // Node prefetch: one address per pixel.
    const bool last_cell = gc == LAST_CELL;
    const int next_base = row_base + (((r + 1) & (CELL - 1)) == 0 ? NC : 0);
    int addr = 0;
    bool fetch = false;
    if (!last_cell) {
      addr = row_base + gc + 2 + (sub == 2 ? NC : 0);
      fetch = sub == 1 || sub == 2;
    } else {
      addr = next_base + (sub >= 3 ? NC : 0) + ((sub & 1) == 0 ? 1 : 0);
      fetch = sub >= 1 && sub <= 4 && r < ROWS - 1;
    }
    if (fetch) {
      const node vx = map_x[addr];
      const node vy = map_y[addr];
      if (!last_cell) {
        if (sub == 1) {
          nxt = vx;
          nyt = vy;
        } else {
          nxb = vx;
          nyb = vy;
        }
      } else if (sub == 1) {
        sx00 = vx;
        sy00 = vy;
      } else if (sub == 2) {
        sx01 = vx;
        sy01 = vy;
      } else if (sub == 3) {
        sx10 = vx;
        sy10 = vy;
      } else {
        sx11 = vx;
        sy11 = vy;
      }
    }
    const wg fy = wg(r & (CELL - 1));
    const wg fx = wg(sub);
    const wg ny = wg(wg(CELL) - fy);
    const wg nx = wg(wg(CELL) - fx);
    const integer<2 * G + 2, false> w00 = ny * nx, w01 = ny * fx, w10 = fy * nx, w11 = fy * fx;
    const pacc sx = pacc(pacc(x00 * w00) + pacc(x01 * w01) + pacc(x10 * w10) + pacc(x11 * w11));
    const pacc sy = pacc(pacc(y00 * w00) + pacc(y01 * w01) + pacc(y10 * w10) + pacc(y11 * w11));
    // Source position at kSampleFrac fraction bits (truncated, as the golden
    // float-to-int conversion of a non-negative position).
    constexpr int drop = kNodeFrac + 2 * G - kSampleFrac;
    const pacc qx = sx >> drop;
    const pacc qy = sy >> drop;
    const pacc lim_x = pacc(pacc(COLS - 1) << kSampleFrac);
    const pacc lim_y = pacc(pacc(ROWS - 1) << kSampleFrac);
    std::uint8_t v = 0;
    // sx >= 0 (not qx) so that -1/64 < x < 0 is outside, as in golden.
    if (sx >= pacc(0) && sy >= pacc(0) && qx <= lim_x && qy <= lim_y) {
      int ix = static_cast<int>((qx >> kSampleFrac).to_int64());
      int iy = static_cast<int>((qy >> kSampleFrac).to_int64());
      sfrac a = sfrac(integer<kSampleFrac, false>(qx.template slc<kSampleFrac>(0)));
      sfrac b = sfrac(integer<kSampleFrac, false>(qy.template slc<kSampleFrac>(0)));
      // The last column / row samples with its left / upper neighbour.
      if (ix > COLS - 2) {
        ix = COLS - 2;
        a = sfrac(1 << kSampleFrac);
      }
      if (iy > ROWS - 2) {
        iy = ROWS - 2;
        b = sfrac(1 << kSampleFrac);
      }
      const sfrac na = sfrac(sfrac(1 << kSampleFrac) - a);
      const sfrac nb = sfrac(sfrac(1 << kSampleFrac) - b);
      const fc::pixel p00 = fc::read_pixel<ROWS, COLS>(src, iy, ix);
      const fc::pixel p01 = fc::read_pixel<ROWS, COLS>(src, iy, ix + 1);
      const fc::pixel p10 = fc::read_pixel<ROWS, COLS>(src, iy + 1, ix);
      const fc::pixel p11 = fc::read_pixel<ROWS, COLS>(src, iy + 1, ix + 1);
      const acc sum = acc(acc(sweight(na * nb) * p00) + acc(sweight(a * nb) * p01) +
                          acc(sweight(na * b) * p10) + acc(sweight(a * b) * p11) +
                          acc(1 << (2 * kSampleFrac - 1)));
      v = static_cast<std::uint8_t>((sum >> (2 * kSampleFrac)).to_int64());
    }
    out[oaddr] = v;
    ++oaddr;
    ++c;
    if (c == COLS) {
      c = 0;
      ++r;
      if ((r & (CELL - 1)) == 0) row_base += NC;
    }
  }
}

}  // namespace navion::kernels

NAVION_KERNEL_END
