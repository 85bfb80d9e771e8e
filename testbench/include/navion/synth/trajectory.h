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
  static constexpr double kRestEnd = 0.5;        // on the ground until here [s] (default rest)
  static constexpr double kTakeoffEnd = 3.0;     // climbing until here
  static constexpr double kFlightStart = 3.5;    // hover until here
  static constexpr double kFlightRampEnd = 6.5;  // flight amplitude ramps in until here
  static constexpr int kTerms = 3;               // sinusoids per axis

  // `rest_s`: time on the ground before the take-off [s]; the whole schedule
  // below shifts by rest_s - kRestEnd (the default keeps it as listed).
  Trajectory(std::uint64_t seed, const Preset& preset, double rest_s = kRestEnd);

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
  BodyState at_schedule(double t) const;  // t on the listed schedule
  double shift_ = 0;                      // rest_s - kRestEnd
  Eigen::Vector3d start_;
  double yaw0_ = 0;
  double hover_z_ = 1.3;
  Sines axis_[3];
  Sines yaw_;
};

}  // namespace navion::synth
