// One IMU sample, as in a row of EuRoC's imu0/data.csv.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace navion {

struct ImuSample {
  std::int64_t t_ns = 0;                            // timestamp, ns
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // angular rate w_RS_S in the IMU frame, rad/s
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // specific force a_RS_S in the IMU frame, m/s^2

  bool operator==(const ImuSample&) const = default;
};

}  // namespace navion
