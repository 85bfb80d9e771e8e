// Synthesizable entry points of FD at the maximum configuration: the
// candidate list of a 752 x 480 frame on a 7 x 5 grid, 52 candidates per
// cell (1,820), and the selection of up to 200 features from it around up
// to 200 existing ones. A 64 x 48 variant (4 x 2 cells of 8 candidates, 16
// features) is the co-simulation size.
#pragma once

#include <cstdint>

#include "navion/kernels/shi_tomasi_grid.h"

namespace navion::tops {
inline constexpr int kFdRows = 480;
inline constexpr int kFdCols = 752;
inline constexpr int kFdGridCols = 7;
inline constexpr int kFdGridRows = 5;
inline constexpr int kFdPerCell = 52;                                         // 1824 / 35
inline constexpr int kFdCandidates = kFdGridCols * kFdGridRows * kFdPerCell;  // 1,820
inline constexpr int kFdFeatures = 200;
inline constexpr int kFdRefineHalfWindow = 5;  // golden's subpixel_half_window
inline constexpr int kFdSmallRows = 48;
inline constexpr int kFdSmallCols = 64;
inline constexpr int kFdSmallCandidates = 4 * 2 * 8;
inline constexpr int kFdSmallFeatures = 16;
using fd_score = kernels::fd::score;
using fd_coord = kernels::fd::coord;
}  // namespace navion::tops

// pixels: raster order; the candidate list per cell; returns the number of
// candidates.
extern "C" int navion_fd_detect_top(const std::uint8_t pixels[480 * 752],
                                    std::uint16_t cand_x[1820], std::uint16_t cand_y[1820],
                                    navion::tops::fd_score cand_score[1820],
                                    std::uint8_t cand_count[35], int border, int quality_raw,
                                    int min_score);

// Returns the number of features chosen into out_x / out_y.
extern "C" int navion_fd_select_top(const std::uint16_t cand_x[1820],
                                    const std::uint16_t cand_y[1820],
                                    const std::uint8_t cand_count[35],
                                    const navion::tops::fd_coord ex_x[200],
                                    const navion::tops::fd_coord ex_y[200], int n_existing,
                                    int needed, std::uint16_t out_x[200], std::uint16_t out_y[200],
                                    int min_dist2);

// Subpixel refinement of the n (<= 200) selected corners (x, y) on the
// frame; positions out at 8 fraction bits. iterations <= 64; eps2_raw is
// epsilon^2 at 24 fraction bits.
extern "C" void navion_fd_refine_top(const std::uint8_t pixels[480 * 752], const std::uint16_t x[200],
                                     const std::uint16_t y[200], int n,
                                     navion::tops::fd_coord out_x[200],
                                     navion::tops::fd_coord out_y[200], int iterations,
                                     int eps2_raw);
extern "C" void navion_fd_refine_small_top(const std::uint8_t pixels[48 * 64],
                                           const std::uint16_t x[16], const std::uint16_t y[16],
                                           int n, navion::tops::fd_coord out_x[16],
                                           navion::tops::fd_coord out_y[16], int iterations,
                                           int eps2_raw);

extern "C" int navion_fd_detect_small_top(const std::uint8_t pixels[48 * 64],
                                          std::uint16_t cand_x[64], std::uint16_t cand_y[64],
                                          navion::tops::fd_score cand_score[64],
                                          std::uint8_t cand_count[8], int border, int quality_raw,
                                          int min_score);
extern "C" int navion_fd_select_small_top(const std::uint16_t cand_x[64],
                                          const std::uint16_t cand_y[64],
                                          const std::uint8_t cand_count[8],
                                          const navion::tops::fd_coord ex_x[16],
                                          const navion::tops::fd_coord ex_y[16], int n_existing,
                                          int needed, std::uint16_t out_x[16],
                                          std::uint16_t out_y[16], int min_dist2);
