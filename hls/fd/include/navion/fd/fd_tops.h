// Synthesizable entry points of FD (tops/fd_*_top.cpp): candidate detection,
// selection and subpixel refinement at the chip's size and at the
// co-simulation size (fd_config.h), and the Shi-Tomasi score of one frame.
// The RTL wrappers generated for these tops have the same signatures.
#pragma once

#include <cstdint>

#include "navion/fd/fd_config.h"
#include "navion/fd/fd_detect.h"
#include "navion/fd/fd_refine.h"
#include "navion/fd/fd_score.h"
#include "navion/fd/fd_select.h"

namespace navion::tops {
using fd_score = kernels::fd::score;
using fd_coord = kernels::fd::coord;
using score_widths = kernels::st::widths<8>;
using score_t = score_widths::score;  // fixed<25, 24, false>: lambda_min, 1 fraction bit
}  // namespace navion::tops

// pixels: raster order; the candidate list per cell; returns the number of
// candidates.
extern "C" int navion_fd_detect_top(
    const std::uint8_t pixels[navion::tops::kFdRows * navion::tops::kFdCols],
    std::uint16_t cand_x[navion::tops::kFdCandidates],
    std::uint16_t cand_y[navion::tops::kFdCandidates],
    navion::tops::fd_score cand_score[navion::tops::kFdCandidates],
    std::uint8_t cand_count[navion::tops::kFdCells], int border, int quality_raw, int min_score);

// Returns the number of features chosen into out_x / out_y.
extern "C" int navion_fd_select_top(const std::uint16_t cand_x[navion::tops::kFdCandidates],
                                    const std::uint16_t cand_y[navion::tops::kFdCandidates],
                                    const std::uint8_t cand_count[navion::tops::kFdCells],
                                    const navion::tops::fd_coord ex_x[navion::tops::kFdFeatures],
                                    const navion::tops::fd_coord ex_y[navion::tops::kFdFeatures],
                                    int n_existing, int needed,
                                    std::uint16_t out_x[navion::tops::kFdFeatures],
                                    std::uint16_t out_y[navion::tops::kFdFeatures], int min_dist2);

// Subpixel refinement of the n (<= 200) selected corners (x, y) on the
// frame; positions out at 8 fraction bits. iterations <= 64; eps2_raw is
// epsilon^2 at 24 fraction bits.
extern "C" void navion_fd_refine_top(
    const std::uint8_t pixels[navion::tops::kFdRows * navion::tops::kFdCols],
    const std::uint16_t x[navion::tops::kFdFeatures],
    const std::uint16_t y[navion::tops::kFdFeatures], int n,
    navion::tops::fd_coord out_x[navion::tops::kFdFeatures],
    navion::tops::fd_coord out_y[navion::tops::kFdFeatures], int iterations, int eps2_raw);

extern "C" void navion_fd_refine_small_top(
    const std::uint8_t pixels[navion::tops::kFdSmallRows * navion::tops::kFdSmallCols],
    const std::uint16_t x[navion::tops::kFdSmallFeatures],
    const std::uint16_t y[navion::tops::kFdSmallFeatures], int n,
    navion::tops::fd_coord out_x[navion::tops::kFdSmallFeatures],
    navion::tops::fd_coord out_y[navion::tops::kFdSmallFeatures], int iterations, int eps2_raw);

extern "C" int navion_fd_detect_small_top(
    const std::uint8_t pixels[navion::tops::kFdSmallRows * navion::tops::kFdSmallCols],
    std::uint16_t cand_x[navion::tops::kFdSmallCandidates],
    std::uint16_t cand_y[navion::tops::kFdSmallCandidates],
    navion::tops::fd_score cand_score[navion::tops::kFdSmallCandidates],
    std::uint8_t cand_count[navion::tops::kFdSmallCells], int border, int quality_raw,
    int min_score);

extern "C" int navion_fd_select_small_top(
    const std::uint16_t cand_x[navion::tops::kFdSmallCandidates],
    const std::uint16_t cand_y[navion::tops::kFdSmallCandidates],
    const std::uint8_t cand_count[navion::tops::kFdSmallCells],
    const navion::tops::fd_coord ex_x[navion::tops::kFdSmallFeatures],
    const navion::tops::fd_coord ex_y[navion::tops::kFdSmallFeatures], int n_existing, int needed,
    std::uint16_t out_x[navion::tops::kFdSmallFeatures],
    std::uint16_t out_y[navion::tops::kFdSmallFeatures], int min_dist2);

// pixels: raster order, 8 bits; scores: lambda_min of every pixel, raster
// order. Returns the raw bits of the largest score (2 * lambda_min).
extern "C" std::uint32_t navion_shi_tomasi_top(
    const std::uint8_t pixels[navion::tops::kScoreRows * navion::tops::kScoreCols],
    navion::tops::score_t scores[navion::tops::kScoreRows * navion::tops::kScoreCols]);
