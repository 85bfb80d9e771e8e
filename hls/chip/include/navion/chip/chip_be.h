// The chip's back end: the keyframe control of golden Smoother
// (golden/be/src/smoother.cpp; testbench/stages/src/be_adapter.h drives
// the same blocks from the host) as synthesizable C++ around the BE blocks
// (chip_be_blocks.h), on the memories it holds (be_chip_state): the window
// (states, IMU factors, prior), the two-stage track memory, the system H e
// and its damped copy, the marginalization's system, the landmark table
// (chip_be_landmarks.h) and the window's time stamps.
//
//   be_initialize   the first keyframe: its state, prior information and
//                   features (golden Smoother::initialize);
//   be_add_keyframe marginalization of the oldest keyframe when the window
//                   is full (the oldest track row's landmarks triangulated
//                   into the map, their factors linearized and folded into
//                   the prior), the IMU prediction of the new keyframe, its
//                   features, the track memory written from the table (a
//                   track in the row of its oldest observation, features
//                   numbered in id order in a row), then `iterations`
//                   Gauss-Newton steps (linearize, damped step, retract; a
//                   window reset to the newest keyframe with a looser prior
//                   when no good step is found);
//   be_active_points the window's landmarks at the last linearization's
//                   states (the map's end).
// What golden prints as messages is in be_report, one record per
// iteration (the linearization's counts and the step's per-attempt
// report), for the host to decode word for word.
#pragma once

#include <cstdint>

#include "navion/chip/chip_be_blocks.h"
#include "navion/chip/chip_be_landmarks.h"
#include "navion/chip/chip_be_params.h"
#include "navion/chip/chip_vfe.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

inline constexpr int kMaxIterations = 15;                  // BE_ITERATIONS' range
inline constexpr int kFinishedPoints = tops::kBeFeatures;  // per marginalization

// One Gauss-Newton iteration as the host prints it.
struct be_iteration {
  int lin[9];  // landmarks by status (7), vision factors, IMU factors skipped
  double cost;
  int h_nonzero_blocks;
  int step_rep[be::kStepRepWords];
  double step_val[be::kStepValWords];
  int ok;  // a good step was found and retracted
};

struct be_report {
  int marginalized;      // the oldest keyframe left the window
  int marg_regularized;  // its block was not positive definite
  int predicted;         // 0: the window was full before the prediction
  int reset;             // the window was reset to the newest keyframe
  int iterations;
  int window, landmarks;
  unsigned errors;  // kLmErr* bits
  be_iteration it[kMaxIterations];
};

// A map point (golden MapPoint).
struct map_point {
  std::uint32_t id;
  double p[3];
  int total;
};

struct be_chip_state {
  be_window w;
  be_tracks tracks;
  be_system sys, work, scratch;
  be_landmark lm;
  landmark_table lms;
  be_features feat;
  std::int16_t pos[tops::kBeFeatures];
  std::int64_t t[kHorizon];
  std::uint32_t first_id;
  be_state lin_x[kHorizon];  // the states of the last linearization
  std::uint32_t lin_first;
  int lin_n;
  bool lin_valid;
  double dx[kDenseDim];
  int srep[be::kStepRepWords];
  double sval[be::kStepValWords];
  int lrep[9];  // the linearization's report and cost, copied into the report
  double lcost;
};

// The back end's parameters (chip_be_params.h) and camera.
struct be_config {
  be::be_params prm;
  be::step_params step;
  be_control ctl;
  be::vision_camera cam;
};

NAVION_INLINE void be_reset(be_chip_state& s) {
  s.w.n = 0;
  s.w.oldest_row = 0;
  s.first_id = 0;
  s.lin_valid = false;
  s.lin_n = 0;
  s.lin_first = 0;
  lm_clear(s.lms);
}

NAVION_INLINE bool be_initialized(const be_chip_state& s) { return s.w.n > 0; }

