// The chip's IMU front end: golden VioPipeline's IMU handling
// (golden/vio/src/pipeline.cpp) as synthesizable C++ around the IFE kernel
// (hls/ife, ife_preintegrate.h), on the memories it holds (ife_state):
//   FIFO         the IMU samples as they arrive (binary32 words, the paper's
//                IMU interface), in arrival order; after a frame only the
//                last sample at or before it is kept (the one in force at
//                the next frame interval's start) with the later ones;
//   frame step   the interval from the previous frame to this one, at the
//                newest state's biases, rotation only: its rotation is the VFE's
//                R_bprev_bcurr (identity when no sample was used), its
//                report the host's "IMU between frames" message;
//   keyframe     the same interval appended to the preintegration since the
//                last keyframe (golden integrate_interval frame by frame:
//                the pieces cut at the frame times), which the BE takes
//                as the IMU factor at the next keyframe and the prediction
//                of every frame in between.
// The IFE kernel applies golden's rules to the whole FIFO: a sample before
// the interval is replaced by the next one at or before its start and the
// first one at or after its end closes it (the rates at the frame's time
// are interpolated between the samples around it: the host pushes the IMU up
// to that sample before the frame), so the FIFO's older and newer samples
// do not change the deltas.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/ife/ife_config.h"
#include "navion/ife/ife_preintegrate.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

using chip_preint = ife::preint<double>;

inline constexpr int kImuFifo = tops::kIfeMaxSamples;  // 512 samples
inline constexpr int kImuWords = 6;                    // gyro x y z, accel x y z (binary32)

struct ife_state {
  std::int64_t t[kImuFifo];
  float gyro[3 * kImuFifo], accel[3 * kImuFifo];
  int count;
  bool have_prev;
  std::int64_t prev_ns;
  chip_preint keyframe;                         // since the last keyframe
  chip_preint step;                             // the last frame interval
  ife::interval_report step_rep, keyframe_rep;  // the sub-module's reports, on the chip
};

// The sub-modules: one interval of the IFE kernel, and its prediction.
NAVION_NO_INLINE static inline void blk_ife_interval(chip_preint& s, const ife::imu_params& prm,
                                                     const std::int64_t t[kImuFifo],
                                                     const float gyro[3 * kImuFifo],
                                                     const float accel[3 * kImuFifo], int n,
                                                     std::int64_t t_begin, std::int64_t t_end,
                                                     bool full, ife::interval_report& rep) {
  rep =
      ife::preintegrate_interval<double, kImuFifo>(s, prm, t, gyro, accel, n, t_begin, t_end, full);
}

NAVION_NO_INLINE static inline void blk_ife_predict(const chip_preint& s, double gravity,
                                                    const double Ri[9], const double vi[3],
                                                    const double pi[3], const double bg[3],
                                                    const double ba[3], double Rj[9], double vj[3],
                                                    double pj[3]) {
  ife::preint_predict(s, gravity, Ri, vi, pi, bg, ba, Rj, vj, pj);
}

NAVION_INLINE void ife_start_interval(ife_state& s, const double bg[3], const double ba[3]) {
  ife::preint_reset(s.keyframe, bg, ba);
}

NAVION_INLINE void ife_reset(ife_state& s) {
  const double z[3] = {0.0, 0.0, 0.0};
  s.count = 0;
  s.have_prev = false;
  s.prev_ns = 0;
  ife::preint_reset(s.step, z, z);
  ife_start_interval(s, z, z);
}

NAVION_INLINE float word_to_float(std::uint32_t w) {
  float f;
  __builtin_memcpy(&f, &w, sizeof f);
  return f;
}

namespace detail {

// Drops the older half of the FIFO.
NAVION_INLINE void ife_drop_older_half(ife_state& s) {
  const int h = s.count / 2;
ife_drop:
  for (int k = h; k < s.count; ++k) {
    s.t[k - h] = s.t[k];
    for (int c = 0; c < 3; ++c) {
      s.gyro[3 * (k - h) + c] = s.gyro[3 * k + c];
      s.accel[3 * (k - h) + c] = s.accel[3 * k + c];
    }
  }
  s.count -= h;
}

}  // namespace detail

// Appends n samples (t_ns[k], words[6 k ..]); returns how many the FIFO
// took. Before the first frame a full FIFO drops its older half (only the
// last sample at or before the first frame is ever integrated); after it,
// the samples past a full FIFO are refused.
NAVION_INLINE int ife_push(ife_state& s, int n, const std::int64_t t_ns[],
                           const std::uint32_t words[]) {
  int taken = 0;
ife_push_samples:
  for (int k = 0; k < n; ++k) {
    if (s.count >= kImuFifo && !s.have_prev) detail::ife_drop_older_half(s);
    if (s.count >= kImuFifo) break;
    const int i = s.count;
    s.t[i] = t_ns[k];
    for (int c = 0; c < 3; ++c) {
      s.gyro[3 * i + c] = word_to_float(words[kImuWords * k + c]);
      s.accel[3 * i + c] = word_to_float(words[kImuWords * k + 3 + c]);
    }
    ++s.count;
    ++taken;
  }
  return taken;
}

// The frame at t_ns: the step since the previous frame at biases (bg, ba),
// R_bprev_bcurr (row-major) and its report, and the keyframe interval
// extended by it. The first frame integrates nothing (R = I, report zero).
NAVION_INLINE void ife_frame(ife_state& s, const ife::imu_params& prm, std::int64_t t_ns,
                             const double bg[3], const double ba[3], double R[9],
                             ife::interval_report& rep) {
  for (int k = 0; k < 9; ++k) R[k] = k % 4 == 0 ? 1.0 : 0.0;
  // Field by field: a whole-struct copy from a temporary would reach the
  // report's port as a byte loop over its padding.
  rep.issues = ife::kImuOk;
  rep.used = rep.out_of_order = rep.duplicates = rep.non_finite = 0;
  rep.largest_hold_ns = 0;
  rep.end_holds = 0;
  if (s.have_prev) {
    ife::preint_reset(s.step, bg, ba);
    blk_ife_interval(s.step, prm, s.t, s.gyro, s.accel, s.count, s.prev_ns, t_ns, false,
                     s.step_rep);
    rep = s.step_rep;
    if (rep.used > 0)
      for (int k = 0; k < 9; ++k) R[k] = s.step.dR[k];
    blk_ife_interval(s.keyframe, prm, s.t, s.gyro, s.accel, s.count, s.prev_ns, t_ns, true,
                     s.keyframe_rep);
  }
  // Keep the last sample at or before the frame and the later ones.
  int keep = 0;
ife_find_kept:
  for (int k = 0; k < s.count; ++k)
    if (s.t[k] <= t_ns) keep = k;
  int m = 0;
ife_shift:
  for (int k = keep; k < s.count; ++k) {
    s.t[m] = s.t[k];
    for (int c = 0; c < 3; ++c) {
      s.gyro[3 * m + c] = s.gyro[3 * k + c];
      s.accel[3 * m + c] = s.accel[3 * k + c];
    }
    ++m;
  }
  s.count = m;
  s.have_prev = true;
  s.prev_ns = t_ns;
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
