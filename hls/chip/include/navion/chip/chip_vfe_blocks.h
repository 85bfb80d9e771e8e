// The VFE's blocks as the chip instantiates them: each kernel at the chip's
// full size (752 x 480, 200 features) behind a function kept as a
// sub-module (NAVION_NO_INLINE: rtl_gen instantiates it in the chip top with
// a start/done handshake and hands it the top's memories). The bodies are
// those of the blocks' standalone tops (hls/<block>/tops/).
#pragma once

#include <cstdint>

#include "navion/fc/fc_compress.h"
#include "navion/fc/fc_config.h"
#include "navion/fd/fd_tops.h"
#include "navion/ft/ft_tops.h"
#include "navion/gv/gv_tops.h"
#include "navion/hls_pragmas.h"
#include "navion/sm/sm_tops.h"
#include "navion/ur/ur_tops.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

using fc::word;
using ft_coord = lk::coord;
using fd_coord = fd::coord;
using sm_coord = sm::coord;
using sm_disp = sm::disp;
using gv_point = gvk::point;
using gv_bearing = gvk::bearing;
using gv_rot = gvk::rot;

inline constexpr int kRows = tops::kFrameRows;
inline constexpr int kCols = tops::kFrameCols;
inline constexpr int kPixels = kRows * kCols;
inline constexpr int kWords = tops::kFrameBlocks;
inline constexpr int kTracks = tops::kFtFeatures;  // 200: FT, FD, SM and GV alike
static_assert(kTracks == tops::kFdFeatures && kTracks == tops::kSmFeatures &&
              kTracks == tops::kGvMaxMatches);
inline constexpr int kCandidates = tops::kFdCandidates;
inline constexpr int kCells = tops::kFdCells;
inline constexpr int kUrNodes = tops::kUrNodes;

NAVION_NO_INLINE static inline void blk_ft_pyramid(const std::uint8_t pixels[kPixels],
                                                   word l0[tops::kFtWords0],
                                                   std::uint8_t l1[tops::kFtPixels1],
                                                   std::uint8_t l2[tops::kFtPixels2]) {
  build_pyramid<tops::kFtRows, tops::kFtCols, tops::kFtLevels>(pixels, l0, l1, l2);
}

NAVION_NO_INLINE static inline void blk_ft_track(
    const word p0[tops::kFtWords0], const std::uint8_t p1[tops::kFtPixels1],
    const std::uint8_t p2[tops::kFtPixels2], const word n0[tops::kFtWords0],
    const std::uint8_t n1[tops::kFtPixels1], const std::uint8_t n2[tops::kFtPixels2],
    const ft_coord prev_x[kTracks], const ft_coord prev_y[kTracks], ft_coord next_x[kTracks],
    ft_coord next_y[kTracks], std::uint8_t status[kTracks], int count, int max_iterations, int eps2,
    int min_eig2, int max_sad) {
  const lk::params prm{max_iterations, eps2, min_eig2, max_sad};
  lk_track<tops::kFtRows, tops::kFtCols, tops::kFtLevels, tops::kFtWindow, tops::kFtFeatures,
           tops::kFtIterations>(p0, p1, p2, n0, n1, n2, prev_x, prev_y, next_x, next_y, status,
                                count, prm);
}

// The candidates' scores stay inside FD (selection reads positions only).
NAVION_NO_INLINE static inline int blk_fd_detect(const std::uint8_t pixels[kPixels],
                                                 std::uint16_t cand_x[kCandidates],
                                                 std::uint16_t cand_y[kCandidates],
                                                 std::uint8_t cand_count[kCells], int border,
                                                 int quality_raw, int min_score) {
  fd::score cand_score[kCandidates];
  const fd::params prm{border, quality_raw, min_score, 0};
  return fd_detect<tops::kFdRows, tops::kFdCols, tops::kFdGridCols, tops::kFdGridRows,
                   tops::kFdPerCell>(pixels, cand_x, cand_y, cand_score, cand_count, prm);
}

