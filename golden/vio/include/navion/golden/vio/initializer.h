// The first state of the estimator, found before the back end has one.
//
//  - from rest: the IMU over the rest window before a keyframe is still (gyro
//    and accel steady, specific force of gravity's magnitude): the mean
//    specific force gives roll and pitch, the mean rate the gyro bias,
//    velocity and position zero;
//  - from motion (stereo): the translations between consecutive keyframes
//    come from their common stereo points (rotation from the gyro), and a
//    linear least-squares fit of the preintegrated motion gives the velocity
//    and gravity in the first keyframe's frame (as visual-inertial alignment
//    does); the state is that of the last keyframe;
//  - from gravity (mono): roll and pitch from the mean specific force over the
//    window, velocity unknown.
// World frames have z opposite to gravity; their yaw is left free.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "navion/common/imu_sample.h"
#include "navion/golden/be/state.h"
#include "navion/golden/ife/preintegration.h"
#include "navion/golden/vfe/frontend.h"
#include "navion/golden/vio/config.h"

namespace navion::golden::vio {

// Per-axis mean and standard deviation of the finite IMU samples in a window.
struct ImuWindowStats {
  Eigen::Vector3d gyro_mean = Eigen::Vector3d::Zero(), accel_mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_std = Eigen::Vector3d::Zero(), accel_std = Eigen::Vector3d::Zero();
  int n = 0;  // samples used
};

// Over the samples with t0_ns <= t_ns <= t1_ns; samples with a non-finite
// value are skipped.
ImuWindowStats imu_window_stats(std::span<const ImuSample> imu, std::int64_t t0_ns,
                                std::int64_t t1_ns);

// A world orientation R_w_b whose z axis is `up_b` (the direction opposite to
// gravity, in the body frame): R_w_b * up_b = z. Yaw is that of the shortest
// rotation.
Eigen::Matrix3d gravity_aligned(const Eigen::Vector3d& up_b);

// One keyframe collected for the initialization from motion.
struct MotionKeyframe {
  std::int64_t t_ns = 0;
  std::vector<vfe::Observation> features;  // its tracks; the valid stereo points are used
  ife::Preintegration pim;  // the IMU since the previous keyframe (unused for the first)
};

// The outcome of the initialization from motion.
struct MotionInit {
  std::optional<be::KeyframeState> state;                // the last keyframe's state, when accepted
  Eigen::Vector3d gravity_b0 = Eigen::Vector3d::Zero();  // least-squares gravity in the first
                                                         // keyframe's frame (before scaling), m/s^2
  std::string message;                                   // why it failed (empty on success)
};

class Initializer {
 public:
  // `params` gives the rest window and thresholds, `gravity` its magnitude
  // (m/s^2), `T_b_c` the left camera in the body (IMU) frame, `rest` the
  // gravity tolerance at rest.
  Initializer(const VioParams& params, double gravity, const Eigen::Isometry3d& T_b_c,
              const RestParams& rest = {});

  // The rest window's length, ns.
  std::int64_t rest_window_ns() const { return rest_window_ns_; }

  // From rest over the window ending at t_ns; nullopt when the IMU is not
  // at rest (fewer than 5 samples, a standard deviation at or above its
  // threshold, or a mean specific force rest.gravity_tolerance or more from
  // gravity).
  std::optional<be::KeyframeState> from_rest(std::span<const ImuSample> imu,
                                             std::int64_t t_ns) const;

  // From the motion through `keyframes` (at least two): fails with fewer
  // than 8 common stereo points between two consecutive keyframes or a
  // gravity estimate 30 % or more from its magnitude.
  MotionInit from_motion(std::span<const MotionKeyframe> keyframes) const;

  // Roll and pitch from the mean specific force over the window ending at
  // t_ns, nothing else; nullopt with fewer than 5 samples.
  std::optional<be::KeyframeState> from_gravity(std::span<const ImuSample> imu,
                                                std::int64_t t_ns) const;

 private:
  VioParams params_;
  RestParams rest_;
  double gravity_;
  Eigen::Isometry3d T_b_c_;
  std::int64_t rest_window_ns_;
};

}  // namespace navion::golden::vio
