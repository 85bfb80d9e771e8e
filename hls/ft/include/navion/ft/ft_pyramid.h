// FT image pyramid (paper section 2.1): the frame a camera streams in becomes
// LEVELS compressed frame buffers, level 0 the frame itself and each next
// level a 5x5 binomial blur ([1 4 6 4 1] / 16 both ways) sampled at even
// pixels, (ROWS/2) x (COLS/2), borders reflected (101) as the golden pyramid
// (golden/vfe/src/pyramid.cpp), rounded to 8 bits.
//
// Storage: level 0 in the compressed frame-buffer format of
// fc_format.h; levels 1 and 2 as 8-bit pixels (one third of a raw
// frame). Compressing the coarse levels as well saves 84 % of their bits but
// moves LK's start at level 0 onto other local minima for about one feature
// in six (measured: 84 % of features within 0.1 px of golden instead of
// 98 %; docs/kernels/lk_track.md).
//
// Streaming structure of one step (`lkp::step_pixel`): one input pixel per
// iteration in raster order. A 5-pixel shift register holds columns c-4..c;
// the horizontal 1-4-6-4-1 sum of even column x leaves it at column x+2
// (at COLS-1 for x = COLS-2, whose right neighbour reflects). Four line
// buffers of COLS/2 horizontal sums hold rows r-4..r-1; the vertical sum of
// even row y is formed at row y+2 (at ROWS-1 for y = ROWS-2). Outputs leave in
// raster order, at most one per iteration.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/fc/fc_compress.h"
#include "navion/fc/fc_decompress.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace lkp {

using pixel = integer<8, false>;
// Horizontal 1-4-6-4-1 sum of 8-bit pixels: at most 16 * 255 = 4080, 12 bits.
using hsum = integer<12, false>;
// Vertical sum of five horizontal sums: at most 256 * 255 = 65,280, 16 bits;
// plus the rounding half (128) still below 2^16.
using vsum = integer<16, false>;

template <class T>
NAVION_INLINE integer<T::width + 4, false> binomial5(const T& a, const T& b, const T& c, const T& d,
                                                     const T& e) {
  using S = integer<T::width + 4, false>;
  return S(S(a) + S(e) + S(S(b) << 2) + S(S(d) << 2) + S(S(c) << 2) + S(S(c) << 1));
}

// Scalar state of one pyramid step: the 5-pixel shift register and the
// raster counters of its input (the four line buffers are separate local
// memories, one read and one write each per input pixel).
struct step_state {
  pixel s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0;  // columns c-4 .. c of row r
  int r = 0, c = 0;
};

// The sums of one input pixel of a pyramid step of a ROWS x COLS level, with
// the shift register n0..n4 (columns c-4 .. c after the pixel) at row r,
// column c: the horizontal sum of an even column, and when en the line
// buffers' shift and the vertical sum of an even row; returns whether an
// output pixel (the next in raster order) leaves, in `out`.
template <int ROWS, int COLS>
NAVION_INLINE bool step_sums(const pixel& n0, const pixel& n1, const pixel& n2, const pixel& n3,
                             const pixel& n4, int r, int c, bool en, hsum lb0[], hsum lb1[],
                             hsum lb2[], hsum lb3[], pixel& out) {
  constexpr int HC = COLS / 2;
  // Horizontal sum of an even column, left and right borders reflected.
  bool h_valid = false;
  hsum hv = 0;
  int xh = 0;
  if ((c & 1) == 0 && c >= 2) {
    const bool left = (c == 2);  // x = 0: columns -2, -1 read 2, 1
    hv = hsum(binomial5(left ? n4 : n0, left ? n3 : n1, n2, n3, n4));
    xh = (c - 2) >> 1;
    h_valid = true;
  } else if (c == COLS - 1) {  // x = COLS - 2: column COLS reads COLS - 2
    hv = hsum(binomial5(n1, n2, n3, n4, n3));
    xh = HC - 1;
    h_valid = true;
  }
  bool o_valid = false;
  if (en && h_valid) {
    const hsum v0 = r >= 4 ? lb0[xh] : hsum(0);
    const hsum v1 = r >= 3 ? lb1[xh] : hsum(0);
    const hsum v2 = r >= 2 ? lb2[xh] : hsum(0);
    const hsum v3 = r >= 1 ? lb3[xh] : hsum(0);
    const hsum v4 = hv;
    lb0[xh] = v1;
    lb1[xh] = v2;
    lb2[xh] = v3;
    lb3[xh] = v4;
    vsum sum = 0;
    if ((r & 1) == 0 && r >= 2) {
      const bool top = (r == 2);  // y = 0: rows -2, -1 read 2, 1
      sum = vsum(binomial5(top ? v4 : v0, top ? v3 : v1, v2, v3, v4));
      o_valid = true;
    } else if (r == ROWS - 1) {  // y = ROWS - 2: row ROWS reads ROWS - 2
      sum = vsum(binomial5(v1, v2, v3, v4, v3));
      o_valid = true;
    }
    // Divide by 256, rounded to nearest: (65,280 + 128) >> 8 = 255 at most.
    const vsum rounded = vsum(sum + 128);
    out = pixel(rounded >> 8);
  }
  return o_valid;
}