namespace detail {

NAVION_INLINE void clear_report(be_report& r) {
  r.marginalized = r.marg_regularized = r.reset = r.iterations = 0;
  r.predicted = 1;
  r.window = r.landmarks = 0;
  r.errors = 0;
}

// The features of the VFE's tracking data memory (golden
// features_for_backend): stereo (u_l, v, u_r) rectified with the right flag
// of a valid match, mono f (xn, yn, 0).
NAVION_INLINE void features_from_tracks(const track_memory& t, const double xn[2 * kTracks],
                                        bool stereo, double f, be_features& out) {
be_features_in:
  for (int i = 0; i < t.count; ++i) {
    out.id[i] = t.id[i];
    if (stereo) {
      out.z[3 * i] = t.st_left[2 * i];
      out.z[3 * i + 1] = t.st_left[2 * i + 1];
      out.z[3 * i + 2] = t.st_right[2 * i];
      out.right[i] = t.st_status[i] == kStereoValid ? 1 : 0;
    } else {
      out.z[3 * i] = f * xn[2 * i];
      out.z[3 * i + 1] = f * xn[2 * i + 1];
      out.z[3 * i + 2] = 0.0;
      out.right[i] = 0;
    }
  }
  out.count = t.count;
}

NAVION_INLINE std::uint64_t bits(double d) {
  std::uint64_t u;
  __builtin_memcpy(&u, &d, sizeof u);
  return u;
}

// The track memory from the landmark table. Returns error bits.
NAVION_INLINE unsigned write_tracks(be_chip_state& s) {
  unsigned err = 0;
  blk_be_track_init(s.tracks);
  int next[be_tracks::kKeyframes];
  for (int k = 0; k < be_tracks::kKeyframes; ++k) next[k] = 0;
  const landmark_table& t = s.lms;
be_write_tracks:
  for (int i = 0; i < t.count; ++i) {
    const int n = t.nobs[i];
    if (n == 0) continue;
    const int row = static_cast<int>(t.obs_kf[i * kLmAge] % be_tracks::kKeyframes);
    const int f = next[row];
    if (f >= be_tracks::kFeatures) {
      err |= kLmErrRowFull;
      continue;
    }
    next[row] = f + 1;
    for (int a = 0; a < n; ++a) {
      const int o = i * kLmAge + a;
      const std::uint64_t z[3] = {bits(t.z[3 * o]), bits(t.z[3 * o + 1]), bits(t.z[3 * o + 2])};
      const int r = blk_be_track_insert(s.tracks, row, f, a,
                                        static_cast<int>(t.obs_kf[o] % be_tracks::kKeyframes), z,
                                        t.right[o] != 0);
      if (r != be::kTrackOk) err |= kLmErrTrackStore;
    }
  }
  return err;
}

// Landmark row i triangulated at states x (slot 0 = keyframe first, n
// states); false unless its vision factor is valid there.
NAVION_INLINE bool triangulate(be_chip_state& s, const be_config& c, int i, const be_state* x,
                               std::uint32_t first, int n, double p[3]) {
  int slot[tops::kBeAge], right[tops::kBeAge];
  double z[3 * tops::kBeAge];
  for (int k = 0; k < tops::kBeAge; ++k) {
    slot[k] = right[k] = 0;
    z[3 * k] = z[3 * k + 1] = z[3 * k + 2] = 0.0;
  }
  const landmark_table& t = s.lms;
  const int m = t.nobs[i];
  for (int a = 0; a < m; ++a) {
    const int o = i * kLmAge + a;
    const std::uint32_t kf = t.obs_kf[o];
    if (kf < first || kf >= first + static_cast<std::uint32_t>(n)) return false;
    slot[a] = static_cast<int>(kf - first);
    right[a] = t.right[o];
    for (int k = 0; k < 3; ++k) z[3 * a + k] = t.z[3 * o + k];
  }
  blk_be_vision(c.cam, c.prm, x, slot, z, right, m, s.lm);
  if (s.lm.status != be::kLmValid) return false;
  for (int k = 0; k < 3; ++k) p[k] = s.lm.p_w[k];
  return true;
}

NAVION_INLINE int nonzero_blocks(const be_system& sys, int n) {
  using L = be_system::layout;
  int c = 0;
be_nonzero:
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n && L::in_band(i, j); ++i) {
      const int o = L::offset(i, j), words = L::rows(i, j) * be::kS;
      for (int k = 0; k < words; ++k)
        if (sys.h[o + k] != 0.0) {
          ++c;
          break;
        }
    }
  return c;
}

