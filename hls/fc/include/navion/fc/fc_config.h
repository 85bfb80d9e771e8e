// Sizes of the FC tops: one 752 x 480 frame (the chip's and the
// co-simulation's size: the cosim tests run the full frame).
#pragma once

#include "navion/fc/fc_format.h"

namespace navion::tops {
inline constexpr int kFrameRows = 480;
inline constexpr int kFrameCols = 752;
using frame_grid = kernels::fc::grid<kFrameRows, kFrameCols>;
inline constexpr int kFrameBlocks = frame_grid::kBlocks;  // 22,560 words of 26 bits
}  // namespace navion::tops
