// UR and FC fused (undistort_rectify_compress): the rectified frame
// compressed in UR's own pass. Its C simulation against the two passes it
// replaces (undistort_rectify into an 8-bit frame, then compress_frame), and
// its RTL against its C simulation, bit-exact on every word of a 128 x 96
// frame, on a lens-like grid (the band path) and a random grid (the direct
// path). Cycles per frame reported: the band path stays below 1.2 cycles per
// pixel, as UR alone, so the compression costs no pass of its own.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>

#include "navion/fc/fc_compress.h"
#include "navion/test/test_images.h"
#include "navion/ur/ur_tops.h"
#include "ur_test_grids.h"
#include "ur_remap_fc_small_rtl.h"

namespace {

using navion::kernels::fc::word;
using navion::kernels::ur::node;
constexpr int kRows = navion::tops::kUrSmallRows;
constexpr int kCols = navion::tops::kUrSmallCols;
constexpr int kWords = navion::tops::kUrSmallWords;

double check(const cv::Mat& frame, const std::vector<node>& x, const std::vector<node>& y,
             const char* what) {
  std::vector<word> src(kWords);
  navion::kernels::compress_frame<kRows, kCols>(frame.ptr<std::uint8_t>(), src.data());
  // The reference: UR into 8 bits, then FC.
  std::vector<std::uint8_t> rect(kRows * kCols);
  navion_ur_small_top(src.data(), x.data(), y.data(), rect.data());
  std::vector<word> ref(kWords);
  navion::kernels::compress_frame<kRows, kCols>(rect.data(), ref.data());
  std::vector<word> a(kWords, word(1)), b(kWords, word(2));
  navion_ur_fc_small_top(src.data(), x.data(), y.data(), a.data());
  rtl::navion_ur_fc_small_top(src.data(), x.data(), y.data(), b.data());
  int bad_ref = 0, bad_rtl = 0;
  for (int i = 0; i < kWords; ++i) {
    if (a[i].to_int64() != ref[i].to_int64() && ++bad_ref <= 5)
      ADD_FAILURE() << what << ": word " << i << " fused " << a[i].to_int64() << " two passes "
                    << ref[i].to_int64();
    if (a[i].to_int64() != b[i].to_int64() && ++bad_rtl <= 5)
      ADD_FAILURE() << what << ": word " << i << " C-sim " << a[i].to_int64() << " RTL "
                    << b[i].to_int64();
  }
  EXPECT_EQ(bad_ref, 0) << what << ": fused against UR then FC";
  EXPECT_EQ(bad_rtl, 0) << what << ": RTL against C-sim";
  const auto cycles = rtl::navion_ur_fc_small_top_cycles();
  std::printf("[ measured ] %s: %llu cycles/frame (%.2f cycles/pixel)\n", what,
              static_cast<unsigned long long>(cycles), double(cycles) / (kRows * kCols));
  return double(cycles) / (kRows * kCols);
}

}  // namespace

TEST(CosimUrFc, LensGridBitExact) {
  const navion::test::ur_grid g = navion::test::ur_lens_grid();
  EXPECT_LT(check(navion::test::textured_frame(kRows, kCols, 61), g.x, g.y, "lens grid"), 1.2);
}

TEST(CosimUrFc, RandomGridBitExact) {
  const navion::test::ur_grid g = navion::test::ur_random_grid(19);
  EXPECT_GE(check(navion::test::noise_frame(kRows, kCols, 62), g.x, g.y, "random grid"), 4.0);
}
