// The back end's landmark table on the chip: golden Smoother's landmark
// bookkeeping (golden/be/src/smoother.cpp; testbench be_adapter.h keeps it
// in a std::map) as a fixed memory of rows sorted by feature id:
//   row      id, observations so far (total), and at most max_track_age
//            newest observations, oldest first: keyframe id, (u_l, v, u_r),
//            right-image flag;
//   size     one row per track of the track memory: 20 keyframe rows x 200
//            features (a landmark lives in the row of its oldest
//            observation, so no more can be alive at once).
// The features of a keyframe come from the VFE's tracking data memory in
// id order (tracks keep their order, new ones get growing ids), so adding
// them is a merge: a pass finds each feature's row or marks it new, a pass
// from the end opens the new rows in place (rows move up by the number of
// new ids below them), and a pass appends the observations.
#pragma once

#include <cstdint>

#include "navion/be/be_config.h"
#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

inline constexpr int kLmAge = tops::kBeAge;
inline constexpr int kLandmarks = tops::kBeHorizon * tops::kBeFeatures;  // 4,000

// Landmark-table error bits (be_report::errors).
inline constexpr unsigned kLmErrFull = 1u << 0;        // no free row: feature not added
inline constexpr unsigned kLmErrUnsorted = 1u << 1;    // feature ids not increasing: skipped
inline constexpr unsigned kLmErrRowFull = 1u << 2;     // > 200 tracks start in one keyframe
inline constexpr unsigned kLmErrTrackStore = 1u << 3;  // track memory insert refused

struct landmark_table {
  std::uint32_t id[kLandmarks];
  std::int32_t total[kLandmarks];
  std::uint8_t nobs[kLandmarks];
  std::uint32_t obs_kf[kLandmarks * kLmAge];
  double z[3 * kLandmarks * kLmAge];
  std::uint8_t right[kLandmarks * kLmAge];
  int count;
};

// The features of one keyframe as the back end takes them (golden
// VioPipeline::features_for_backend).
struct be_features {
  std::uint32_t id[tops::kBeFeatures];
  double z[3 * tops::kBeFeatures];
  std::uint8_t right[tops::kBeFeatures];
  int count;
};

namespace detail {

NAVION_INLINE void lm_copy_row(landmark_table& t, int to, int from) {
  t.id[to] = t.id[from];
  t.total[to] = t.total[from];
  t.nobs[to] = t.nobs[from];
  for (int a = 0; a < kLmAge; ++a) {
    t.obs_kf[to * kLmAge + a] = t.obs_kf[from * kLmAge + a];
    t.right[to * kLmAge + a] = t.right[from * kLmAge + a];
    for (int c = 0; c < 3; ++c) t.z[3 * (to * kLmAge + a) + c] = t.z[3 * (from * kLmAge + a) + c];
  }
}

}  // namespace detail

NAVION_INLINE void lm_clear(landmark_table& t) { t.count = 0; }

