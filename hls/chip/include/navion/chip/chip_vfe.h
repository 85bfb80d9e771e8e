// The chip's vision front end: the control of golden's VisionFrontEnd
// (golden/vfe/src/frontend.cpp) as synthesizable C++, around the blocks of
// chip_vfe_blocks.h, on the memories it holds (vfe_state): the two FT
// pyramids (ping-pong), the left frame, the compressed raw pair and the
// compressed rectified pair, FD's candidate list, and the tracking data
// memory (one row per feature: id, position, age, bearing and 3D point at the
// last keyframe, this keyframe's stereo match).
//
// One call of vfe_frame processes one frame, in golden's order: FT's pyramid;
// FD's candidate list first when the keyframe interval has passed (pre-
// detection); FT tracking from the gyro prediction and the compaction of the
// memory; the keyframe decision; at a keyframe mono RANSAC, UR, SM, stereo
// RANSAC, aging, FD's selection (and refinement) of new features and SM of
// them. Point geometry (undistortion, bearings, prediction, rectification,
// triangulation) is binary64 in golden's operation order
// (chip_geometry.h), positions are the kernels' fixed<20,12> coordinates
// (golden keeps them as float: every value FT and FD produce is one of
// them), and RANSAC's iteration budget is golden's ransac_iterations.
#pragma once

#include <cstdint>

#include "navion/chip/chip_geometry.h"
#include "navion/chip/chip_vfe_blocks.h"
#include "navion/chip/chip_vfe_params.h"
#include "navion/common/mat3.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

using m3d = so3k::m3<double>;

// Frame status (golden FrameStatus).
inline constexpr int kFrameOk = 0;
inline constexpr int kFrameAllTracksLost = 1;
inline constexpr int kFrameNoFeatures = 2;

// The tracking data memory.
struct track_memory {
  std::uint32_t id[kTracks];
  ft_coord x[kTracks], y[kTracks];
  std::uint8_t age[kTracks];
  double f_kf[3 * kTracks];
  std::uint8_t has_p_kf[kTracks];
  double p_kf[3 * kTracks];
  std::uint8_t st_status[kTracks];
  double st_left[2 * kTracks], st_right[2 * kTracks];
  double st_disparity[kTracks], st_depth[kTracks];
  double st_p[3 * kTracks];
  int count;
};

// Everything the front end holds from frame to frame, and its scratch.
static_assert(tops::kFtWords0 == kWords,
              "the pyramid's level 0 is the compressed left frame UR reads");
struct vfe_state {
  // FT pyramids: A and B alternate as previous and current.
  word pyr_a0[tops::kFtWords0], pyr_b0[tops::kFtWords0];
  std::uint8_t pyr_a1[tops::kFtPixels1], pyr_b1[tops::kFtPixels1];
  std::uint8_t pyr_a2[tops::kFtPixels2], pyr_b2[tops::kFtPixels2];
  bool cur_b;  // the current frame's pyramid is B
  // Frames of a keyframe: the compressed raw right frame (UR's input; the
  // left one is the current pyramid's level 0, compressed as FC does) and
  // the compressed rectified pair (SM's input; UR compresses as it goes).
  word raw_right[kWords];
  word rect_left[kWords], rect_right[kWords];
  // UR's remap grids (configuration memories, written by the host).
  ur::node map_lx[kUrNodes], map_ly[kUrNodes], map_rx[kUrNodes], map_ry[kUrNodes];
  // FD's candidate list.
  std::uint16_t cand_x[kCandidates], cand_y[kCandidates];
  std::uint8_t cand_count[kCells];
  track_memory tracks;
  // Control.
  bool first;
  std::int64_t last_kf_ns, last_ns;
  std::uint32_t next_id, keyframes;
  m3d R_ckf_c;
  // Scratch of the blocks' ports.
  ft_coord px[kTracks], py[kTracks], qx[kTracks], qy[kTracks];
  std::uint8_t status[kTracks];
  fd_coord ex[kTracks], ey[kTracks], rx[kTracks], ry[kTracks];
  std::uint16_t ox[kTracks], oy[kTracks];
  sm_coord sx[kTracks], sy[kTracks];
  sm_disp sd[kTracks];
  std::uint8_t sro[kTracks], sst[kTracks];
  gv_bearing fa[3 * kTracks], fb[3 * kTracks];
  gv_point pa[3 * kTracks], pb[3 * kTracks];
  gv_rot R[9];
  std::uint8_t budget[kTracks + 1], inliers[kTracks];
  std::uint8_t drop[kTracks];
  std::int16_t index[kTracks];
  double rect_px[2 * kTracks];
};