NAVION_NO_INLINE static inline int blk_fd_select(const std::uint16_t cand_x[kCandidates],
                                                 const std::uint16_t cand_y[kCandidates],
                                                 const std::uint8_t cand_count[kCells],
                                                 const fd_coord ex_x[kTracks],
                                                 const fd_coord ex_y[kTracks], int n_existing,
                                                 int needed, std::uint16_t out_x[kTracks],
                                                 std::uint16_t out_y[kTracks], int min_dist2) {
  const fd::params prm{0, 0, 0, min_dist2};
  return fd_select<tops::kFdRows, tops::kFdCols, tops::kFdGridCols, tops::kFdGridRows,
                   tops::kFdPerCell, tops::kFdFeatures>(cand_x, cand_y, cand_count, ex_x, ex_y,
                                                        n_existing, needed, out_x, out_y, prm);
}

NAVION_NO_INLINE static inline void blk_fd_refine(const std::uint8_t pixels[kPixels],
                                                  const std::uint16_t x[kTracks],
                                                  const std::uint16_t y[kTracks], int n,
                                                  fd_coord out_x[kTracks], fd_coord out_y[kTracks],
                                                  int iterations, int eps2_raw) {
  const fd::refine_params prm{iterations, eps2_raw};
  fd_refine<tops::kFdRows, tops::kFdCols, tops::kFdRefineHalfWindow, tops::kFdFeatures>(
      pixels, x, y, n, out_x, out_y, prm);
}

NAVION_NO_INLINE static inline void blk_fc_compress(const std::uint8_t pixels[kPixels],
                                                    word blocks[kWords]) {
  compress_frame<kRows, kCols>(pixels, blocks);
}

// UR and FC in one pass: the rectified frame compressed as it streams out.
NAVION_NO_INLINE static inline void blk_ur_compress(const word src[kWords],
                                                    const ur::node map_x[kUrNodes],
                                                    const ur::node map_y[kUrNodes],
                                                    word out[kWords]) {
  undistort_rectify_compress<tops::kUrRows, tops::kUrCols, tops::kUrGrid>(src, map_x, map_y, out);
}

NAVION_NO_INLINE static inline void blk_sm_match(
    const word left[kWords], const word right[kWords], const sm_coord x[kTracks],
    const sm_coord y[kTracks], sm_disp disparity[kTracks], std::uint8_t row_offset[kTracks],
    std::uint8_t status[kTracks], int count, int max_ssd, int min_contrast, int min_disp,
    int max_disp, int subpixel) {
  const sm::params prm{max_ssd, min_contrast, min_disp, max_disp, subpixel};
  stereo_match<tops::kSmRows, tops::kSmCols, tops::kSmTemplateCols, tops::kSmTemplateRows,
               tops::kSmSearchCols, tops::kSmSearchRows, tops::kSmFeatures>(
      left, right, x, y, disparity, row_offset, status, count, prm);
}

NAVION_NO_INLINE static inline void blk_gv_mono(const gv_bearing f_prev[3 * kTracks],
                                                const gv_bearing f_curr[3 * kTracks],
                                                const gv_rot R[9], int n, int max_iterations,
                                                int min_inliers, int thr2_raw, std::uint32_t seed,
                                                const std::uint8_t needed_for[kTracks + 1],
                                                std::uint8_t inliers[kTracks], std::int32_t t[3],
                                                std::int32_t result[3]) {
  const gvk::result r = ransac_mono2<tops::kGvMaxMatches, tops::kGvMaxIterations>(
      f_prev, f_curr, R, n, max_iterations, min_inliers, thr2_raw, seed, needed_for, inliers, t);
  result[0] = r.status;
  result[1] = r.inliers;
  result[2] = r.iterations;
}

NAVION_NO_INLINE static inline void blk_gv_stereo(
    const gv_point p_prev[3 * kTracks], const gv_point p_curr[3 * kTracks], const gv_rot R[9],
    int n, int max_iterations, int min_inliers, int threshold_raw, std::uint32_t seed,
    const std::uint8_t needed_for[kTracks + 1], std::uint8_t inliers[kTracks], std::int32_t t[3],
    std::int32_t result[3]) {
  const gvk::result r = ransac_stereo1<tops::kGvMaxMatches, tops::kGvMaxIterations>(
      p_prev, p_curr, R, n, max_iterations, min_inliers, threshold_raw, seed, needed_for, inliers,
      t);
  result[0] = r.status;
  result[1] = r.inliers;
  result[2] = r.iterations;
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