// golden Smoother::prior_information(p, R) with p's roll-pitch and
// velocity sigmas given: R^T diag(w) R, each R^T diag(w) entry one product
// and every entry of the product summed in index order (Eigen's order for
// this expression, measured: chip_be_prior_test).
NAVION_INLINE void prior_information(const be_control& c, double roll_pitch_sigma,
                                     double velocity_sigma, const double R[9],
                                     double info[be::kS * be::kS]) {
  for (int k = 0; k < be::kS * be::kS; ++k) info[k] = 0.0;
  const double w[3] = {1.0 / (roll_pitch_sigma * roll_pitch_sigma),
                       1.0 / (roll_pitch_sigma * roll_pitch_sigma),
                       1.0 / (c.prior_yaw_sigma * c.prior_yaw_sigma)};
  double A[9];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) A[3 * i + k] = R[3 * k + i] * w[k];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      info[(be::kRot + i) * be::kS + be::kRot + j] =
          A[3 * i] * R[j] + A[3 * i + 1] * R[3 + j] + A[3 * i + 2] * R[6 + j];
  const double sp = 1.0 / (c.prior_position_sigma * c.prior_position_sigma);
  const double sv = 1.0 / (velocity_sigma * velocity_sigma);
  const double sg = 1.0 / (c.prior_gyro_bias_sigma * c.prior_gyro_bias_sigma);
  const double sa = 1.0 / (c.prior_accel_bias_sigma * c.prior_accel_bias_sigma);
  for (int k = 0; k < 3; ++k) {
    info[(be::kPos + k) * be::kS + be::kPos + k] = sp;
    info[(be::kVel + k) * be::kS + be::kVel + k] = sv;
    info[(be::kBg + k) * be::kS + be::kBg + k] = sg;
    info[(be::kBa + k) * be::kS + be::kBa + k] = sa;
  }
}

// The marginalization of the oldest keyframe (be_adapter marginalize()).
NAVION_INLINE void marginalize(be_chip_state& s, const be_config& c, be_report& r,
                               map_point finished[kFinishedPoints], int& n_finished) {
be_finish_points:
  for (int i = 0; i < s.lms.count; ++i) {
    if (s.lms.nobs[i] == 0 || s.lms.obs_kf[i * kLmAge] != s.first_id) continue;
    double p[3];
    if (triangulate(s, c, i, s.w.x, s.first_id, s.w.n, p) && n_finished < kFinishedPoints) {
      map_point& m = finished[n_finished++];
      m.id = s.lms.id[i];
      for (int k = 0; k < 3; ++k) m.p[k] = p[k];
      m.total = s.lms.total[i];
    }
  }
  if (s.w.n >= 2) {
    int lrep[9];
    double cost = 0;
    blk_be_linearize(s.w, s.tracks, c.cam, c.prm, 1, s.scratch, s.lm, lrep, &cost);
  }
  int rep[2];
  blk_be_marginalize(s.w, s.tracks, s.scratch, rep);
  r.marg_regularized = rep[1];
  lm_remove_oldest(s.lms, s.first_id);
  for (int k = 0; k + 1 < kHorizon; ++k) s.t[k] = s.t[k + 1];
  ++s.first_id;
}

// golden Smoother::reset_window.
NAVION_INLINE void reset_window(be_chip_state& s, const be_config& c, be_report& r) {
  r.reset = 1;
  const be_state x = s.w.x[s.w.n - 1];
  const std::int64_t t = s.t[s.w.n - 1];
  const std::uint32_t id = s.first_id + static_cast<std::uint32_t>(s.w.n) - 1;
  lm_keep_newest(s.lms, id);
  s.w.n = 1;
  s.w.x[0] = x;
  s.w.oldest_row = static_cast<int>(id % be_tracks::kKeyframes);
  s.t[0] = t;
  s.first_id = id;
  s.lin_valid = false;
  const double vs = c.ctl.prior_velocity_sigma > 0.5 ? c.ctl.prior_velocity_sigma : 0.5;
  const double rs = c.ctl.prior_roll_pitch_sigma > 0.05 ? c.ctl.prior_roll_pitch_sigma : 0.05;
  double info[be::kS * be::kS];
  prior_information(c.ctl, rs, vs, x.R, info);
  be::prior_on_state(s.w.prior, x, info);
}

// golden solve_step's outcome from the step block's per-attempt report.
NAVION_INLINE bool step_ok(const int rep[be::kStepRepWords]) {
  const int attempts = rep[be::kStepAttempts];
  for (int a = 0; a < attempts && a < be::kStepMaxAttempts; ++a)
    if (rep[be::kStepReason + 2 * a] == be::kStepGood) return rep[be::kStepOk] == 1;
  return false;
}

}  // namespace detail

