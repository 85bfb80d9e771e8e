// Frame compression of the Navion frame buffers (paper, section 4.1): an
// 8-bit frame to the compressed frame-buffer format of fc_format.h, one
// 26-bit word per 4x4 block (kernel fc_compress).
#pragma once

#include <cstdint>

#include "navion/fc/fc_format.h"
#include "navion/hls_pragmas.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace fc {

// 8-bit pixel to its 5-bit level: drop the three LSBs.
NAVION_INLINE level truncate(const pixel& p) { return p.template slc<kLevelBits>(kDropBits); }

// Block of sixteen 5-bit pixels (row-major) to its packed word.
NAVION_INLINE word encode_block(const level px[kMaskBits]) {
  level lo = px[0];
  level hi = px[0];
block_range:
  NAVION_UNROLL_FULL
  for (int k = 1; k < kMaskBits; ++k) {
    if (px[k] < lo) lo = px[k];
    if (px[k] > hi) hi = px[k];
  }
  block b;
  // min + max needs 6 bits; halving brings it back to a 5-bit level.
  const integer<kLevelBits + 1, false> sum = lo + hi;
  b.min = lo;
  b.thr = level(sum >> 1);
  b.bits = 0;
block_bits:
  NAVION_UNROLL_FULL
  for (int k = 0; k < kMaskBits; ++k) b.bits.set_slc(k, integer<1, false>(px[k] >= b.thr ? 1 : 0));
  return pack(b);
}

}  // namespace fc

// Streaming compression: pixels arrive in raster order, one per push.
// Rows 0..2 of each block row are kept as 5-bit pixels in three line buffers
// of COLS/4 entries x 20 bits (four pixels per entry: 752 x 3 x 5 = 11,280
// bits, the paper's 1.4 kB); the four pixels of the current row are gathered
// in a register, and when the 4th pixel of the 4th row of a block arrives the
// whole block is encoded and its word written. A producer that streams a
// frame (UR) pushes into it from its own loop, so no 8-bit frame is stored.
namespace fc {

template <int COLS>
struct compressor {
  static constexpr int BC = COLS / kBlock;
  // Each entry holds a 20-bit quad in a 32-bit word, so that one store
  // writes it (a _BitInt(20) object is stored as four bytes).
  std::uint32_t lb0[BC];
  std::uint32_t lb1[BC];
  std::uint32_t lb2[BC];
  quad cur = 0;
  int y = 0;      // row inside the block row
  int x = 0;      // column inside the block
  int bc = 0;     // block column
  int c = 0;      // column
  int oaddr = 0;  // output block address

  // One pixel; the block's word goes to out[] at its fourth row's last pixel.
  NAVION_INLINE void push(const pixel& in, word out[]) {
    const level p = truncate(in);
    // Shifted in from the top: after the block's fourth pixel, slot k holds
    // pixel k (no variable-position update in the loop's recurrence).
    cur = quad((cur >> kLevelBits) | (quad(p.to_int64()) << ((kBlock - 1) * kLevelBits)));
    if (x == kBlock - 1) {
      const auto entry = static_cast<std::uint32_t>(cur.to_int64());
      if (y == 0) {
        lb0[bc] = entry;
      } else if (y == 1) {
        lb1[bc] = entry;
      } else if (y == 2) {
        lb2[bc] = entry;
      } else {
        const quad rows[kBlock] = {quad(lb0[bc]), quad(lb1[bc]), quad(lb2[bc]), cur};
        level px[kMaskBits];
      gather_block:
        NAVION_UNROLL_FULL
        for (int k = 0; k < kMaskBits; ++k)
          px[k] = rows[k / kBlock].template slc<kLevelBits>((k % kBlock) * kLevelBits);
        out[oaddr] = encode_block(px);
        ++oaddr;
      }
    }
    // Advance the raster counters without division.
    ++x;
    ++c;
    if (x == kBlock) {
      x = 0;
      ++bc;
    }
    if (c == COLS) {
      c = 0;
      bc = 0;
      ++y;
      if (y == kBlock) y = 0;
    }
  }
};

}  // namespace fc

template <int ROWS, int COLS>
void compress_frame(const std::uint8_t in[ROWS * COLS],
                    fc::word out[fc::grid<ROWS, COLS>::kBlocks]) {
  static_assert(COLS % fc::kBlock == 0, "whole blocks per row");
  fc::compressor<COLS> comp;
compress_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < ROWS * COLS; ++n) comp.push(fc::pixel(in[n]), out);
}

}  // namespace navion::kernels

NAVION_KERNEL_END