// One input pixel of a pyramid step of a ROWS x COLS level; returns whether
// an output pixel (the next in raster order) leaves, in `out`.
template <int ROWS, int COLS>
NAVION_INLINE bool step_pixel(step_state& st, hsum lb0[], hsum lb1[], hsum lb2[], hsum lb3[],
                              const pixel& in, pixel& out) {
  st.s0 = st.s1;
  st.s1 = st.s2;
  st.s2 = st.s3;
  st.s3 = st.s4;
  st.s4 = in;
  const bool o_valid = step_sums<ROWS, COLS>(st.s0, st.s1, st.s2, st.s3, st.s4, st.r, st.c, true,
                                             lb0, lb1, lb2, lb3, out);
  ++st.c;
  if (st.c == COLS) {
    st.c = 0;
    ++st.r;
  }
  return o_valid;
}

// step_pixel with an enable: when en is false the state, the line buffers
// and the output stay as they are (no input pixel this iteration). The state
// is committed through selects, the column wrap taken from c itself (no
// adder before the compare), so that a step fed only in some iterations
// (level 2 from level 1's outputs) keeps a one-cycle recurrence.
template <int ROWS, int COLS>
NAVION_INLINE bool step_pixel_en(step_state& st, hsum lb0[], hsum lb1[], hsum lb2[], hsum lb3[],
                                 const pixel& in, bool en, pixel& out) {
  const pixel n0 = st.s1, n1 = st.s2, n2 = st.s3, n3 = st.s4, n4 = in;
  const int r = st.r, c = st.c;
  const bool o_valid = step_sums<ROWS, COLS>(n0, n1, n2, n3, n4, r, c, en, lb0, lb1, lb2, lb3, out);
  const bool wrap = c == COLS - 1;
  st.s0 = en ? n0 : st.s0;
  st.s1 = en ? n1 : st.s1;
  st.s2 = en ? n2 : st.s2;
  st.s3 = en ? n3 : st.s3;
  st.s4 = en ? n4 : st.s4;
  st.c = en ? (wrap ? 0 : c + 1) : c;
  st.r = en && wrap ? r + 1 : r;
  return o_valid;
}

}  // namespace lkp

// One pyramid step of an 8-bit raster frame into a (ROWS/2) x (COLS/2) one.
template <int ROWS, int COLS>
void pyramid_down(const std::uint8_t in[ROWS * COLS], std::uint8_t out[(ROWS / 2) * (COLS / 2)]) {
  static_assert(ROWS % 2 == 0 && COLS % 2 == 0 && ROWS >= 8 && COLS >= 8,
                "pyramid levels halve even sides of at least 8 pixels");
  using namespace lkp;
  constexpr int HC = COLS / 2;
  hsum lb0[HC];  // row r-4
  hsum lb1[HC];  // row r-3
  hsum lb2[HC];  // row r-2
  hsum lb3[HC];  // row r-1
  step_state st;
  int oaddr = 0;
pyr_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < ROWS * COLS; ++n) {
    pixel o = 0;
    if (step_pixel<ROWS, COLS>(st, lb0, lb1, lb2, lb3, pixel(in[n]), o)) {
      out[oaddr] = static_cast<std::uint8_t>(o.to_int64());
      ++oaddr;
    }
  }
}

