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
#include "navion/fc/fc_compress.h"
#include "navion/fc/fc_decompress.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace ur {

inline constexpr int kNodeFrac = 8;  // node coordinates at 1/256 px
// A node coordinate: 12 integer bits (+-2048 px covers sources well outside
// a 752-pixel frame, which the lens map reaches near the corners).
using node_v = integer<20, true>;
// A node as stored in the grid and read through the kernel's ports: the
// 20-bit value sign-extended to 32 bits, one word per node (a 20-bit object
// occupies three bytes, which a port serves as three byte reads).
using node = integer<32, true>;
// Sample fraction: 6 bits (1/64 px); a bilinear weight product then has 12
// fraction bits and the 8-bit result at most 255 * 2^12 before rounding.
inline constexpr int kSampleFrac = 6;
using sfrac = integer<kSampleFrac + 1, false>;
using sweight = integer<2 * kSampleFrac + 1, false>;  // <= 4096

#if !defined(NAVION_SYNTHESIS)
// Host-side: a source coordinate in pixels to a node value (rounded).
inline node to_node(double px) {
  return node(node_v(static_cast<long long>(std::llround(px * (1 << kNodeFrac)))));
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

namespace ur {

// Band cache of the source frame (the fast path): the last kBand block rows
// read from the compressed frame buffer, in four banks by the parity of the
// block row and the block column, so that the up to four block words of a
// 2 x 2 neighbourhood are in four different banks (or the same word twice).
// 16 block rows = 64 pixel rows: the EuRoC lens needs 13 (measured in
// hls_undistort_rectify_test); 16 x 188 words x 26 bits = 78 kbit at 752.
inline constexpr int kBand = 16;

struct band_ref {
  std::uint32_t* b00;  // even block row, even block column
  std::uint32_t* b01;  // even row, odd column
  std::uint32_t* b10;
  std::uint32_t* b11;
  const std::uint8_t* fill;  // per cell row: last block row to hold by its end
};

}  // namespace ur

// One pass over the rectified frame. BANDED: the source words come from the
// band cache, which the same loop fills one word per iteration (one read of
// the frame port) ahead of the cell row that needs it; otherwise each pixel
// reads its four block words from the frame port. COMPRESS: each pixel goes
// into FC's streaming compressor, which writes `words` (the rectified frame
// compressed, as compress_frame of `out` would), and `out` is not written.
template <int ROWS, int COLS, int G, bool BANDED, bool COMPRESS>
void ur_stream(const fc::word src[fc::grid<ROWS, COLS>::kBlocks],
               const ur::node map_x[ur::grid_dims<ROWS, COLS, G>::kNodes],
               const ur::node map_y[ur::grid_dims<ROWS, COLS, G>::kNodes],
               std::uint8_t out[ROWS * COLS], fc::word words[fc::grid<ROWS, COLS>::kBlocks],
               const ur::band_ref& band, int fill_row, int fill_addr) {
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
  node_v x00 = 0, x01 = 0, x10 = 0, x11 = 0, y00 = 0, y01 = 0, y10 = 0, y11 = 0;
  node_v nxt = 0, nxb = 0, nyt = 0, nyb = 0;  // next cell's new column
  // Start of the next row; before the loop, of row 0.
  node_v sx00 = node_v(map_x[0]), sx01 = node_v(map_x[1]), sx10 = node_v(map_x[NC]),
         sx11 = node_v(map_x[NC + 1]);
  node_v sy00 = node_v(map_y[0]), sy01 = node_v(map_y[1]), sy10 = node_v(map_y[NC]),
         sy11 = node_v(map_y[NC + 1]);
  constexpr int BC = fc::grid<ROWS, COLS>::kBlockCols;
  int fill_col = 0;  // fill_row, fill_addr: the next word to load (after the preload)
  int r = 0, c = 0;
  int row_base = 0;           // node index of the grid row above the current pixel row
  fc::compressor<COLS> comp;  // COMPRESS only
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
    // One read of each map port per pixel (address 0 when nothing is due),
    // its value steered into the register it is for.
    const node_v vx = node_v(map_x[fetch ? addr : 0]);
    const node_v vy = node_v(map_y[fetch ? addr : 0]);
    const bool to_t = fetch && !last_cell && sub == 1;
    const bool to_b = fetch && !last_cell && sub == 2;
    const bool to_s00 = fetch && last_cell && sub == 1;
    const bool to_s01 = fetch && last_cell && sub == 2;
    const bool to_s10 = fetch && last_cell && sub == 3;
    const bool to_s11 = fetch && last_cell && sub == 4;
    nxt = to_t ? node_v(vx) : node_v(nxt);
    nyt = to_t ? node_v(vy) : node_v(nyt);
    nxb = to_b ? node_v(vx) : node_v(nxb);
    nyb = to_b ? node_v(vy) : node_v(nyb);
    sx00 = to_s00 ? node_v(vx) : node_v(sx00);
    sy00 = to_s00 ? node_v(vy) : node_v(sy00);
    sx01 = to_s01 ? node_v(vx) : node_v(sx01);
    sy01 = to_s01 ? node_v(vy) : node_v(sy01);
    sx10 = to_s10 ? node_v(vx) : node_v(sx10);
    sy10 = to_s10 ? node_v(vy) : node_v(sy10);
    sx11 = to_s11 ? node_v(vx) : node_v(sx11);
    sy11 = to_s11 ? node_v(vy) : node_v(sy11);
    if constexpr (BANDED) {
      // Fill: the next word in raster order of block rows, while the block
      // row is at most this cell row's fill target.
      if (fill_row <= int(band.fill[(r >> G) + 1])) {
        const auto wv = static_cast<std::uint32_t>(src[fill_addr].to_int64());
        const int ba = ((fill_row >> 1) & (ur::kBand / 2 - 1)) * (BC / 2) + (fill_col >> 1);
        if ((fill_row & 1) == 0) {
          if ((fill_col & 1) == 0)
            band.b00[ba] = wv;
          else
            band.b01[ba] = wv;
        } else if ((fill_col & 1) == 0) {
          band.b10[ba] = wv;
        } else {
          band.b11[ba] = wv;
        }
        ++fill_addr;
        ++fill_col;
        if (fill_col == BC) {
          fill_col = 0;
          ++fill_row;
        }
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
      fc::pixel p00, p01, p10, p11;
      if constexpr (BANDED) {
        const int br0 = iy >> 2, br1 = (iy + 1) >> 2, bc0 = ix >> 2, bc1 = (ix + 1) >> 2;
        const bool ro = (br0 & 1) != 0, co = (bc0 & 1) != 0;
        const int row_e = ro ? br1 : br0, row_o = ro ? br0 : br1;
        const int col_e = co ? bc1 : bc0, col_o = co ? bc0 : bc1;
        constexpr int BM = ur::kBand / 2 - 1;
        const int ae = ((row_e >> 1) & BM) * (BC / 2), ao = ((row_o >> 1) & BM) * (BC / 2);
        const fc::word e00 = fc::word(band.b00[ae + (col_e >> 1)]);
        const fc::word e01 = fc::word(band.b01[ae + (col_o >> 1)]);
        const fc::word e10 = fc::word(band.b10[ao + (col_e >> 1)]);
        const fc::word e11 = fc::word(band.b11[ao + (col_o >> 1)]);
        // Words of (br0, bc0), (br0, bc1), (br1, bc0), (br1, bc1).
        const bool r1o = (br1 & 1) != 0, c1o = (bc1 & 1) != 0;
        const auto pick = [&](bool odd_row, bool odd_col) {
          fc::word w = e00;
          if (odd_row && odd_col)
            w = e11;
          else if (odd_row)
            w = e10;
          else if (odd_col)
            w = e01;
          return w;
        };
        const fc::word tl = pick(ro, co);
        const fc::word tr = pick(ro, c1o);
        const fc::word bl = pick(r1o, co);
        const fc::word brw = pick(r1o, c1o);
        p00 = fc::expand(fc::decode_level(tl, iy & 3, ix & 3));
        p01 = fc::expand(fc::decode_level(tr, iy & 3, (ix + 1) & 3));
        p10 = fc::expand(fc::decode_level(bl, (iy + 1) & 3, ix & 3));
        p11 = fc::expand(fc::decode_level(brw, (iy + 1) & 3, (ix + 1) & 3));
      } else {
        p00 = fc::read_pixel<ROWS, COLS>(src, iy, ix);
        p01 = fc::read_pixel<ROWS, COLS>(src, iy, ix + 1);
        p10 = fc::read_pixel<ROWS, COLS>(src, iy + 1, ix);
        p11 = fc::read_pixel<ROWS, COLS>(src, iy + 1, ix + 1);
      }
      const acc sum = acc(acc(sweight(na * nb) * p00) + acc(sweight(a * nb) * p01) +
                          acc(sweight(na * b) * p10) + acc(sweight(a * b) * p11) +
                          acc(1 << (2 * kSampleFrac - 1)));
      v = static_cast<std::uint8_t>((sum >> (2 * kSampleFrac)).to_int64());
    }
    if constexpr (COMPRESS) {
      comp.push(fc::pixel(v), words);
    } else {
      out[n] = v;
    }
    ++c;
    if (c == COLS) {
      c = 0;
      ++r;
      if ((r & (CELL - 1)) == 0) row_base += NC;
    }
  }
}

// Rectifies the compressed ROWS x COLS frame `src` into the 8-bit raster
// frame `out` through the remap grid (map_x, map_y: nodes in raster order).
//
// A first pass over map_y finds, per cell row, the block rows its pixels can
// read (a bilinear position lies between its four nodes, so between the
// least and greatest node y of the two node rows), and whether the band
// cache can serve every cell row: the block rows of cell row R and those the
// fill loads during R (up to the greatest block row needed so far by R + 1)
// span fewer than kBand. Then the band path (the cache cleared, block rows up
// to cell row 0's need preloaded, one pixel per clock) or, for maps that bend
// further (or random maps), the direct path (four frame-port reads per pixel).
// Both give the same bits. COMPRESS: see ur_stream.
template <int ROWS, int COLS, int G, bool COMPRESS>
void undistort_rectify_pass(const fc::word src[fc::grid<ROWS, COLS>::kBlocks],
                            const ur::node map_x[ur::grid_dims<ROWS, COLS, G>::kNodes],
                            const ur::node map_y[ur::grid_dims<ROWS, COLS, G>::kNodes],
                            std::uint8_t out[ROWS * COLS],
                            fc::word words[fc::grid<ROWS, COLS>::kBlocks]) {
  using namespace ur;
  constexpr int NC = grid_dims<ROWS, COLS, G>::kCols;
  constexpr int NR = ROWS >> G;  // cell rows
  constexpr int BR = fc::grid<ROWS, COLS>::kBlockRows;
  constexpr int BC = fc::grid<ROWS, COLS>::kBlockCols;
  constexpr int BANK = (kBand / 2) * (BC / 2);
  static_assert(BC % 2 == 0 && BR <= 255, "block columns in pairs, block rows in 8 bits");
  std::uint8_t fill[NR + 1];
  std::uint32_t b00[BANK];
  std::uint32_t b01[BANK];
  std::uint32_t b10[BANK];
  std::uint32_t b11[BANK];
  // Block row of a node y (8 fraction bits) floor, +1 for the row below,
  // clamped to the frame (rows outside give 0 and read nothing).
  const auto block_row = [](const node_v& y, int plus) {
    int py = static_cast<int>((y >> kNodeFrac).to_int64()) + plus;
    py = py < 0 ? 0 : (py > ROWS - 1 ? ROWS - 1 : py);
    return py >> 2;
  };
  node_v plo_y = 0, phi_y = 0;  // extremes of the previous node row
  int need = 0, prev_lo = 0;    // greatest block row needed so far; lo of the previous cell row
  bool fits = true;
ur_band_scan:
  for (int nrow = 0; nrow <= NR; ++nrow) {
    node_v lo_y = 0, hi_y = 0;  // extremes of this node row
  ur_band_scan_row:
    NAVION_PIPELINE(1)
    for (int col = 0; col < NC; ++col) {
      const node_v y = node_v(map_y[nrow * NC + col]);
      lo_y = col == 0 || y < lo_y ? node_v(y) : node_v(lo_y);
      hi_y = col == 0 || y > hi_y ? node_v(y) : node_v(hi_y);
    }
    if (nrow > 0) {
      const int cr = nrow - 1;  // cell row between node rows nrow - 1 and nrow
      const int lo = block_row(plo_y < lo_y ? node_v(plo_y) : node_v(lo_y), 0);
      const int hi = block_row(phi_y > hi_y ? node_v(phi_y) : node_v(hi_y), 1);
      need = hi > need ? hi : need;
      fill[cr] = static_cast<std::uint8_t>(need);
      if (need - lo >= kBand || (cr > 0 && need - prev_lo >= kBand)) fits = false;
      prev_lo = lo;
    }
    plo_y = lo_y;
    phi_y = hi_y;
  }
  fill[NR] = static_cast<std::uint8_t>(need);
  if (fits) {
  ur_band_clear:
    NAVION_PIPELINE(1)
    for (int k = 0; k < BANK; ++k) {
      b00[k] = 0;
      b01[k] = 0;
      b10[k] = 0;
      b11[k] = 0;
    }
    // Preload block rows 0 .. fill[0].
    const int pre = (int(fill[0]) + 1) * BC;
    int prow = 0, pcol = 0;
  ur_band_preload:
    NAVION_PIPELINE(1)
    for (int k = 0; k < pre; ++k) {
      const auto wv = static_cast<std::uint32_t>(src[k].to_int64());
      const int ba = ((prow >> 1) & (kBand / 2 - 1)) * (BC / 2) + (pcol >> 1);
      if ((prow & 1) == 0) {
        if ((pcol & 1) == 0)
          b00[ba] = wv;
        else
          b01[ba] = wv;
      } else if ((pcol & 1) == 0) {
        b10[ba] = wv;
      } else {
        b11[ba] = wv;
      }
      ++pcol;
      if (pcol == BC) {
        pcol = 0;
        ++prow;
      }
    }
    ur_stream<ROWS, COLS, G, true, COMPRESS>(
        src, map_x, map_y, out, words, band_ref{b00, b01, b10, b11, fill}, int(fill[0]) + 1, pre);
  } else {
    ur_stream<ROWS, COLS, G, false, COMPRESS>(
        src, map_x, map_y, out, words, band_ref{nullptr, nullptr, nullptr, nullptr, nullptr}, 0, 0);
  }
}

// The rectified frame as 8-bit pixels.
template <int ROWS, int COLS, int G>
void undistort_rectify(const fc::word src[fc::grid<ROWS, COLS>::kBlocks],
                       const ur::node map_x[ur::grid_dims<ROWS, COLS, G>::kNodes],
                       const ur::node map_y[ur::grid_dims<ROWS, COLS, G>::kNodes],
                       std::uint8_t out[ROWS * COLS]) {
  undistort_rectify_pass<ROWS, COLS, G, false>(src, map_x, map_y, out, nullptr);
}

// The rectified frame compressed in the same pass (UR and FC fused: no
// 8-bit frame stored, one pass instead of two).
template <int ROWS, int COLS, int G>
void undistort_rectify_compress(const fc::word src[fc::grid<ROWS, COLS>::kBlocks],
                                const ur::node map_x[ur::grid_dims<ROWS, COLS, G>::kNodes],
                                const ur::node map_y[ur::grid_dims<ROWS, COLS, G>::kNodes],
                                fc::word words[fc::grid<ROWS, COLS>::kBlocks]) {
  undistort_rectify_pass<ROWS, COLS, G, true>(src, map_x, map_y, nullptr, words);
}

}  // namespace navion::kernels

NAVION_KERNEL_END