// The first keyframe at t_ns: state x0, prior information (15 x 15
// row-major) and the features `f`.
NAVION_INLINE void be_initialize(be_chip_state& s, const be_config& c, std::int64_t t_ns,
                                 const be_state& x0, const double info[be::kS * be::kS],
                                 const be_features& f, be_report& r) {
  detail::clear_report(r);
  lm_clear(s.lms);
  s.first_id = 0;
  s.t[0] = t_ns;
  s.w.n = 1;
  s.w.oldest_row = 0;
  s.w.x[0] = x0;
  be::prior_on_state(s.w.prior, x0, info);
  r.errors |=
      lm_add_features(s.lms, f, 0, c.ctl.max_track_age, c.ctl.stereo_right_rows != 0, s.pos);
  s.lin_valid = false;
  r.window = 1;
  r.landmarks = s.lms.count;
}

// One keyframe at t_ns with the IMU factor pim from the newest state and
// the features `f`; finished[0 .. n_finished) the map points of the
// marginalized keyframe.
NAVION_INLINE void be_add_keyframe(be_chip_state& s, const be_config& c, std::int64_t t_ns,
                                   const ife::preint<double>& pim, const be_features& f,
                                   be_report& r, map_point finished[kFinishedPoints],
                                   int& n_finished) {
  detail::clear_report(r);
  n_finished = 0;
  if (s.w.n >= c.ctl.horizon) {
    detail::marginalize(s, c, r, finished, n_finished);
    r.marginalized = 1;
  }
  r.predicted = blk_be_predict(s.w, pim, c.prm.gravity);
  if (!r.predicted) {
    r.window = s.w.n;
    r.landmarks = s.lms.count;
    return;
  }
  s.t[s.w.n - 1] = t_ns;
  r.errors |= lm_add_features(s.lms, f, s.first_id + static_cast<std::uint32_t>(s.w.n) - 1,
                              c.ctl.max_track_age, c.ctl.stereo_right_rows != 0, s.pos);
  r.errors |= detail::write_tracks(s);

  const int n = s.w.n;
  const int iterations = c.ctl.iterations < kMaxIterations ? c.ctl.iterations : kMaxIterations;
be_iterations:
  for (int it = 0; it < iterations; ++it) {
    be_iteration& ir = r.it[it];
    for (int k = 0; k < n; ++k) s.lin_x[k] = s.w.x[k];
    s.lin_first = s.first_id;
    s.lin_n = n;
    s.lin_valid = true;
    blk_be_linearize(s.w, s.tracks, c.cam, c.prm, 0, s.sys, s.lm, s.lrep, &s.lcost);
    // Unrolled: every word at a constant place in the report's iteration
    // (one memory per field of be_iteration).
    NAVION_UNROLL_FULL
    for (int k = 0; k < 9; ++k) ir.lin[k] = s.lrep[k];
    ir.cost = s.lcost;
    ir.h_nonzero_blocks = detail::nonzero_blocks(s.sys, n);
    blk_be_step(s.sys, s.work, n, c.step, s.dx, s.srep, s.sval);
    NAVION_UNROLL_FULL
    for (int k = 0; k < be::kStepRepWords; ++k) ir.step_rep[k] = s.srep[k];
    NAVION_UNROLL_FULL
    for (int k = 0; k < be::kStepValWords; ++k) ir.step_val[k] = s.sval[k];
    ++r.iterations;
    ir.ok = detail::step_ok(s.srep) ? 1 : 0;
    if (!ir.ok) {
      detail::reset_window(s, c, r);
      break;
    }
    blk_be_retract(s.w, s.dx);
    if (s.srep[be::kStepConverged]) break;
  }
  r.window = s.w.n;
  r.landmarks = s.lms.count;
}

// The landmarks of the window at the last linearization's states (none
// after a reset until the next keyframe); returns how many were written.
NAVION_INLINE int be_active_points(be_chip_state& s, const be_config& c,
                                   map_point points[kLandmarks]) {
  int m = 0;
  if (!s.lin_valid) return 0;
be_active:
  for (int i = 0; i < s.lms.count; ++i) {
    double p[3];
    if (!detail::triangulate(s, c, i, s.lin_x, s.lin_first, s.lin_n, p)) continue;
    map_point& o = points[m++];
    o.id = s.lms.id[i];
    for (int k = 0; k < 3; ++k) o.p[k] = p[k];
    o.total = s.lms.total[i];
  }
  return m;
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
