// Frame compression (paper 4.1) in RTL against C simulation: the packed
// 26-bit block words and the decompressed frame must be bit-exact on rendered
// and noise frames of the full 752 x 480 size.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "navion/test/cosim_report.h"
#include "fc_compress_rtl.h"
#include "fc_decompress_rtl.h"
#include "navion/test/test_images.h"

namespace {

using navion::kernels::fc::word;
constexpr int kRows = navion::tops::kFrameRows;
constexpr int kCols = navion::tops::kFrameCols;
constexpr int kBlocks = navion::tops::kFrameBlocks;

std::uint64_t bits(const word& w) { return static_cast<std::uint64_t>(w.to_int64()); }

void check_frame(const std::vector<std::uint8_t>& pixels, const char* what) {
  std::vector<word> native(kBlocks), rtl_words(kBlocks);
  navion_frame_compress_top(pixels.data(), native.data());
  const auto t0 = std::chrono::steady_clock::now();
  rtl::navion_frame_compress_top(pixels.data(), rtl_words.data());
  const auto t1 = std::chrono::steady_clock::now();
  const std::uint64_t ccycles = rtl::navion_frame_compress_top_cycles();
  int mismatches = 0;
  for (int i = 0; i < kBlocks; ++i) {
    if (bits(native[i]) != bits(rtl_words[i]) && ++mismatches <= 5) {
      ADD_FAILURE() << what << ": block " << i << " C-sim 0x" << std::hex << bits(native[i])
                    << " RTL 0x" << bits(rtl_words[i]);
    }
  }
  EXPECT_EQ(mismatches, 0) << what << ": block words differ";

  std::vector<std::uint8_t> back_native(pixels.size()), back_rtl(pixels.size());
  navion_frame_decompress_top(native.data(), back_native.data());
  rtl::navion_frame_decompress_top(native.data(), back_rtl.data());
  const std::uint64_t dcycles = rtl::navion_frame_decompress_top_cycles();
  int pixel_mismatches = 0;
  for (size_t i = 0; i < pixels.size(); ++i) pixel_mismatches += back_native[i] != back_rtl[i];
  EXPECT_EQ(pixel_mismatches, 0) << what << ": decompressed pixels differ";

  const double secs = std::chrono::duration<double>(t1 - t0).count();
  std::printf(
      "%s: compress %llu cycles/frame (%.2f cycles/pixel, Verilator %.2f Mcycles/s), decompress "
      "%llu cycles/frame\n",
      what, static_cast<unsigned long long>(ccycles), double(ccycles) / (kRows * kCols),
      ccycles / secs / 1e6, static_cast<unsigned long long>(dcycles));
}

TEST(CosimFrameCompress, RenderedFrameBitExact) {
  check_frame(navion::test::to_vector(navion::test::textured_frame(kRows, kCols, 3)),
              "textured frame");
}

TEST(CosimFrameCompress, NoiseFrameBitExact) {
  check_frame(navion::test::to_vector(navion::test::noise_frame(kRows, kCols, 4)), "noise frame");
}

TEST(CosimFrameCompress, ReportsRegistersAndMemory) {
  for (const char* path : {NAVION_FC_COMPRESS_STATS, NAVION_FC_DECOMPRESS_STATS}) {
    const navion::cosim::ModuleFigures f = navion::cosim::read_stats(path);
    std::printf("%s: %d states, %llu register bits, %llu memory bits\n", path, f.states,
                static_cast<unsigned long long>(f.register_bits),
                static_cast<unsigned long long>(f.memory_bits));
    EXPECT_GT(f.register_bits, 0u);
  }
  // The compressor keeps three line buffers of 188 x 20 bits (the paper's 1.4 kB of 5-bit rows).
  const navion::cosim::ModuleFigures c = navion::cosim::read_stats(NAVION_FC_COMPRESS_STATS);
  EXPECT_GE(c.memory_bits, 3u * 188u * 20u);
}

}  // namespace
