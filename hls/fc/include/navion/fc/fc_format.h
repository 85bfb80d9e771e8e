// The compressed frame-buffer format of the Navion frame buffers (paper,
// section 4.1), which frame compression writes (fc_compress.h) and every VFE
// kernel reads (fc_decompress.h): the block fields, their packed word and
// the block grid of a frame.
//
// What is stored. Each 8-bit pixel is first truncated to 5 bits (its three
// LSBs dropped). The frame is cut into 4x4 blocks. Per block the 5-bit
// dynamic range [min, max] is found and a threshold halves it,
//   thr = floor((min + max) / 2),
// and each pixel becomes one bit, (pixel5 >= thr). The paper stores, per
// block, "its dynamic range (1-bit/pixel), threshold (5-bit) and minimum
// value (5-bit)": 16 + 5 + 5 = 26 bits. So the block keeps min and thr, not
// max (fc_decompress.h says what the bits decode to).
//
// Packed word (one navion::integer<26, false> per block):
//   bits [15:0]   pixel bits, bit 4*y + x for the pixel at row y, column x of
//                 the block (y, x in 0..3)
//   bits [20:16]  min   (5-bit level)
//   bits [25:21]  thr   (5-bit level)
// Block addressing: the block holding pixel (r, c) of a ROWS x COLS frame is
// word (r / 4) * (COLS / 4) + c / 4 (block rows in raster order).
// A 752 x 480 frame is 120 x 188 = 22,560 words, 586,560 bits (73.3 kB)
// against 2,887,680 bits (361 kB) raw: 4.92x.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::fc {

inline constexpr int kBlock = 4;      // block side, pixels
inline constexpr int kLevelBits = 5;  // bits per pixel after truncation
inline constexpr int kDropBits = 8 - kLevelBits;
inline constexpr int kMaskBits = kBlock * kBlock;
inline constexpr int kWordBits = kMaskBits + 2 * kLevelBits;  // 26
inline constexpr int kMinLsb = kMaskBits;                     // 16
inline constexpr int kThrLsb = kMaskBits + kLevelBits;        // 21

using pixel = integer<8, false>;
using level = integer<kLevelBits, false>;
using mask = integer<kMaskBits, false>;
using word = integer<kWordBits, false>;
// Four 5-bit pixels of one block row side by side: one line-buffer entry.
using quad = integer<kBlock * kLevelBits, false>;

// The three fields of a block.
struct block {
  level min;
  level thr;
  mask bits;
};

// Block grid of a ROWS x COLS frame.
template <int ROWS, int COLS>
struct grid {
  static_assert(ROWS % kBlock == 0 && COLS % kBlock == 0,
                "frame sides must be multiples of the 4-pixel block");
  static constexpr int kBlockRows = ROWS / kBlock;
  static constexpr int kBlockCols = COLS / kBlock;
  static constexpr int kBlocks = kBlockRows * kBlockCols;
  static constexpr long kBits = static_cast<long>(kBlocks) * kWordBits;

  static constexpr int word_index(int r, int c) { return (r / kBlock) * kBlockCols + c / kBlock; }
  static constexpr int bit_index(int r, int c) { return (r % kBlock) * kBlock + c % kBlock; }
};

NAVION_INLINE word pack(const block& b) {
  word w = 0;
  w.set_slc(0, b.bits);
  w.set_slc(kMinLsb, b.min);
  w.set_slc(kThrLsb, b.thr);
  return w;
}

NAVION_INLINE block unpack(const word& w) {
  block b;
  b.bits = w.template slc<kMaskBits>(0);
  b.min = w.template slc<kLevelBits>(kMinLsb);
  b.thr = w.template slc<kLevelBits>(kThrLsb);
  return b;
}

}  // namespace navion::kernels::fc

NAVION_KERNEL_END