struct ransac_out {
  int status, inliers, iterations;
  std::int32_t t[3];
};

// What the front end reports for a frame (golden FrameOutput); the features
// are the track memory after the frame (stereo fields valid at keyframes).
struct vfe_frame_out {
  bool keyframe, predetected;
  int status, tracked, lost, mono_removed, stereo_removed, aged_out, detected;
  int detect_ok;
  ransac_out mono, stereo;
  double R_ckf_c[9];
  double xn[2 * kTracks];  // undistorted normalized left coordinates
};

NAVION_INLINE void vfe_reset(vfe_state& s) {
  s.cur_b = false;
  s.first = true;
  s.last_kf_ns = 0;
  s.last_ns = 0;
  s.next_id = 0;
  s.keyframes = 0;
  s.R_ckf_c = so3k::identity<double>();
  s.tracks.count = 0;
}

namespace detail {

// A fixed value with 8 fraction bits (FT's coordinate, SM's disparity) as
// the double it is, exactly (to_double() is the host's; this is the
// datapath's: an integer conversion and a scale by 2^-8).
template <class T>
NAVION_INLINE double frac8(const T& v) {
  static_assert(T::f_width == 8);
  return static_cast<double>(static_cast<std::int64_t>(v.raw())) * 0x1p-8;
}

// 3x3 products in Eigen's evaluation order (see chip_geometry.h): A B has
// rows 0 and 1 summed in index order and row 2 as a0 b0 + (a1 b1 + a2 b2);
// A^T B every row in index order.
NAVION_INLINE m3d mul(const m3d& A, const m3d& B) {
  m3d C;
  for (int c = 0; c < 3; ++c) {
    C(0, c) = A(0, 0) * B(0, c) + A(0, 1) * B(1, c) + A(0, 2) * B(2, c);
    C(1, c) = A(1, 0) * B(0, c) + A(1, 1) * B(1, c) + A(1, 2) * B(2, c);
    C(2, c) = dot3_row2(A(2, 0), A(2, 1), A(2, 2), B(0, c), B(1, c), B(2, c));
  }
  return C;
}

// golden ransac_iterations(min(c, n) / n, sample, probability, cap) for every
// inlier count c of n correspondences.
NAVION_INLINE void ransac_budget(int n, int sample, double probability, int cap,
                                 std::uint8_t table[kTracks + 1]) {
  const double target = 1.0 - probability;
gv_budget:
  for (int c = 0; c <= kTracks; ++c) {
    int k = 0;
    if (n > 0) {
      const double w = static_cast<double>(c < n ? c : n) / static_cast<double>(n);
      double good = 1.0;
      for (int i = 0; i < sample; ++i) good *= w;
      if (good >= 1.0) {
        k = 1;
      } else if (good <= 0.0) {
        k = cap;
      } else {
        const double miss = 1.0 - good;
        double all = 1.0;
        k = cap;
      gv_budget_k:
        for (int j = 1; j < cap; ++j) {
          all *= miss;
          if (all <= target) {
            k = j;
            break;
          }
        }
      }
    }
    table[c] = static_cast<std::uint8_t>(k);
  }
}

NAVION_INLINE void set_rotation(gv_rot R[9], const m3d& m) {
  for (int k = 0; k < 9; ++k) R[k] = gv_rot(m.a[k]);
}

NAVION_INLINE void clear_stereo(track_memory& t, int i) {
  t.st_status[i] = kStereoNoRightImage;
  t.st_left[2 * i] = t.st_left[2 * i + 1] = 0;
  t.st_right[2 * i] = t.st_right[2 * i + 1] = 0;
  t.st_disparity[i] = t.st_depth[i] = 0;
  t.st_p[3 * i] = t.st_p[3 * i + 1] = t.st_p[3 * i + 2] = 0;
}

NAVION_INLINE void copy_row(track_memory& t, int to, int from) {
  t.id[to] = t.id[from];
  t.x[to] = t.x[from];
  t.y[to] = t.y[from];
  t.age[to] = t.age[from];
  t.has_p_kf[to] = t.has_p_kf[from];
  t.st_status[to] = t.st_status[from];
  t.st_disparity[to] = t.st_disparity[from];
  t.st_depth[to] = t.st_depth[from];
  for (int k = 0; k < 3; ++k) {
    t.f_kf[3 * to + k] = t.f_kf[3 * from + k];
    t.p_kf[3 * to + k] = t.p_kf[3 * from + k];
    t.st_p[3 * to + k] = t.st_p[3 * from + k];
  }
  for (int k = 0; k < 2; ++k) {
    t.st_left[2 * to + k] = t.st_left[2 * from + k];
    t.st_right[2 * to + k] = t.st_right[2 * from + k];
  }
}

// Keeps the rows whose drop flag is 0, in order; returns how many were dropped.
NAVION_INLINE int compact(track_memory& t, const std::uint8_t drop[kTracks]) {
  int kept = 0;
vfe_compact:
  for (int i = 0; i < t.count; ++i) {
    if (drop[i]) continue;
    if (kept != i) copy_row(t, kept, i);
    ++kept;
  }
  const int removed = t.count - kept;
  t.count = kept;
  return removed;
}

NAVION_INLINE void ransac_result(ransac_out& r, const std::int32_t res[3],
                                 const std::int32_t t[3]) {
  r.status = res[0];
  r.inliers = res[1];
  r.iterations = res[2];
  r.t[0] = t[0];
  r.t[1] = t[1];
  r.t[2] = t[2];
}

}  // namespace detail

