// Smooth analytic drone-like trajectory: rest on the ground, take-off, hover, then a
// flight of sums of sinusoids in position and yaw with roll/pitch following the
// horizontal acceleration. Every derivative is analytic, so the IMU is exact.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "navion/synth/motion.h"
#include "navion/synth/preset.h"

namespace navion::synth {

class Trajectory : public Motion {
 public:
  static constexpr double kRestEnd = 0.5;        // on the ground until here [s]
  static constexpr double kTakeoffEnd = 3.0;     // climbing until here
  static constexpr double kFlightStart = 3.5;    // hover until here
  static constexpr double kFlightRampEnd = 6.5;  // flight amplitude ramps in until here
  static constexpr int kTerms = 3;               // sinusoids per axis

  Trajectory(std::uint64_t seed, const Preset& preset);

  BodyState at(double t) const override;

  // Drone frame (x forward, y left, z up) to EuRoC IMU frame (x up, y right, z forward).
  static Eigen::Matrix3d R_drone_imu();

  const Eigen::Vector3d& start() const { return start_; }
  double hover_height() const { return hover_z_; }

 private:
  struct Sines {
    std::array<double, kTerms> amp{}, omega{};
    // value and first three derivatives of sum amp * sin(omega * tau)
    std::array<double, 4> eval(double tau) const;
  };
  Eigen::Vector3d start_;
  double yaw0_ = 0;
  double hover_z_ = 1.3;
  Sines axis_[3];
  Sines yaw_;
};

}  // namespace navion::synth
