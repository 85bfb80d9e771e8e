// Frame compression (paper section 4.1): the kernel and its tops against a
// plain-integer reference of the algorithm, the packed format, and the
// round-trip error.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "navion/fc/fc_compress.h"
#include "navion/fc/fc_decompress.h"
#include "navion/fc/fc_format.h"
#include "navion/fc/fc_tops.h"
#include "navion/test/test_images.h"

namespace {

namespace fc = navion::kernels::fc;
constexpr int kRows = navion::tops::kFrameRows;
constexpr int kCols = navion::tops::kFrameCols;
constexpr int kBlocks = navion::tops::kFrameBlocks;

// The reference: the paper's algorithm in plain integers, one block at a time.
struct ref_block {
  int min, max, thr;
  std::uint32_t bits;
};

std::vector<ref_block> reference_compress(const std::vector<std::uint8_t>& img, int rows,
                                          int cols) {
  std::vector<ref_block> out;
  for (int br = 0; br < rows / 4; ++br) {
    for (int bc = 0; bc < cols / 4; ++bc) {
      int p5[16];
      for (int k = 0; k < 16; ++k) p5[k] = img[(br * 4 + k / 4) * cols + bc * 4 + k % 4] / 8;
      ref_block b{*std::min_element(p5, p5 + 16), *std::max_element(p5, p5 + 16), 0, 0};
      b.thr = (b.min + b.max) / 2;
      for (int k = 0; k < 16; ++k)
        if (p5[k] >= b.thr) b.bits |= 1u << k;
      out.push_back(b);
    }
  }
  return out;
}

std::uint32_t reference_word(const ref_block& b) {
  return static_cast<std::uint32_t>(b.thr) << 21 | static_cast<std::uint32_t>(b.min) << 16 | b.bits;
}

int reference_pixel(const ref_block& b, int k) {
  const int level = (b.bits >> k & 1u) ? 2 * b.thr - b.min : b.min;
  return level * 8 + 4;
}

std::vector<std::uint8_t> reference_decompress(const std::vector<ref_block>& blocks, int rows,
                                               int cols) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      out[r * cols + c] = static_cast<std::uint8_t>(
          reference_pixel(blocks[(r / 4) * (cols / 4) + c / 4], (r % 4) * 4 + c % 4));
  return out;
}

std::uint32_t word_bits(const fc::word& w) { return static_cast<std::uint32_t>(w.to_uint64()); }

double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double se = 0;
  for (std::size_t k = 0; k < a.size(); ++k) se += (double(a[k]) - b[k]) * (double(a[k]) - b[k]);
  const double mse = se / a.size();
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

struct frame_run {
  std::vector<std::uint8_t> img;
  std::vector<fc::word> words;
  std::vector<std::uint8_t> back;
};

frame_run run_tops(const cv::Mat& m) {
  frame_run f{navion::test::to_vector(m), std::vector<fc::word>(kBlocks),
              std::vector<std::uint8_t>(kRows * kCols)};
  navion_frame_compress_top(f.img.data(), f.words.data());
  navion_frame_decompress_top(f.words.data(), f.back.data());
  return f;
}

void expect_matches_reference(const frame_run& f, const char* what) {
  const auto ref = reference_compress(f.img, kRows, kCols);
  int word_mismatch = 0, first = -1;
  for (int k = 0; k < kBlocks; ++k) {
    if (word_bits(f.words[k]) != reference_word(ref[k])) {
      if (first < 0) first = k;
      ++word_mismatch;
    }
  }
  EXPECT_EQ(word_mismatch, 0) << what << ": first mismatching block " << first << " kernel 0x"
                              << std::hex << (first >= 0 ? word_bits(f.words[first]) : 0)
                              << " reference 0x" << (first >= 0 ? reference_word(ref[first]) : 0);
  const auto back_ref = reference_decompress(ref, kRows, kCols);
  int pixel_mismatch = 0;
  for (int k = 0; k < kRows * kCols; ++k) pixel_mismatch += f.back[k] != back_ref[k];
  EXPECT_EQ(pixel_mismatch, 0) << what << ": decompressed pixels differing from the reference";
}

TEST(FrameCompress, PackUnpackLayout) {
  std::mt19937 rng(7);
  for (int n = 0; n < 20000; ++n) {
    const int mn = rng() % 32, thr = rng() % 32;
    const std::uint32_t bits = rng() & 0xffffu;
    const fc::block b{fc::level(mn), fc::level(thr), fc::mask(bits)};
    const fc::word w = fc::pack(b);
    ASSERT_EQ(word_bits(w),
              static_cast<std::uint32_t>(thr) << 21 | static_cast<std::uint32_t>(mn) << 16 | bits);
    const fc::block u = fc::unpack(w);
    ASSERT_EQ(u.min.to_int64(), mn);
    ASSERT_EQ(u.thr.to_int64(), thr);
    ASSERT_EQ(u.bits.to_int64(), bits);
  }
  static_assert(fc::word::width == 26, "a block is 26 bits");
}

