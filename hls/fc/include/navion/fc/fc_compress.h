// Frame compression of the Navion frame buffers (paper, section 4.1), and the
// compressed frame-buffer format every VFE kernel reads.
//
// What is stored. Each 8-bit pixel is first truncated to 5 bits (its three
// LSBs dropped). The frame is cut into 4x4 blocks. Per block the 5-bit
// dynamic range [min, max] is found and a threshold halves it,
//   thr = floor((min + max) / 2),
// and each pixel becomes one bit, (pixel5 >= thr). The paper stores, per
// block, "its dynamic range (1-bit/pixel), threshold (5-bit) and minimum
// value (5-bit)": 16 + 5 + 5 = 26 bits. So the block keeps min and thr, not
// max.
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

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace fc {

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

// 8-bit pixel to its 5-bit level: drop the three LSBs.
NAVION_INLINE level truncate(const pixel& p) { return p.template slc<kLevelBits>(kDropBits); }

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

// Streaming compression: pixels arrive in raster order, one per iteration.
// Rows 0..2 of each block row are kept as 5-bit pixels in three line buffers
// of COLS/4 entries x 20 bits (four pixels per entry: 752 x 3 x 5 = 11,280
// bits, the paper's 1.4 kB); the four pixels of the current row are gathered
// in a register, and when the 4th pixel of the 4th row of a block arrives the
// whole block is encoded and its word written.
template <int ROWS, int COLS>
void compress_frame(const std::uint8_t in[ROWS * COLS],
                    fc::word out[fc::grid<ROWS, COLS>::kBlocks]) {
  using namespace fc;
  constexpr int BC = grid<ROWS, COLS>::kBlockCols;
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
  int addr = 0;   // input address
  int oaddr = 0;  // output block address
compress_pixels:
  NAVION_PIPELINE(1)
  for (int n = 0; n < ROWS * COLS; ++n) {
    const level p = truncate(pixel(in[addr]));
    ++addr;
    cur.set_slc(x * kLevelBits, p);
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
}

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
