// Frame decompression of the Navion frame buffers (paper, section 4.1): the
// compressed frame-buffer format of fc_format.h back to 8-bit pixels, a whole
// frame streamed (kernel fc_decompress) or one pixel at random (read_pixel,
// how the VFE kernels read their frames).
//
// What is reconstructed. The paper quantizes "the dynamic range of each block
// into 2 levels" without naming them; the two ends of the range are the
// levels here: a 0 bit decodes to min and a 1 bit to max, where max is
// recovered from the stored fields as 2*thr - min. Because thr dropped the
// LSB of min + max, that gives max when min + max is even and max - 1 when it
// is odd; it never exceeds 31 and a flat block (min == max) decodes exactly.
// A 5-bit level goes back to 8 bits at the centre of its truncation bin,
// level * 8 + 4, so truncation alone costs at most 4 grey levels.
//
// Error bound (used by the tests): with R = max - min of the block's 5-bit
// pixels and h = floor(R / 2), a pixel's 5-bit error is at most max(h, 1)
// when R > 0 (0 when R == 0), and its 8-bit error at most 8 * that + 4.
#pragma once

#include <cstdint>

#include "navion/fc/fc_format.h"
#include "navion/hls_pragmas.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace fc {

// The level a 1 bit decodes to: 2*thr - min (see the header comment).
NAVION_INLINE level high_level(const level& min, const level& thr) {
  const integer<kLevelBits + 1, false> twice = thr + thr;
  return level(twice - min);
}

// 5-bit level back to 8 bits at the centre of its truncation bin.
NAVION_INLINE pixel expand(const level& l) {
  pixel p = 0;
  p.set_slc(kDropBits, l);
  p.set_slc(0, integer<kDropBits, false>(1 << (kDropBits - 1)));
  return p;
}

// The 5-bit level of pixel (y, x) inside a packed block word.
NAVION_INLINE level decode_level(const word& w, int y, int x) {
  const block b = unpack(w);
  return b.bits[y * kBlock + x] ? high_level(b.min, b.thr) : b.min;
}

// Random access into a compressed frame: pixel (r, c), 8 bits.
template <int ROWS, int COLS>
NAVION_INLINE pixel read_pixel(const word frame[grid<ROWS, COLS>::kBlocks], int r, int c) {
  return expand(decode_level(frame[grid<ROWS, COLS>::word_index(r, c)], r % kBlock, c % kBlock));
}

}  // namespace fc

// Streaming decompression to an 8-bit raster frame: one pixel per iteration,
// one word read per pixel.
template <int ROWS, int COLS>
void decompress_frame(const fc::word in[fc::grid<ROWS, COLS>::kBlocks],
                      std::uint8_t out[ROWS * COLS]) {
  using namespace fc;
  constexpr int BC = grid<ROWS, COLS>::kBlockCols;
  int y = 0;
  int x = 0;
  int c = 0;
  int row_base = 0;  // word address of the current block row
  int bc = 0;
  int addr = 0;
decompress_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < ROWS * COLS; ++n) {
    out[addr] = static_cast<std::uint8_t>(expand(decode_level(in[row_base + bc], y, x)).to_int64());
    ++addr;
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
      if (y == kBlock) {
        y = 0;
        row_base += BC;
      }
    }
  }
}

}  // namespace navion::kernels

NAVION_KERNEL_END
