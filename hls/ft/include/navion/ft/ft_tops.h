// Synthesizable entry points of FT (tops/ft_*_top.cpp): the compressed
// pyramid of a frame, and pyramidal LK over its features, at the chip's
// size and at the co-simulation size (ft_config.h).
// The RTL wrappers generated for these tops have the same signatures.
#pragma once

#include <cstdint>

#include "navion/ft/ft_config.h"
#include "navion/ft/ft_pyramid.h"
#include "navion/ft/ft_track.h"

namespace navion::tops {
using ft_coord = kernels::lk::coord;
}  // namespace navion::tops

// pixels: raster order, 8 bits; l0: the compressed frame buffer; l1, l2:
// the 8-bit pyramid levels, raster order.
extern "C" void navion_ft_pyramid_top(
    const std::uint8_t pixels[navion::tops::kFtRows * navion::tops::kFtCols],
    navion::kernels::fc::word l0[navion::tops::kFtWords0],
    std::uint8_t l1[navion::tops::kFtPixels1], std::uint8_t l2[navion::tops::kFtPixels2]);

// p*: previous frame's pyramid, n*: next frame's. next_x/next_y hold the
// initial positions on entry and the tracked ones on return; status per
// feature (0 tracked, 1 out of bounds, 2 low texture, 3 mismatch). The
// scalars are navion::kernels::lk::params in raw units.
extern "C" void navion_ft_track_top(const navion::kernels::fc::word p0[navion::tops::kFtWords0],
                                    const std::uint8_t p1[navion::tops::kFtPixels1],
                                    const std::uint8_t p2[navion::tops::kFtPixels2],
                                    const navion::kernels::fc::word n0[navion::tops::kFtWords0],
                                    const std::uint8_t n1[navion::tops::kFtPixels1],
                                    const std::uint8_t n2[navion::tops::kFtPixels2],
                                    const navion::tops::ft_coord prev_x[navion::tops::kFtFeatures],
                                    const navion::tops::ft_coord prev_y[navion::tops::kFtFeatures],
                                    navion::tops::ft_coord next_x[navion::tops::kFtFeatures],
                                    navion::tops::ft_coord next_y[navion::tops::kFtFeatures],
                                    std::uint8_t status[navion::tops::kFtFeatures], int count,
                                    int max_iterations, int eps2, int min_eig2, int max_sad);

extern "C" void navion_ft_pyramid_small_top(
    const std::uint8_t pixels[navion::tops::kFtSmallRows * navion::tops::kFtSmallCols],
    navion::kernels::fc::word l0[navion::tops::kFtSmallWords0],
    std::uint8_t l1[navion::tops::kFtSmallPixels1], std::uint8_t l2[navion::tops::kFtSmallPixels2]);

extern "C" void navion_ft_track_small_top(
    const navion::kernels::fc::word p0[navion::tops::kFtSmallWords0],
    const std::uint8_t p1[navion::tops::kFtSmallPixels1],
    const std::uint8_t p2[navion::tops::kFtSmallPixels2],
    const navion::kernels::fc::word n0[navion::tops::kFtSmallWords0],
    const std::uint8_t n1[navion::tops::kFtSmallPixels1],
    const std::uint8_t n2[navion::tops::kFtSmallPixels2],
    const navion::tops::ft_coord prev_x[navion::tops::kFtSmallFeatures],
    const navion::tops::ft_coord prev_y[navion::tops::kFtSmallFeatures],
    navion::tops::ft_coord next_x[navion::tops::kFtSmallFeatures],
    navion::tops::ft_coord next_y[navion::tops::kFtSmallFeatures],
    std::uint8_t status[navion::tops::kFtSmallFeatures], int count, int max_iterations, int eps2,
    int min_eig2, int max_sad);