// FT of every track from the previous frame (golden VisionFrontEnd::track).
NAVION_INLINE void vfe_track(vfe_state& s, const vfe_params& p, const m3d& R_curr_prev,
                             vfe_frame_out& out) {
  track_memory& t = s.tracks;
  const int n = t.count;
  if (n == 0) return;
vfe_predict:
  for (int i = 0; i < n; ++i) {
    s.px[i] = t.x[i];
    s.py[i] = t.y[i];
    if (p.ft_gyro_prediction) {
      double u = 0, v = 0;
      predict_from_rotation(p.left, R_curr_prev.a, detail::frac8(t.x[i]), detail::frac8(t.y[i]), u,
                            v);
      // Golden keeps positions as float; FT takes the float's coordinate.
      s.qx[i] = ft_coord(static_cast<float>(u));
      s.qy[i] = ft_coord(static_cast<float>(v));
    } else {
      s.qx[i] = t.x[i];
      s.qy[i] = t.y[i];
    }
  }
  if (s.cur_b) {
    blk_ft_track(s.pyr_a0, s.pyr_a1, s.pyr_a2, s.pyr_b0, s.pyr_b1, s.pyr_b2, s.px, s.py, s.qx, s.qy,
                 s.status, n, p.ft_max_iterations, p.ft_eps2, p.ft_min_eig2, p.ft_max_sad);
  } else {
    blk_ft_track(s.pyr_b0, s.pyr_b1, s.pyr_b2, s.pyr_a0, s.pyr_a1, s.pyr_a2, s.px, s.py, s.qx, s.qy,
                 s.status, n, p.ft_max_iterations, p.ft_eps2, p.ft_min_eig2, p.ft_max_sad);
  }
vfe_tracked:
  for (int i = 0; i < n; ++i) {
    s.drop[i] = s.status[i] != 0 ? 1 : 0;
    t.x[i] = s.qx[i];
    t.y[i] = s.qy[i];
  }
  const int lost = detail::compact(t, s.drop);
  out.tracked = n - lost;
  out.lost = lost;
}

