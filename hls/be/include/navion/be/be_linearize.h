// Linearization of the whole window into the fixed-pattern system
// (golden Smoother::linearize): the prior, the IMU factors between
// consecutive keyframes, and one structureless vision factor per track in
// the two-stage track memory (be_track_store.h). A track's row is the keyframe
// where it started; window slot w of the track memory is row
// (oldest_row + w) mod KF. With only_oldest, just the factors that touch
// keyframe 0 (the prior, the first IMU factor, the tracks of the oldest
// row): what marginalization removes.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/be/be_band.h"
#include "navion/be/be_imu_factor.h"
#include "navion/be/be_prior.h"
#include "navion/be/be_track_store.h"
#include "navion/be/be_vision_factor.h"
#include "navion/ife/ife_preintegrate.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

struct be_params {
  vision_params vision;
  double gyro_random_walk, accel_random_walk, gravity;
  double pivot_floor, condition_limit;
};

// The window of the fixed-lag smoother: states, IMU factors (imu[k] links
// slots k and k+1), the prior, and where the window starts in the track
// memory.
template <class T, int N, int AGE>
struct be_window {
  int n;           // keyframes in the window
  int oldest_row;  // track-memory row of slot 0
  kf_state<T> x[N];
  ife::preint<T> imu[N - 1];
  prior_store<T, AGE> prior;
};

template <class T>
struct lin_report {
  int status[7];  // landmarks by landmark_status
  int vision_factors;
  int imu_failed;  // IMU factors whose covariance was not positive definite (skipped)
  T cost;
};

template <class T, int N, int AGE, class Sys, class Tracks>
lin_report<T> linearize_window(const be_window<T, N, AGE>& w, const Tracks& tracks,
                               const vision_camera& cam, const be_params& prm, bool only_oldest,
                               Sys& sys, landmark_lin<T, AGE>& scratch) {
  static_assert(Tracks::kAge == AGE, "track memory and pattern disagree on the track age");
  lin_report<T> rep;
  for (int k = 0; k < 7; ++k) rep.status[k] = 0;
  rep.vision_factors = 0;
  rep.imu_failed = 0;
  // Only the factors of keyframe 0: they reach keyframes 0 .. AGE-1.
  band_clear(sys, only_oldest ? AGE : Sys::kSlots);
  T cost = prior_linearize(w.prior, w.x, sys);

lin_imu:
  for (int k = 0; k + 1 < w.n; ++k) {
    if (only_oldest && k > 0) break;
    T U[225], Jw[15 * kImuJs], rw[15];
    NAVION_ARRAY_PARTITION(Jw, block, 15);  // one bank per row
    if (!imu_sqrt_information(w.imu[k], T(prm.gyro_random_walk), T(prm.accel_random_walk), U)) {
      ++rep.imu_failed;
      continue;
    }
    cost = cost + imu_linearize<T, kImuJs>(w.imu[k], U, T(prm.gravity), w.x[k], w.x[k + 1], Jw, rw);
    imu_accumulate<kImuJs>(sys, k, Jw, rw);
  }

  constexpr int KF = Tracks::kKeyframes;
lin_rows:
  for (int wr = 0; wr < w.n; ++wr) {
    if (only_oldest && wr > 0) break;
    const int row = (w.oldest_row + wr) % KF;
  lin_tracks:
    for (int f = 0; f < Tracks::kFeatures; ++f) {
      // The track's dense words first (one sparse entry per cycle), then
      // only those observations.
      int ptrs[AGE];
      const int found = track_pointers(tracks, row, f, ptrs);
      if (found == 0) continue;
      vision_obs<T> obs[AGE];
      int m = 0;
    lin_lookup:
      NAVION_PIPELINE(1)
      for (int q = 0; q < found; ++q) {
        const int d = ptrs[q];
        std::uint64_t z[3];
        NAVION_UNROLL_FULL
        for (int c = 0; c < 3; ++c) z[c] = tracks.z[d][c];
        const int okf = static_cast<int>(tracks.obs_kf[d].to_int64());
        const bool right = tracks.right[d].to_int64() != 0;
        int slot = okf - w.oldest_row;  // both in [0, KF): no modulo
        if (slot < 0) slot += KF;
        if (slot >= w.n) continue;
        obs[m].slot = slot;
        NAVION_UNROLL_FULL
        for (int c = 0; c < 3; ++c) obs[m].z[c] = T(__builtin_bit_cast(double, z[c]));
        obs[m].right = right && prm.vision.stereo;
        ++m;
      }
      if (m == 0) continue;
      band_sink<T, Sys> sink(sys);
      vision_linearize<T, AGE>(cam, prm.vision, w.x, obs, m, scratch, sink);
      if (scratch.status != kLmValid) {
        ++rep.status[scratch.status];
        continue;
      }
      ++rep.status[kLmValid];
      ++rep.vision_factors;
      cost = cost + scratch.cost;
    }
  }
  rep.cost = cost;
  return rep;
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
