// What the generator renders and integrates: the body's state as a function of
// time, from the preset's analytic flight (trajectory.h) or a spline through a
// given ground truth (spline_trajectory.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace navion::synth {

inline constexpr double kGravity = 9.81;  // world z is up

// State of the body (= IMU) frame. EuRoC's IMU frame has x up and z forward when level.
struct BodyState {
  double t = 0;
  Eigen::Vector3d p_w_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_w_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_w_b = Eigen::Vector3d::Zero();  // acceleration in world
  Eigen::Matrix3d R_w_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d omega_b = Eigen::Vector3d::Zero();  // angular velocity in body
  // Specific force measured by an ideal accelerometer: R_w_b^T (a - g).
  Eigen::Vector3d specific_force_b() const {
    return R_w_b.transpose() * (a_w_b + Eigen::Vector3d(0, 0, kGravity));
  }
};

class Motion {
 public:
  virtual ~Motion() = default;
  // t in seconds from the sequence's first stamp.
  virtual BodyState at(double t) const = 0;
};

}  // namespace navion::synth
