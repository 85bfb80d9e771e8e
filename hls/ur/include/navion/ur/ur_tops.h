// Synthesizable entry points of UR (tops/ur_remap*_top.cpp): one frame
// rectified through a remap grid, from its compressed frame buffer into an
// 8-bit frame (which frame compression then stores for SM), at the chip's
// size and at the co-simulation size (ur_config.h); and at the co-simulation
// size, UR and FC fused: the rectified frame compressed in the same pass.
#pragma once

#include <cstdint>

#include "navion/ur/ur_config.h"
#include "navion/ur/ur_remap.h"

// src: compressed raw frame; map_x / map_y: source position of every 8th
// rectified pixel (raster order of nodes, 20-bit values with 8 fraction bits
// in 32-bit words); out: rectified frame, 8 bits, raster order.
extern "C" void navion_ur_top(const navion::kernels::fc::word src[navion::tops::kUrWords],
                              const navion::kernels::ur::node map_x[navion::tops::kUrNodes],
                              const navion::kernels::ur::node map_y[navion::tops::kUrNodes],
                              std::uint8_t out[navion::tops::kUrRows * navion::tops::kUrCols]);
extern "C" void navion_ur_small_top(
    const navion::kernels::fc::word src[navion::tops::kUrSmallWords],
    const navion::kernels::ur::node map_x[navion::tops::kUrSmallNodes],
    const navion::kernels::ur::node map_y[navion::tops::kUrSmallNodes],
    std::uint8_t out[navion::tops::kUrSmallRows * navion::tops::kUrSmallCols]);
// src, map_x, map_y as above; words: the rectified frame compressed (as
// compress_frame of navion_ur_small_top's out).
extern "C" void navion_ur_fc_small_top(
    const navion::kernels::fc::word src[navion::tops::kUrSmallWords],
    const navion::kernels::ur::node map_x[navion::tops::kUrSmallNodes],
    const navion::kernels::ur::node map_y[navion::tops::kUrSmallNodes],
    navion::kernels::fc::word words[navion::tops::kUrSmallWords]);
