// A timestamped pose of the body in the world frame, and a trajectory of them
// (estimates and ground truth alike); the testbench's evaluation reads, writes and
// compares them.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace navion {

struct Pose {
  std::int64_t t_ns = 0;                                  // timestamp, ns
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            // position in world
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // orientation in world
};

using Trajectory = std::vector<Pose>;

}  // namespace navion
