// Sizes of the SM tops: the chip's maximum configuration (template 51 x 5,
// search region 421 x 5, 200 features on 752 x 480 compressed rectified
// frames) and the co-simulation size (160 x 48, 4 features, same template
// and search).
#pragma once

#include "navion/fc/fc_format.h"

namespace navion::tops {
inline constexpr int kSmRows = 480;
inline constexpr int kSmCols = 752;
inline constexpr int kSmTemplateCols = 51;
inline constexpr int kSmTemplateRows = 5;
inline constexpr int kSmSearchCols = 421;
inline constexpr int kSmSearchRows = 5;
inline constexpr int kSmFeatures = 200;
inline constexpr int kSmWords = kernels::fc::grid<kSmRows, kSmCols>::kBlocks;  // 22,560
inline constexpr int kSmSmallRows = 48;
inline constexpr int kSmSmallCols = 160;
inline constexpr int kSmSmallFeatures = 4;
inline constexpr int kSmSmallWords = kernels::fc::grid<kSmSmallRows, kSmSmallCols>::kBlocks;  // 480
}  // namespace navion::tops
