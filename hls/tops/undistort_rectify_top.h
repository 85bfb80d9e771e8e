// Synthesizable entry points of UR: one 752 x 480 frame rectified through a
// remap grid of 8-pixel cells (61 x 95 nodes), from its compressed frame
// buffer into an 8-bit frame (which frame compression then stores for SM).
// A 128 x 96 variant (13 x 17 nodes) is the co-simulation size.
#pragma once

#include <cstdint>

#include "navion/kernels/undistort_rectify.h"

namespace navion::tops {
inline constexpr int kUrRows = 480;
inline constexpr int kUrCols = 752;
inline constexpr int kUrGrid = 3;  // 8-pixel cells
using ur_dims = kernels::ur::grid_dims<480, 752, 3>;
inline constexpr int kUrNodes = ur_dims::kNodes;  // 5,795
inline constexpr int kUrSmallRows = 96;
inline constexpr int kUrSmallCols = 128;
using ur_small_dims = kernels::ur::grid_dims<96, 128, 3>;
inline constexpr int kUrSmallNodes = ur_small_dims::kNodes;  // 221
}  // namespace navion::tops

// src: compressed raw frame; map_x / map_y: source position of every 8th
// rectified pixel (raster order of nodes, 20-bit values with 8 fraction bits
// in 32-bit words); out: rectified frame, 8 bits, raster order.
extern "C" void navion_ur_top(const navion::kernels::fc::word src[22560],
                              const navion::kernels::ur::node map_x[5795],
                              const navion::kernels::ur::node map_y[5795],
                              std::uint8_t out[480 * 752]);
extern "C" void navion_ur_small_top(const navion::kernels::fc::word src[768],
                                    const navion::kernels::ur::node map_x[221],
                                    const navion::kernels::ur::node map_y[221],
                                    std::uint8_t out[96 * 128]);
