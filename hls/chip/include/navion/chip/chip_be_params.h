// The IFE's and BE's run-time parameters as the chip's control reads them:
// decoded from the register file (chip_regmap.h). Every value the blocks
// take is an F32 register widened to binary64 (exact), or an integer
// register, so each equals the double the host adapters
// (testbench/stages/src/convert.cpp) take from the configuration decoded
// from the same words; max_gap_ns is llround(max_gap 1e9) in integer
// arithmetic on the widened value.
#pragma once

#include <cstdint>

#include "navion/be/be_gn_step.h"
#include "navion/be/be_linearize.h"
#include "navion/chip/chip_config.h"
#include "navion/chip/chip_vfe_params.h"
#include "navion/hls_pragmas.h"
#include "navion/ife/ife_preintegrate.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

// The control's own fields of the back end and the initialization's prior.
struct be_control {
  int horizon;        // keyframes in the window, 2 .. 20
  int iterations;     // Gauss-Newton iterations per keyframe, 1 .. 15
  int max_track_age;  // observations a landmark keeps, 2 .. 10
  int stereo;         // stereo landmarks (KF_STEREO)
  int stereo_right_rows;
  // Prior sigmas (the reset's looser prior is built from them).
  double prior_roll_pitch_sigma, prior_yaw_sigma, prior_position_sigma, prior_velocity_sigma,
      prior_gyro_bias_sigma, prior_accel_bias_sigma;
};

// Configuration errors the control reports (chip_status bits).
inline constexpr unsigned kCfgDampingRetries = 1u << 0;  // BE_DAMPING_RETRIES > 7: clamped to 7

namespace detail {

// llround(x) for x >= 0 below 2^62: truncation, then up when the fraction
// is at least one half (x - t is exact there).
NAVION_INLINE std::int64_t round_pos(double x) {
  if (!(x > 0)) return 0;
  const std::int64_t t = static_cast<std::int64_t>(x);
  return x - static_cast<double>(t) >= 0.5 ? t + 1 : t;
}

}  // namespace detail

NAVION_INLINE void decode_ife(const regfile& regs, ife::imu_params& p) {
  namespace reg = navion::chip::reg;
  using detail::f32;
  p.gyro_noise_density = f32(regs[reg::IMU_GYRO_NOISE_DENSITY]);
  p.gyro_random_walk = f32(regs[reg::IMU_GYRO_RANDOM_WALK]);
  p.accel_noise_density = f32(regs[reg::IMU_ACCEL_NOISE_DENSITY]);
  p.accel_random_walk = f32(regs[reg::IMU_ACCEL_RANDOM_WALK]);
  p.gravity = f32(regs[reg::IMU_GRAVITY]);
  p.max_gap_ns = detail::round_pos(f32(regs[reg::IMU_MAX_GAP]) * 1e9);
  p.bias_random_walk = regs[reg::IMU_BIAS_RANDOM_WALK] != 0 ? 1 : 0;
}

// Returns the configuration error bits (kCfg*).
NAVION_INLINE unsigned decode_be(const regfile& regs, be::be_params& p, be::step_params& s,
                                 be_control& c) {
  namespace reg = navion::chip::reg;
  using detail::f32;
  unsigned err = 0;
  c.horizon = static_cast<int>(regs[reg::BE_HORIZON]);
  c.iterations = static_cast<int>(regs[reg::BE_ITERATIONS]);
  c.max_track_age = static_cast<int>(regs[reg::BE_MAX_TRACK_AGE]);
  c.stereo = regs[reg::KF_STEREO] != 0 ? 1 : 0;
  c.stereo_right_rows = regs[reg::BE_STEREO_RIGHT_ROWS] != 0 ? 1 : 0;
  c.prior_roll_pitch_sigma = f32(regs[reg::BE_PRIOR_ROLL_PITCH_SIGMA]);
  c.prior_yaw_sigma = f32(regs[reg::BE_PRIOR_YAW_SIGMA]);
  c.prior_position_sigma = f32(regs[reg::BE_PRIOR_POSITION_SIGMA]);
  c.prior_velocity_sigma = f32(regs[reg::BE_PRIOR_VELOCITY_SIGMA]);
  c.prior_gyro_bias_sigma = f32(regs[reg::BE_PRIOR_GYRO_BIAS_SIGMA]);
  c.prior_accel_bias_sigma = f32(regs[reg::BE_PRIOR_ACCEL_BIAS_SIGMA]);

  p.vision.pixel_sigma = f32(regs[reg::BE_PIXEL_SIGMA]);
  p.vision.huber_pixels = f32(regs[reg::BE_HUBER_PIXELS]);
  p.vision.outlier_pixels = f32(regs[reg::BE_OUTLIER_PIXELS]);
  p.vision.min_depth = f32(regs[reg::BE_MIN_DEPTH]);
  p.vision.max_depth = f32(regs[reg::BE_MAX_DEPTH]);
  p.vision.min_parallax_deg = f32(regs[reg::BE_MIN_PARALLAX_DEG]);
  p.vision.landmark_condition = f32(regs[reg::BE_LANDMARK_CONDITION]);
  p.vision.triangulation_iterations = static_cast<int>(regs[reg::BE_TRIANGULATION_ITERATIONS]);
  p.vision.stereo = c.stereo;
  p.gyro_random_walk = f32(regs[reg::IMU_GYRO_RANDOM_WALK]);
  p.accel_random_walk = f32(regs[reg::IMU_ACCEL_RANDOM_WALK]);
  p.gravity = f32(regs[reg::IMU_GRAVITY]);
  p.pivot_floor = f32(regs[reg::BE_PIVOT_FLOOR]);
  p.condition_limit = f32(regs[reg::BE_CONDITION_LIMIT]);

  s.pivot_floor = p.pivot_floor;
  s.condition_limit = p.condition_limit;
  s.damping_initial = f32(regs[reg::BE_DAMPING_INITIAL]);
  s.damping_factor = f32(regs[reg::BE_DAMPING_FACTOR]);
  int retries = static_cast<int>(regs[reg::BE_DAMPING_RETRIES]);
  if (retries > be::kStepMaxAttempts - 1) {
    retries = be::kStepMaxAttempts - 1;
    err |= kCfgDampingRetries;
  }
  s.damping_retries = retries;
  s.max_step_rotation = f32(regs[reg::BE_MAX_STEP_ROTATION]);
  s.max_step_position = f32(regs[reg::BE_MAX_STEP_POSITION]);
  s.step_tolerance = f32(regs[reg::BE_STEP_TOLERANCE]);
  return err;
}

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