// SM of the tracks from `first` on (golden VisionFrontEnd::triangulate).
NAVION_INLINE void vfe_triangulate(vfe_state& s, const vfe_params& p, int first) {
  track_memory& t = s.tracks;
  const int n = t.count - first;
  if (n <= 0) return;
vfe_rectify_points:
  for (int i = 0; i < n; ++i) {
    rectify_point(p.left, p.rect_M, detail::frac8(t.x[first + i]), detail::frac8(t.y[first + i]),
                  p.ur_iterations, s.rect_px[2 * i], s.rect_px[2 * i + 1]);
    s.sx[i] = sm_coord(s.rect_px[2 * i]);
    s.sy[i] = sm_coord(s.rect_px[2 * i + 1]);
  }
  blk_sm_match(s.rect_left, s.rect_right, s.sx, s.sy, s.sd, s.sro, s.sst, n, p.sm_max_ssd,
               p.sm_min_contrast, p.sm_min_disp, p.sm_max_disp, p.sm_subpixel);
vfe_points:
  for (int i = 0; i < n; ++i) {
    const int r = first + i;
    geom_stereo_point sp;
    point_from_disparity(p.rect, s.rect_px[2 * i], s.rect_px[2 * i + 1], detail::frac8(s.sd[i]),
                         static_cast<int>(s.sro[i]) - p.sm_extra_rows, s.sst[i], sp);
    t.st_status[r] = static_cast<std::uint8_t>(sp.status);
    t.st_left[2 * r] = sp.left_rect[0];
    t.st_left[2 * r + 1] = sp.left_rect[1];
    t.st_right[2 * r] = sp.right_rect[0];
    t.st_right[2 * r + 1] = sp.right_rect[1];
    t.st_disparity[r] = sp.disparity;
    t.st_depth[r] = sp.depth;
    for (int k = 0; k < 3; ++k) t.st_p[3 * r + k] = sp.p_c0[k];
  }
}

