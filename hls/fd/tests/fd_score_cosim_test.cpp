// Shi-Tomasi score in RTL against C simulation: every pixel's score and the
// returned maximum must be bit-exact on rendered and noise 752 x 480 frames.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "navion/test/cosim_report.h"
#include "fd_score_rtl.h"
#include "navion/test/test_images.h"

namespace {

constexpr int kRows = navion::tops::kScoreRows;
constexpr int kCols = navion::tops::kScoreCols;
using score_t = navion::tops::score_t;

void check_frame(const std::vector<std::uint8_t>& pixels, const char* what) {
  std::vector<score_t> native(pixels.size()), rtl_scores(pixels.size());
  const std::uint32_t best_native = navion_shi_tomasi_top(pixels.data(), native.data());
  const auto t0 = std::chrono::steady_clock::now();
  const std::uint32_t best_rtl = rtl::navion_shi_tomasi_top(pixels.data(), rtl_scores.data());
  const auto t1 = std::chrono::steady_clock::now();
  const std::uint64_t cycles = rtl::navion_shi_tomasi_top_cycles();
  EXPECT_EQ(best_rtl, best_native) << what << ": maximum score";
  int mismatches = 0;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const auto a = static_cast<std::int64_t>(native[i].raw()),
               b = static_cast<std::int64_t>(rtl_scores[i].raw());
    if (a != b && ++mismatches <= 5) {
      ADD_FAILURE() << what << ": pixel (" << i / kCols << ", " << i % kCols << ") C-sim " << a
                    << " RTL " << b;
    }
  }
  EXPECT_EQ(mismatches, 0) << what << ": scores differ";
  const double secs = std::chrono::duration<double>(t1 - t0).count();
  std::printf("%s: %llu cycles/frame (%.2f cycles/pixel, Verilator %.2f Mcycles/s), best raw %u\n",
              what, static_cast<unsigned long long>(cycles), double(cycles) / (kRows * kCols),
              cycles / secs / 1e6, best_rtl);
}

TEST(CosimShiTomasi, RenderedFrameBitExact) {
  check_frame(navion::test::to_vector(navion::test::textured_frame(kRows, kCols, 5)),
              "textured frame");
}

TEST(CosimShiTomasi, NoiseFrameBitExact) {
  check_frame(navion::test::to_vector(navion::test::noise_frame(kRows, kCols, 6)), "noise frame");
}

TEST(CosimShiTomasi, ReportsRegistersAndMemory) {
  const navion::cosim::ModuleFigures f = navion::cosim::read_stats(NAVION_FD_SCORE_STATS);
  std::printf("shi_tomasi: %d states, %llu register bits, %llu memory bits\n", f.states,
              static_cast<unsigned long long>(f.register_bits),
              static_cast<unsigned long long>(f.memory_bits));
  // Two pixel line buffers and the gradient-product line buffers of 752 columns.
  EXPECT_GE(f.memory_bits, 2u * 752u * 8u);
}

}  // namespace