// The pyramid of one frame: level 0 compressed (the frame buffer), levels 1
// and 2 (when LEVELS > 1, > 2) 8-bit pyramid steps of the decompressed level
// 0, so the pyramid is the golden pyramid of what the frame buffer holds (to
// the 8-bit rounding of each step). Unused level buffers are left untouched.
//
// One stream, one input pixel per iteration: the compressor of
// compress_frame (three quad line buffers, one word out per 4x4 block at the
// block's last pixel) writes each word to l0 and to a local ring of two
// block rows; the decompressor runs LAG = 4 COLS pixels (one block row)
// behind the input, where every block it reads is complete, and feeds the
// level-1 step in every iteration (during the first LAG iterations zeros of
// rows -4 .. -1, which the step neither outputs nor keeps: its row counter
// starts at -4 and rows 0 .. 3 overwrite every line-buffer entry before a
// read). Each level-1 pixel, one iteration after it leaves (held in a
// register, so that the level-2 step's counters do not wait for the
// level-1 step's decision in the same cycle), feeds the level-2 step
// (LEVELS 3): its input is level 1 in raster order, as a second pass over
// l1 would stream it, so its outputs are the same. ROWS * COLS + LAG
// iterations (one more for level 2's last input) for every level; no
// decompressed frame is stored.
template <int ROWS, int COLS, int LEVELS>
void build_pyramid(const std::uint8_t in[ROWS * COLS], fc::word l0[fc::grid<ROWS, COLS>::kBlocks],
                   std::uint8_t l1[(ROWS / 2) * (COLS / 2)],
                   std::uint8_t l2[(ROWS / 4) * (COLS / 4)]) {
  static_assert(LEVELS >= 1 && LEVELS <= 3, "one to three pyramid levels");
  if constexpr (LEVELS == 1) {
    compress_frame<ROWS, COLS>(in, l0);
  } else {
    using namespace fc;
    using lkp::hsum;
    constexpr int BC = grid<ROWS, COLS>::kBlockCols;
    constexpr int NPIX = ROWS * COLS;
    constexpr int LAG = 4 * COLS;
    // Compressor (as compress_frame): quads of block rows 0..2, 20 bits in 32.
    std::uint32_t cb0[BC];
    std::uint32_t cb1[BC];
    std::uint32_t cb2[BC];
    // Words of the last two block rows, for the decompressor.
    std::uint32_t ring[2 * BC];  // 26-bit words in 32, one store each
    quad cur = 0;
    int cy = 0, cx = 0, cbc = 0, cc = 0, cring = 0, oaddr = 0;
    // Decompressor counters.
    int dy = 0, dx = 0, dbc = 0, dc = 0, dring = BC;
    // Pyramid steps.
    constexpr int HC1 = COLS / 2;
    hsum a0[HC1];
    hsum a1[HC1];
    hsum a2[HC1];
    hsum a3[HC1];
    lkp::step_state s1;
    s1.r = -4;  // the decompressor's first block row comes at n = LAG
    int o1 = 0;
    constexpr int HC2 = COLS / 4;
    hsum b0[HC2];
    hsum b1[HC2];
    hsum b2[HC2];
    hsum b3[HC2];
    lkp::step_state s2;
    int o2 = 0;
    bool v1q = false;  // a level-1 pixel left in the previous iteration
    pixel q1q = 0;     // that pixel
    constexpr int N = NPIX + LAG + (LEVELS > 2 ? 1 : 0);
    // Every memory of the loop is read at least COLS - 3 iterations after
    // the write it needs (ring: a block row later; cb0..cb2 and the line
    // buffers: a row later of their level), far more than the pipeline's
    // depth, so no iteration reads what the next one writes.
  pyramid_pixels:
    NAVION_PIPELINE(1)
    NAVION_INDEPENDENT
    for (int n = 0; n < N; ++n) {
      if constexpr (LEVELS > 2) {
        pixel q2 = 0;
        if (lkp::step_pixel_en<ROWS / 2, COLS / 2>(s2, b0, b1, b2, b3, q1q, v1q, q2)) {
          l2[o2] = static_cast<std::uint8_t>(q2.to_int64());
          ++o2;
        }
      }
      bool v1 = false;
      pixel q1 = 0;
      if (n < NPIX) {
        const level p = truncate(pixel(in[n]));
        // Shifted in from the top: after the block's fourth pixel, slot k
        // holds pixel k, as set_slc(k * kLevelBits) would leave it, without
        // a variable-position update in the loop's recurrence.
        cur = quad((cur >> kLevelBits) | (quad(p.to_int64()) << ((kBlock - 1) * kLevelBits)));
        if (cx == kBlock - 1) {
          const auto entry = static_cast<std::uint32_t>(cur.to_int64());
          if (cy == 0) {
            cb0[cbc] = entry;
          } else if (cy == 1) {
            cb1[cbc] = entry;
          } else if (cy == 2) {
            cb2[cbc] = entry;
          } else {
            const quad rows[kBlock] = {quad(cb0[cbc]), quad(cb1[cbc]), quad(cb2[cbc]), cur};
            level px[kMaskBits];
          pyr_gather_block:
            NAVION_UNROLL_FULL
            for (int k = 0; k < kMaskBits; ++k)
              px[k] = rows[k / kBlock].template slc<kLevelBits>((k % kBlock) * kLevelBits);
            const word wd = encode_block(px);
            l0[oaddr] = wd;
            ++oaddr;
            ring[cring + cbc] = static_cast<std::uint32_t>(wd.to_int64());
          }
        }
        ++cx;
        ++cc;
        if (cx == kBlock) {
          cx = 0;
          ++cbc;
        }
        if (cc == COLS) {
          cc = 0;
          cbc = 0;
          ++cy;
          if (cy == kBlock) {
            cy = 0;
            cring = cring == 0 ? BC : 0;
          }
        }
      }
      if (n < NPIX + LAG) {
        const pixel d =
            n >= LAG ? pixel(expand(decode_level(word(ring[dring + dbc]), dy, dx))) : pixel(0);
        if (lkp::step_pixel<ROWS, COLS>(s1, a0, a1, a2, a3, d, q1)) {
          l1[o1] = static_cast<std::uint8_t>(q1.to_int64());
          ++o1;
          v1 = true;
        }
        ++dx;
        ++dc;
        if (dx == kBlock) {
          dx = 0;
          ++dbc;
        }
        if (dc == COLS) {
          dc = 0;
          dbc = 0;
          ++dy;
          if (dy == kBlock) {
            dy = 0;
            dring = dring == 0 ? BC : 0;
          }
        }
      }
      v1q = v1;
      q1q = q1;
    }
  }
}

}  // namespace navion::kernels

NAVION_KERNEL_END