// The keyframe steps (golden VisionFrontEnd::keyframe). `left` is the
// frame's 8-bit left image (FD's refinement reads it).
NAVION_INLINE void vfe_keyframe(vfe_state& s, const vfe_params& p, const std::uint8_t left[kPixels],
                                vfe_frame_out& out) {
  track_memory& t = s.tracks;
  out.keyframe = true;
  for (int k = 0; k < 9; ++k) out.R_ckf_c[k] = s.R_ckf_c.a[k];
  m3d R_curr_kf;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_curr_kf(r, c) = s.R_ckf_c(c, r);

  // Mono verification of every track (each was there at the last keyframe).
  if (p.gv_mono) {
    const int n = t.count;
  vfe_mono_in:
    for (int i = 0; i < n; ++i) {
      double b[3];
      bearing(p.left, detail::frac8(t.x[i]), detail::frac8(t.y[i]), b);
      for (int k = 0; k < 3; ++k) {
        s.fa[3 * i + k] = gv_bearing(t.f_kf[3 * i + k]);
        s.fb[3 * i + k] = gv_bearing(b[k]);
      }
    }
    detail::ransac_budget(n, 2, p.gv_probability, p.gv_max_iterations, s.budget);
    detail::set_rotation(s.R, R_curr_kf);
    std::int32_t tv[3], res[3];
    blk_gv_mono(s.fa, s.fb, s.R, n, p.gv_max_iterations, p.gv_min_inliers_mono, p.gv_thr2,
                p.gv_seed, s.budget, s.inliers, tv, res);
    detail::ransac_result(out.mono, res, tv);
    if (out.mono.status == gvk::kOk) {
      for (int i = 0; i < n; ++i) s.drop[i] = s.inliers[i] ? 0 : 1;
      out.mono_removed = detail::compact(t, s.drop);
    }
  }

  // Stereo: rectify the pair, triangulate every track, verify the 3D points.
  if (p.stereo) {
    if (s.cur_b) {
      blk_ur_compress(s.pyr_b0, s.map_lx, s.map_ly, s.rect_left);
    } else {
      blk_ur_compress(s.pyr_a0, s.map_lx, s.map_ly, s.rect_left);
    }
    blk_ur_compress(s.raw_right, s.map_rx, s.map_ry, s.rect_right);
    vfe_triangulate(s, p, 0);
    if (p.gv_stereo) {
      int m = 0;
    vfe_stereo_in:
      for (int i = 0; i < t.count; ++i) {
        if (!t.has_p_kf[i] || t.st_status[i] != kStereoValid) continue;
        s.index[m] = static_cast<std::int16_t>(i);
        for (int k = 0; k < 3; ++k) {
          s.pa[3 * m + k] = gv_point(t.p_kf[3 * i + k]);
          s.pb[3 * m + k] = gv_point(t.st_p[3 * i + k]);
        }
        ++m;
      }
      detail::ransac_budget(m, 1, p.gv_probability, p.gv_max_iterations, s.budget);
      detail::set_rotation(s.R, R_curr_kf);
      std::int32_t tv[3], res[3];
      blk_gv_stereo(s.pa, s.pb, s.R, m, p.gv_max_iterations, p.gv_min_inliers_stereo,
                    p.gv_stereo_thr, p.gv_seed, s.budget, s.inliers, tv, res);
      detail::ransac_result(out.stereo, res, tv);
      if (out.stereo.status == gvk::kOk) {
        for (int i = 0; i < t.count; ++i) s.drop[i] = 0;
        for (int k = 0; k < m; ++k)
          if (!s.inliers[k]) s.drop[s.index[k]] = 1;
        out.stereo_removed = detail::compact(t, s.drop);
      }
    }
  } else {
    for (int i = 0; i < t.count; ++i) detail::clear_stereo(t, i);
  }

  // Age: one more keyframe; tracks past the limit end.
vfe_age:
  for (int i = 0; i < t.count; ++i) {
    t.age[i] = static_cast<std::uint8_t>(t.age[i] + 1);
    s.drop[i] = t.age[i] > p.kf_max_track_age ? 1 : 0;
  }
  out.aged_out = detail::compact(t, s.drop);

  // Top up from the candidate list.
  const int needed = p.kf_max_features - t.count;
  if (needed > 0 && out.detect_ok) {
    for (int i = 0; i < t.count; ++i) {
      s.ex[i] = fd_coord(t.x[i]);
      s.ey[i] = fd_coord(t.y[i]);
    }
    const int got = blk_fd_select(s.cand_x, s.cand_y, s.cand_count, s.ex, s.ey, t.count, needed,
                                  s.ox, s.oy, p.fd_min_dist2);
    if (p.fd_subpixel && got > 0)
      blk_fd_refine(left, s.ox, s.oy, got, s.rx, s.ry, p.fd_refine_iterations, p.fd_refine_eps2);
    const int first = t.count;
  vfe_add:
    for (int k = 0; k < got; ++k) {
      const int r = first + k;
      t.id[r] = s.next_id++;
      if (p.fd_subpixel) {
        t.x[r] = ft_coord(s.rx[k]);
        t.y[r] = ft_coord(s.ry[k]);
      } else {
        t.x[r] = ft_coord(static_cast<int>(s.ox[k]));
        t.y[r] = ft_coord(static_cast<int>(s.oy[k]));
      }
      t.age[r] = 1;
      t.has_p_kf[r] = 0;
      for (int j = 0; j < 3; ++j) t.f_kf[3 * r + j] = t.p_kf[3 * r + j] = 0;
      detail::clear_stereo(t, r);
    }
    t.count = first + got;
    if (p.stereo) vfe_triangulate(s, p, first);
    out.detected = got;
  }

  // This keyframe becomes the reference of the next.
vfe_reference:
  for (int i = 0; i < t.count; ++i) {
    bearing(p.left, detail::frac8(t.x[i]), detail::frac8(t.y[i]), &t.f_kf[3 * i]);
    const bool valid = p.stereo && t.st_status[i] == kStereoValid;
    t.has_p_kf[i] = valid ? 1 : 0;
    for (int k = 0; k < 3; ++k) t.p_kf[3 * i + k] = t.st_p[3 * i + k];
  }
  s.R_ckf_c = so3k::identity<double>();
  s.last_kf_ns = s.last_ns;
  ++s.keyframes;
}