// Adds one observation at keyframe kf of every feature (golden
// add_features: a new id opens a row, a row keeps the newest max_age).
// `right_ok` is the stereo-right-rows setting (a feature's right flag
// counts only with it). pos[] is scratch. Returns error bits.
NAVION_INLINE unsigned lm_add_features(landmark_table& t, const be_features& f, std::uint32_t kf,
                                       int max_age, bool right_ok,
                                       std::int16_t pos[tops::kBeFeatures]) {
  // Each pass is a merge: every step moves one feature or one row on.
  constexpr int kSteps = kLandmarks + tops::kBeFeatures;
  unsigned err = 0;
  // Pass 1: each feature's row, or -1 (new); ids must increase (-2: skipped).
  int i = 0, j = 0, fresh = 0;
  bool have_last = false;
  std::uint32_t last = 0;
lm_find:
  for (int step = 0; step < kSteps && i < f.count; ++step) {
    const std::uint32_t id = f.id[i];
    if (have_last && id <= last) {
      err |= kLmErrUnsorted;
      pos[i++] = -2;
      continue;
    }
    if (j < t.count && t.id[j] < id) {
      ++j;
      continue;
    }
    have_last = true;
    last = id;
    if (j < t.count && t.id[j] == id) {
      pos[i] = static_cast<std::int16_t>(j);
    } else if (t.count + fresh < kLandmarks) {
      pos[i] = -1;
      ++fresh;
    } else {
      err |= kLmErrFull;
      pos[i] = -2;
    }
    ++i;
  }
  // Pass 2: open the new rows, from the end (rows move up by the number of
  // new ids below them).
  int w = t.count + fresh - 1, r = t.count - 1;
  i = f.count - 1;
lm_open:
  for (int step = 0; step < kSteps && i >= 0; ++step) {
    if (pos[i] != -1) {
      --i;
      continue;
    }
    const std::uint32_t id = f.id[i];
    if (r >= 0 && t.id[r] > id) {
      detail::lm_copy_row(t, w, r);
      --w;
      --r;
      continue;
    }
    t.id[w] = id;
    t.total[w] = 0;
    t.nobs[w] = 0;
    --w;
    --i;
  }
  t.count += fresh;
  // Pass 3: the observations, the rows found again by the same merge.
  i = 0;
  j = 0;
lm_append:
  for (int step = 0; step < kSteps && i < f.count; ++step) {
    if (pos[i] == -2) {
      ++i;
      continue;
    }
    if (t.id[j] < f.id[i]) {
      ++j;
      continue;
    }
    int n = t.nobs[j];
    if (n >= max_age) {  // drop the oldest
    lm_shift_obs:
      for (int a = 0; a + 1 < n; ++a) {
        t.obs_kf[j * kLmAge + a] = t.obs_kf[j * kLmAge + a + 1];
        t.right[j * kLmAge + a] = t.right[j * kLmAge + a + 1];
        for (int c = 0; c < 3; ++c)
          t.z[3 * (j * kLmAge + a) + c] = t.z[3 * (j * kLmAge + a + 1) + c];
      }
      --n;
    }
    t.obs_kf[j * kLmAge + n] = kf;
    t.right[j * kLmAge + n] = right_ok && f.right[i] ? 1 : 0;
    for (int c = 0; c < 3; ++c) t.z[3 * (j * kLmAge + n) + c] = f.z[3 * i + c];
    t.nobs[j] = static_cast<std::uint8_t>(n + 1);
    ++t.total[j];
    ++i;
  }
  return err;
}

// Removes the rows whose oldest observation is at keyframe kf (golden
// marginalization's erase), keeping the order.
NAVION_INLINE void lm_remove_oldest(landmark_table& t, std::uint32_t kf) {
  int kept = 0;
lm_remove:
  for (int i = 0; i < t.count; ++i) {
    if (t.nobs[i] == 0 || t.obs_kf[i * kLmAge] == kf) continue;
    if (kept != i) detail::lm_copy_row(t, kept, i);
    ++kept;
  }
  t.count = kept;
}

// golden reset_window's landmarks: the rows last seen at keyframe kf, each
// with that one observation and a total of 1; the others go.
NAVION_INLINE void lm_keep_newest(landmark_table& t, std::uint32_t kf) {
  int kept = 0;
lm_keep:
  for (int i = 0; i < t.count; ++i) {
    const int n = t.nobs[i];
    if (n == 0 || t.obs_kf[i * kLmAge + n - 1] != kf) continue;
    detail::lm_copy_row(t, kept, i);
    const int last = kept * kLmAge + n - 1, first = kept * kLmAge;
    t.obs_kf[first] = t.obs_kf[last];
    t.right[first] = t.right[last];
    for (int c = 0; c < 3; ++c) t.z[3 * first + c] = t.z[3 * last + c];
    t.nobs[kept] = 1;
    t.total[kept] = 1;
    ++kept;
  }
  t.count = kept;
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