TEST(FrameCompress, EveryBlockOfTwoLevels) {
  // Every (lo, hi) pair of 5-bit levels, with a fixed bit pattern choosing
  // between them: the encoder against the reference, the decoder's bound.
  for (int lo = 0; lo < 32; ++lo) {
    for (int hi = lo; hi < 32; ++hi) {
      fc::level px[16];
      std::vector<std::uint8_t> img(16);
      for (int k = 0; k < 16; ++k) {
        const int v = ((0x6a93 >> k) & 1) ? hi : lo;
        px[k] = v;
        img[k] = static_cast<std::uint8_t>(v * 8 + (k % 8));
      }
      const fc::word w = fc::encode_block(px);
      const auto ref = reference_compress(img, 4, 4);
      ASSERT_EQ(word_bits(w), reference_word(ref[0])) << "lo " << lo << " hi " << hi;
      const int h = (hi - lo) / 2;
      const int bound5 = hi > lo ? std::max(h, 1) : 0;
      for (int k = 0; k < 16; ++k) {
        const int l = static_cast<int>(fc::decode_level(w, k / 4, k % 4).to_int64());
        const int v = px[k].to_int();
        ASSERT_LE(std::abs(l - v), bound5) << "lo " << lo << " hi " << hi << " pixel " << k;
        ASSERT_GE(l, lo);
        ASSERT_LE(l, hi);
      }
    }
  }
}

TEST(FrameCompress, TexturedFramesMatchReference) {
  for (std::uint64_t seed : {1u, 2u}) {
    const frame_run f = run_tops(navion::test::textured_frame(kRows, kCols, seed));
    expect_matches_reference(f, "textured");
  }
}

TEST(FrameCompress, NoiseAndFlatFramesMatchReference) {
  expect_matches_reference(run_tops(navion::test::noise_frame(kRows, kCols, 3)), "noise");
  expect_matches_reference(run_tops(cv::Mat(kRows, kCols, CV_8U, cv::Scalar(0))), "black");
  expect_matches_reference(run_tops(cv::Mat(kRows, kCols, CV_8U, cv::Scalar(255))), "white");
  // Flat frames come back at the centre of their truncation bin, exactly.
  const frame_run g = run_tops(cv::Mat(kRows, kCols, CV_8U, cv::Scalar(130)));
  for (int k = 0; k < kRows * kCols; ++k) ASSERT_EQ(g.back[k], 132) << "pixel " << k;
}

TEST(FrameCompress, RoundTripErrorAndRatio) {
  const frame_run f = run_tops(navion::test::textured_frame(kRows, kCols, 11));
  const auto ref = reference_compress(f.img, kRows, kCols);
  int max_err = 0, over_bound = 0;
  for (int r = 0; r < kRows; ++r) {
    for (int c = 0; c < kCols; ++c) {
      const ref_block& b = ref[(r / 4) * (kCols / 4) + c / 4];
      const int range = b.max - b.min;
      const int bound = 8 * (range > 0 ? std::max(range / 2, 1) : 0) + 4;
      const int err = std::abs(int(f.img[r * kCols + c]) - int(f.back[r * kCols + c]));
      max_err = std::max(max_err, err);
      over_bound += err > bound;
    }
  }
  EXPECT_EQ(over_bound, 0) << "pixels whose error exceeds 8 * max(floor(range5 / 2), 1) + 4";

  std::vector<std::uint8_t> trunc(f.img.size());
  for (std::size_t k = 0; k < trunc.size(); ++k)
    trunc[k] = static_cast<std::uint8_t>((f.img[k] & ~7) | 4);
  const double p_block = psnr(f.img, f.back);
  const double p_trunc = psnr(f.img, trunc);
  const long raw_bits = 8L * kRows * kCols;
  const long packed_bits = navion::tops::frame_grid::kBits;
  const double ratio = double(raw_bits) / packed_bits;
  std::printf("textured 752x480: max abs error %d, PSNR %.2f dB (5-bit truncation alone %.2f dB)\n",
              max_err, p_block, p_trunc);
  std::printf("bits: raw %ld, compressed %ld (%d blocks x 26), ratio %.3f\n", raw_bits, packed_bits,
              kBlocks, ratio);
  EXPECT_EQ(packed_bits, 22560L * 26);
  EXPECT_NEAR(ratio, 128.0 / 26.0, 1e-12);
  // Measured 30.2 dB on this frame; 26 dB leaves margin for the frame
  // generator, not for the kernel (the kernel is bit-exact above).
  EXPECT_GT(p_block, 26.0);
  EXPECT_LT(p_block, p_trunc);
}

TEST(FrameCompress, RandomAccessReadMatchesStream) {
  const frame_run f = run_tops(navion::test::textured_frame(kRows, kCols, 5));
  std::mt19937 rng(9);
  for (int n = 0; n < 50000; ++n) {
    const int r = rng() % kRows, c = rng() % kCols;
    const int v = navion::kernels::fc::read_pixel<kRows, kCols>(f.words.data(), r, c).to_int();
    ASSERT_EQ(v, f.back[r * kCols + c]) << "pixel (" << r << ", " << c << ")";
  }
}

TEST(FrameCompress, SmallFrameTemplate) {
  // The templates at another size: 8 x 12, every pixel value pattern random.
  constexpr int R = 8, C = 12;
  std::mt19937 rng(13);
  for (int n = 0; n < 200; ++n) {
    std::vector<std::uint8_t> img(R * C);
    for (auto& p : img) p = static_cast<std::uint8_t>(rng());
    fc::word words[fc::grid<R, C>::kBlocks];
    std::uint8_t back[R * C];
    navion::kernels::compress_frame<R, C>(img.data(), words);
    navion::kernels::decompress_frame<R, C>(words, back);
    const auto ref = reference_compress(img, R, C);
    const auto back_ref = reference_decompress(ref, R, C);
    for (int k = 0; k < fc::grid<R, C>::kBlocks; ++k)
      ASSERT_EQ(word_bits(words[k]), reference_word(ref[k]));
    for (int k = 0; k < R * C; ++k) ASSERT_EQ(back[k], back_ref[k]);
  }
}

}  // namespace
