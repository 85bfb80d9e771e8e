// Sizes of the FT tops: the chip's maximum configuration (752 x 480, 3
// levels, 15 x 15 window, 200 features, 30 iterations per level) and the
// co-simulation size (128 x 96, 8 features, same levels, window and
// iterations).
#pragma once

#include "navion/fc/fc_format.h"

namespace navion::tops {
inline constexpr int kFtRows = 480;
inline constexpr int kFtCols = 752;
inline constexpr int kFtLevels = 3;
inline constexpr int kFtWindow = 15;
inline constexpr int kFtFeatures = 200;
inline constexpr int kFtIterations = 30;
inline constexpr int kFtWords0 = kernels::fc::grid<kFtRows, kFtCols>::kBlocks;  // 22,560
inline constexpr int kFtPixels1 = (kFtRows / 2) * (kFtCols / 2);                // level 1, 8-bit
inline constexpr int kFtPixels2 = (kFtRows / 4) * (kFtCols / 4);                // level 2, 8-bit

inline constexpr int kFtSmallRows = 96;
inline constexpr int kFtSmallCols = 128;
inline constexpr int kFtSmallFeatures = 8;
inline constexpr int kFtSmallWords0 =
    kernels::fc::grid<kFtSmallRows, kFtSmallCols>::kBlocks;  // 768
inline constexpr int kFtSmallPixels1 = (kFtSmallRows / 2) * (kFtSmallCols / 2);
inline constexpr int kFtSmallPixels2 = (kFtSmallRows / 4) * (kFtSmallCols / 4);
}  // namespace navion::tops
