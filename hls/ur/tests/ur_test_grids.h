// Remap grids of the 128 x 96 co-simulation size for the UR tests: a
// lens-like grid (radial distortion about the centre, some nodes outside
// the frame; within the band cache) and a random grid (the direct path).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "navion/ur/ur_tops.h"

namespace navion::test {

struct ur_grid {
  std::vector<kernels::ur::node> x, y;
};

inline ur_grid ur_lens_grid() {
  constexpr int kNodes = tops::kUrSmallNodes;
  constexpr int kNodeCols = tops::ur_small_dims::kCols;
  ur_grid g;
  for (int k = 0; k < kNodes; ++k) {
    const int col = k % kNodeCols, row = k / kNodeCols;
    const double u = col * 8.0, v = row * 8.0;
    const double du = (u - 64) / 64, dv = (v - 48) / 64, r2 = du * du + dv * dv;
    const double s = 1 - 0.2 * r2;
    g.x.push_back(kernels::ur::to_node(64 + du * 64 * s + 0.3));
    g.y.push_back(kernels::ur::to_node(48 + dv * 64 * s - 0.2));
  }
  return g;
}

inline ur_grid ur_random_grid(int seed) {
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  ur_grid g;
  for (int k = 0; k < tops::kUrSmallNodes; ++k) {
    g.x.push_back(kernels::ur::to_node(rng.uniform(-10.0, tops::kUrSmallCols + 10.0)));
    g.y.push_back(kernels::ur::to_node(rng.uniform(-10.0, tops::kUrSmallRows + 10.0)));
  }
  return g;
}

}  // namespace navion::test
