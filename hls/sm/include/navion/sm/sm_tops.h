// Synthesizable entry points of SM (tops/sm_match*_top.cpp) at the chip's
// size and at the co-simulation size (sm_config.h).
#pragma once

#include <cstdint>

#include "navion/sm/sm_config.h"
#include "navion/sm/sm_match.h"

namespace navion::tops {
using sm_coord = kernels::sm::coord;
using sm_disp = kernels::sm::disp;
}  // namespace navion::tops

// left/right: compressed rectified frames; x/y: rectified left positions;
// disparity (8 fraction bits), row offset of the match and status
// (golden StereoStatus order) per feature; the scalars are sm::params.
extern "C" void navion_sm_top(const navion::kernels::fc::word left[navion::tops::kSmWords],
                              const navion::kernels::fc::word right[navion::tops::kSmWords],
                              const navion::tops::sm_coord x[navion::tops::kSmFeatures],
                              const navion::tops::sm_coord y[navion::tops::kSmFeatures],
                              navion::tops::sm_disp disparity[navion::tops::kSmFeatures],
                              std::uint8_t row_offset[navion::tops::kSmFeatures],
                              std::uint8_t status[navion::tops::kSmFeatures], int count,
                              int max_ssd, int min_contrast, int min_disp, int max_disp,
                              int subpixel);
extern "C" void navion_sm_small_top(
    const navion::kernels::fc::word left[navion::tops::kSmSmallWords],
    const navion::kernels::fc::word right[navion::tops::kSmSmallWords],
    const navion::tops::sm_coord x[navion::tops::kSmSmallFeatures],
    const navion::tops::sm_coord y[navion::tops::kSmSmallFeatures],
    navion::tops::sm_disp disparity[navion::tops::kSmSmallFeatures],
    std::uint8_t row_offset[navion::tops::kSmSmallFeatures],
    std::uint8_t status[navion::tops::kSmSmallFeatures], int count, int max_ssd, int min_contrast,
    int min_disp, int max_disp, int subpixel);
