// FD: Shi-Tomasi corners on a grid (paper section 2.1) grown from the score
// kernel of fd_score.h, as golden's ShiTomasiDetector
// (golden/vfe/src/shi_tomasi.cpp), split the way the paper reschedules it
// (section 4.4): `fd_detect` pre-detects a keyframe's candidate list while
// FT runs, `fd_select` later picks the features needed from it, masked
// around the features FT (and RANSAC) kept.
//
// fd_detect: the exact least-eigenvalue score of every pixel
// (shi_tomasi_stream_held, one pass, one pixel per cycle: no score frame is
// stored), the best score inside the border, the threshold
// max(quality * best, min_score), the 3x3 local maxima above it (ties broken
// towards the later pixel, as golden), and per grid cell the PER_CELL best
// by falling score (raster order among equal scores: golden's order), kept
// sorted by insertion. GC x GR cells; 7 x 5 x 52 = 1,820 of the chip's 1,824
// candidates.
//
// fd_select: while features are needed, the cell with the fewest features
// (existing ones counted) that still has candidates gives its next candidate
// that keeps min_distance to every existing and every chosen feature.
// Corners are integer pixels; fd_refine then refines them to subpixel
// positions as golden's refine does, in integer arithmetic.
//
// Scores are compared as the score kernel's raw integers (2 lambda_min in
// squared Sobel units); golden's float scores are the same values scaled, so
// the candidates and their order agree except where golden's float rounding
// reorders equal or nearly equal scores.
// This header holds what the three share: the score, coordinate and
// parameter types and the cell of a pixel (fd_detect.h, fd_select.h,
// fd_refine.h hold the kernels).
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/fd/fd_score.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace fd {

using score = st::widths<8>::score;  // fixed<25, 24, false>: raw is 2 lambda_min
using raw_score = integer<25, false>;
using coord = fixed<20, 12, true, TRN, SAT>;  // feature positions (FT format)
inline constexpr int kQualityFrac = 20;       // quality level at 2^-20

// Runtime parameters in raw units.
struct params {
  int border;       // no candidate closer than this to the frame edge, pixels (>= 1)
  int quality_raw;  // quality level * 2^20
  int min_score;    // absolute floor of the raw score (2 lambda_min)
  int min_dist2;    // squared minimum distance at 16 fraction bits (px^2 * 2^16)
};

template <int ROWS, int COLS, int GC, int GR>
NAVION_INLINE int cell_of_pixel(int x, int y) {
  int cx = (x * GC) / COLS;
  int cy = (y * GR) / ROWS;
  cx = cx < 0 ? 0 : (cx > GC - 1 ? GC - 1 : cx);
  cy = cy < 0 ? 0 : (cy > GR - 1 ? GR - 1 : cy);
  return cy * GC + cx;
}

}  // namespace fd

}  // namespace navion::kernels

NAVION_KERNEL_END
