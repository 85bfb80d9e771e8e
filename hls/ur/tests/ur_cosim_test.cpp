// UR in RTL against C simulation, bit-exact on every pixel of a 128 x 96
// frame: a lens-like remap grid (radial distortion about the centre, some
// nodes outside the frame) and a sheared grid, both within the band cache
// (the one-pixel-per-clock path; the 24 block rows wrap its 16-row ring), and
// a random grid (the direct path). Cycles per frame reported; the band path
// must stay below 1.2 cycles per pixel (the preload and the grid scan on top
// of one per pixel), the direct path is four frame-port reads per pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>

#include "navion/fc/fc_compress.h"
#include "navion/fc/fc_tops.h"
#include "navion/test/test_images.h"
#include "navion/ur/ur_tops.h"
#include "ur_test_grids.h"
#include "ur_remap_small_rtl.h"

namespace {

using navion::kernels::fc::word;
using navion::kernels::ur::node;
constexpr int kRows = navion::tops::kUrSmallRows;
constexpr int kCols = navion::tops::kUrSmallCols;
constexpr int kNodes = navion::tops::kUrSmallNodes;
constexpr int kNodeCols = navion::tops::ur_small_dims::kCols;

double check(const cv::Mat& frame, const std::vector<node>& x, const std::vector<node>& y,
             const char* what) {
  std::vector<word> words(static_cast<std::size_t>(kRows / 4 * kCols / 4));
  navion::kernels::compress_frame<kRows, kCols>(frame.ptr<std::uint8_t>(), words.data());
  std::vector<std::uint8_t> a(kRows * kCols), b(kRows * kCols, 7);
  navion_ur_small_top(words.data(), x.data(), y.data(), a.data());
  rtl::navion_ur_small_top(words.data(), x.data(), y.data(), b.data());
  int bad = 0, zeros = 0;
  for (int i = 0; i < kRows * kCols; ++i) {
    zeros += a[i] == 0;
    if (a[i] != b[i] && ++bad <= 5)
      ADD_FAILURE() << what << ": pixel (" << i / kCols << ", " << i % kCols << ") C-sim "
                    << int(a[i]) << " RTL " << int(b[i]);
  }
  EXPECT_EQ(bad, 0) << what;
  std::printf("[ measured ] %s: %llu cycles/frame (%.2f cycles/pixel), %d pixels from outside\n",
              what, static_cast<unsigned long long>(rtl::navion_ur_small_top_cycles()),
              double(rtl::navion_ur_small_top_cycles()) / (kRows * kCols), zeros);
  return double(rtl::navion_ur_small_top_cycles()) / (kRows * kCols);
}

}  // namespace

TEST(CosimUr, LensGridBitExact) {
  const navion::test::ur_grid g = navion::test::ur_lens_grid();
  EXPECT_LT(check(navion::test::textured_frame(kRows, kCols, 51), g.x, g.y, "lens grid"), 1.2);
}

TEST(CosimUr, ShearedGridBitExact) {
  // Source row = output row + 0.25 (column - 64) + 3: 32 pixel rows of
  // vertical spread across a pixel row, so the band holds up to 12 block rows.
  std::vector<node> x, y;
  for (int k = 0; k < kNodes; ++k) {
    const int col = k % kNodeCols, row = k / kNodeCols;
    const double u = col * 8.0, v = row * 8.0;
    x.push_back(navion::kernels::ur::to_node(u * 0.97 + 1.6));
    y.push_back(navion::kernels::ur::to_node(v + 0.25 * (u - 64) + 3.1));
  }
  EXPECT_LT(check(navion::test::textured_frame(kRows, kCols, 53), x, y, "sheared grid"), 1.2);
}

TEST(CosimUr, RandomGridBitExact) {
  const navion::test::ur_grid g = navion::test::ur_random_grid(9);
  EXPECT_GE(check(navion::test::noise_frame(kRows, kCols, 52), g.x, g.y, "random grid"), 4.0);
}
