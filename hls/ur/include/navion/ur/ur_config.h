// Sizes of the UR tops: the chip's 752 x 480 frame through a remap grid of
// 8-pixel cells (61 x 95 nodes), and the co-simulation size 128 x 96
// (13 x 17 nodes).
#pragma once

#include "navion/fc/fc_format.h"
#include "navion/ur/ur_remap.h"

namespace navion::tops {
inline constexpr int kUrRows = 480;
inline constexpr int kUrCols = 752;
inline constexpr int kUrGrid = 3;  // 8-pixel cells
using ur_dims = kernels::ur::grid_dims<kUrRows, kUrCols, kUrGrid>;
inline constexpr int kUrNodes = ur_dims::kNodes;                               // 5,795
inline constexpr int kUrWords = kernels::fc::grid<kUrRows, kUrCols>::kBlocks;  // 22,560
inline constexpr int kUrSmallRows = 96;
inline constexpr int kUrSmallCols = 128;
using ur_small_dims = kernels::ur::grid_dims<kUrSmallRows, kUrSmallCols, kUrGrid>;
inline constexpr int kUrSmallNodes = ur_small_dims::kNodes;                                   // 221
inline constexpr int kUrSmallWords = kernels::fc::grid<kUrSmallRows, kUrSmallCols>::kBlocks;  // 768
}  // namespace navion::tops
