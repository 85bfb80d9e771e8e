// A body trajectory through given poses (a real flight's ground truth), smooth
// enough to differentiate twice for the IMU. The rule:
//  1. at knots every knot_s (default 0.05 s) over the poses' span, a local linear
//     fit to the poses within +-3 smoothing_s, Gaussian-weighted with standard
//     deviation smoothing_s (default 0.05 s): positions in R^3, rotations in the
//     tangent space of the pose nearest the knot (smoothing_s = 0: interpolation,
//     linear in position, slerp in rotation);
//  2. a uniform cubic B-spline through those knot values: in position the
//     standard one, in rotation the cumulative one on SO(3)
//     R(u) = C_{i-1} prod_j exp(B~_j(u) log(C_{i+j-2}^T C_{i+j-1})), whose control
//     points are solved so that the spline passes through the knot values
//     (Jacobi iterations until the largest correction is below 1e-12).
// Velocity, acceleration and the body angular rate are the spline's analytic
// derivatives, so the IMU derived from them integrates back to the spline.
// The poses are of the body (IMU) frame in a world with z up (EuRoC's and TUM's
// ground-truth convention).
#pragma once

#include <string>
#include <vector>

#include "navion/common/pose.h"
#include "navion/synth/motion.h"

namespace navion::synth {

struct SplineOptions {
  double knot_s = 0.05;       // knot spacing [s]
  double smoothing_s = 0.05;  // Gaussian smoothing of the poses [s], 0 = interpolate
  double max_gap_s = 0.5;     // a larger gap between two poses is an error
};

class SplineTrajectory : public Motion {
 public:
  // Throws std::invalid_argument naming `source` and the pose: fewer than two poses,
  // non-increasing stamps, a gap over max_gap_s, a span shorter than two knots.
  SplineTrajectory(const Trajectory& poses, const std::string& source,
                   const SplineOptions& options = {});

  // The first and last margin() seconds of the poses only pin the spline's ends;
  // the trajectory flown starts at start_ns() = first stamp + margin() and lasts
  // duration() = span - 2 margin().
  // t in seconds from start_ns(); clamped to [0, duration()].
  BodyState at(double t) const override;
  double duration() const { return duration_ - 2 * margin_; }
  double margin() const { return margin_; }  // max(2 knot_s, 3 smoothing_s)
  std::int64_t start_ns() const;
  // Bounding box of the spline's positions (sampled every 10 ms).
  const Eigen::Vector3d& lo() const { return lo_; }
  const Eigen::Vector3d& hi() const { return hi_; }

 private:
  std::size_t first_at(const Trajectory& poses, double t) const;  // first pose at or after t
  // Fitted value at knot time t [s from the first pose], outside the span extrapolated.
  Eigen::Vector3d knot_position(const Trajectory& poses, double t) const;
  Eigen::Matrix3d knot_rotation(const Trajectory& poses, double t) const;
  BodyState spline_at(double t) const;  // t from the first pose
  Eigen::Vector3d position_at_knot(int j) const;
  Eigen::Matrix3d rotation_at_knot(int j) const;

  SplineOptions options_;
  std::int64_t start_ns_ = 0;  // the first pose's stamp
  double duration_ = 0;        // the poses' span
  double margin_ = 0;
  int segments_ = 0;
  // Control points c_{-1} .. c_{segments+1}, stored from index 0.
  std::vector<Eigen::Vector3d> cp_;
  std::vector<Eigen::Matrix3d> cr_;
  Eigen::Vector3d lo_, hi_;
};

}  // namespace navion::synth
