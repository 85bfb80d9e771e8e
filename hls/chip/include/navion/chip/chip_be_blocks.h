// The BE's blocks as the chip instantiates them: each kernel at the chip's
// full size (be_config.h: horizon 20, track age 10, 200 features per
// keyframe) behind a function kept as a sub-module (NAVION_NO_INLINE, as
// chip_vfe_blocks.h). The bodies are those of the BE's standalone tops
// (hls/be/tops/), on the memories the chip's back end holds.
#pragma once

#include <cstdint>

#include "navion/be/be_tops.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

using be_window = tops::be_window;
using be_state = tops::be_state;
using be_system = tops::be_system;
using be_tracks = tops::be_track_store;
using be_landmark = tops::be_landmark;
inline constexpr int kHorizon = tops::kBeHorizon;
inline constexpr int kDenseDim = tops::kBeDenseDim;

// navion_be_linearize_top: report = landmarks by status (7), vision
// factors, IMU factors skipped; *cost.
NAVION_NO_INLINE static inline void blk_be_linearize(const be_window& w, const be_tracks& tracks,
                                                     const be::vision_camera& cam,
                                                     const be::be_params& prm, int only_oldest,
                                                     be_system& sys, be_landmark& scratch,
                                                     int report[9], double* cost) {
  const be::lin_report<double> r =
      be::linearize_window(w, tracks, cam, prm, only_oldest != 0, sys, scratch);
  for (int k = 0; k < 7; ++k) report[k] = r.status[k];
  report[7] = r.vision_factors;
  report[8] = r.imu_failed;
  *cost = r.cost;
}

// navion_be_step_top.
NAVION_NO_INLINE static inline void blk_be_step(const be_system& sys, be_system& work, int n,
                                                const be::step_params& prm, double dx[kDenseDim],
                                                int rep[be::kStepRepWords],
                                                double val[be::kStepValWords]) {
  be::gn_step<double>(sys, work, n, prm, dx, rep, val);
}

// navion_be_retract_top.
NAVION_NO_INLINE static inline void blk_be_retract(be_window& w, const double dx[kDenseDim]) {
  be::retract_window<double, kHorizon>(w.x, w.n, dx);
}

// navion_be_marginalize_top: rep = {keyframes in the prior, regularized}.
NAVION_NO_INLINE static inline void blk_be_marginalize(be_window& w, be_tracks& tracks,
                                                       be_system& sys, int rep[2]) {
  rep[0] = 0;
  rep[1] = 0;
  if (w.n < 2) return;
  const be::marg_report r = be::marginalize_oldest(sys, w.n, w.x, w.prior);
  rep[0] = r.kept;
  rep[1] = r.regularized;
  be::track_age_out(tracks, w.oldest_row);
  for (int k = 0; k + 1 < w.n; ++k) {
    w.x[k] = w.x[k + 1];
    if (k + 2 < w.n) w.imu[k] = w.imu[k + 1];
  }
  --w.n;
  w.oldest_row = (w.oldest_row + 1) % be_tracks::kKeyframes;
}

// navion_be_predict_top: returns 0 when the window is full. It takes
// gravity alone: rtl_gen hands a struct of a split global to a sub-module
// field by field only when the callee splits it too, and a callee reading
// one field of be_params keeps it whole (its port bound to the first field).
NAVION_NO_INLINE static inline int blk_be_predict(be_window& w, const ife::preint<double>& pim,
                                                  double gravity) {
  if (w.n >= kHorizon || w.n < 1) return 0;
  const int n = w.n;
  const be_state& i = w.x[n - 1];
  double R[9], v[3], p[3];
  ife::preint_predict(pim, gravity, i.R, i.v, i.p, i.bg, i.ba, R, v, p);
  be_state& j = w.x[n];
  for (int k = 0; k < 9; ++k) j.R[k] = R[k];
  for (int k = 0; k < 3; ++k) {
    j.p[k] = p[k];
    j.v[k] = v[k];
    j.bg[k] = i.bg[k];
    j.ba[k] = i.ba[k];
  }
  w.imu[n - 1] = pim;
  w.n = n + 1;
  return 1;
}

// navion_be_vision_factor_top: one landmark over n <= 10 observations.
NAVION_NO_INLINE static inline void blk_be_vision(
    const be::vision_camera& cam, const be::be_params& prm, const be_state states[kHorizon],
    const int slot[tops::kBeAge], const double z[3 * tops::kBeAge], const int right[tops::kBeAge],
    int n, be_landmark& out) {
  be::vision_obs<double> obs[tops::kBeAge];
  const int m = n < 0 ? 0 : (n > tops::kBeAge ? tops::kBeAge : n);
  for (int k = 0; k < m; ++k) {
    obs[k].slot = slot[k] < 0 ? 0 : (slot[k] >= kHorizon ? kHorizon - 1 : slot[k]);
    for (int c = 0; c < 3; ++c) obs[k].z[c] = z[3 * k + c];
    obs[k].right = right[k] != 0 && prm.vision.stereo != 0;
  }
  be::vision_linearize<double, tops::kBeAge>(cam, prm.vision, states, obs, m, out);
}

// navion_be_track_top's init and insert.
NAVION_NO_INLINE static inline void blk_be_track_init(be_tracks& t) { be::track_init(t); }

NAVION_NO_INLINE static inline int blk_be_track_insert(be_tracks& t, int k, int f, int a,
                                                       int obs_kf, const std::uint64_t z[3],
                                                       bool right) {
  return be::track_insert(t, k, f, a, obs_kf, z, right);
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