// One frame (golden VisionFrontEnd::process). left / right: the 8-bit frames
// in raster order (right is read in stereo mode only); R: the body rotation
// from the previous frame to this one (R_bprev_bcurr, row-major). The time
// stamps must increase (the caller checks). Returns the frame's report in
// *out.
NAVION_INLINE void vfe_frame(vfe_state& s, const vfe_params& p, std::int64_t t_ns,
                             const std::uint8_t left[kPixels], const std::uint8_t right[kPixels],
                             const double R_bprev_bcurr[9], vfe_frame_out& out) {
  track_memory& t = s.tracks;
  out.keyframe = false;
  out.predetected = false;
  out.status = kFrameOk;
  out.tracked = out.lost = 0;
  out.mono_removed = out.stereo_removed = out.aged_out = out.detected = 0;
  out.detect_ok = 1;
  out.mono = ransac_out{gvk::kTooFewPoints, 0, 0, {0, 0, 0}};
  out.stereo = ransac_out{gvk::kTooFewPoints, 0, 0, {0, 0, 0}};
  for (int k = 0; k < 9; ++k) out.R_ckf_c[k] = k % 4 == 0 ? 1.0 : 0.0;
  s.last_ns = t_ns;

  // FT's pyramid of the new frame; the frame buffers of a keyframe.
  s.cur_b = !s.cur_b;
  if (s.cur_b) {
    blk_ft_pyramid(left, s.pyr_b0, s.pyr_b1, s.pyr_b2);
  } else {
    blk_ft_pyramid(left, s.pyr_a0, s.pyr_a1, s.pyr_a2);
  }
  const int before = t.count;
  const bool interval_kf = s.first || t_ns - s.last_kf_ns >= p.kf_interval_ns - 1000000;
  if (interval_kf) {
    const int nc = blk_fd_detect(left, s.cand_x, s.cand_y, s.cand_count, p.fd_border,
                                 p.fd_quality_raw, p.fd_min_score);
    out.detect_ok = nc > 0 ? 1 : 0;
    out.predetected = true;
  }
  bool kf = s.first;
  if (!s.first) {
    // R_cprev_ccurr = R_c_b R_bprev_bcurr R_b_c.
    m3d Rb, Rbc;
    for (int k = 0; k < 9; ++k) {
      Rb.a[k] = R_bprev_bcurr[k];
      Rbc.a[k] = p.R_b_c[k];
    }
    const m3d R_cc = detail::mul(so3k::mul_tn(Rbc, Rb), Rbc);
    s.R_ckf_c = detail::mul(s.R_ckf_c, R_cc);
    m3d R_curr_prev;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R_curr_prev(r, c) = R_cc(c, r);
    vfe_track(s, p, R_curr_prev, out);
    kf = interval_kf || t.count < p.kf_min_tracked;
  }
  if (kf) {
    if (!out.predetected) {
      const int nc = blk_fd_detect(left, s.cand_x, s.cand_y, s.cand_count, p.fd_border,
                                   p.fd_quality_raw, p.fd_min_score);
      out.detect_ok = nc > 0 ? 1 : 0;
    }
    if (p.stereo) {
      blk_fc_compress(right, s.raw_right);
    }
    vfe_keyframe(s, p, left, out);
  }
  s.first = false;

vfe_out:
  for (int i = 0; i < t.count; ++i) {
    pixel_to_normalized(p.left, detail::frac8(t.x[i]), detail::frac8(t.y[i]),
                        kGeomDefaultIterations, out.xn[2 * i], out.xn[2 * i + 1]);
  }
  if (t.count == 0) {
    out.status = kFrameNoFeatures;
  } else if (before > 0 && out.tracked == 0) {
    out.status = kFrameAllTracksLost;
  }
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
