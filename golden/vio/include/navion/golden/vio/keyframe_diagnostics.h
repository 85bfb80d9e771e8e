// What the pipeline records at every keyframe of the back end, for error
// attribution (testbench/run writes it as keyframes.csv with the errors
// against ground truth): the front end's tracks, RANSAC and parallax, the
// back end's vision factors, and the estimate with its pose covariance.
#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include <Eigen/Core>

#include "navion/golden/vfe/frontend.h"

namespace navion::golden::vio {

struct KeyframeDiagnostics {
  std::int64_t t_ns = 0;
  bool initialization = false;   // the keyframe the back end started (or restarted) with
  int features = 0;              // tracks given to the back end
  int continued = 0;             // of them, tracks seen at the previous keyframe too
  double track_length_mean = 0;  // keyframes each track has been seen in (Observation::age)
  int track_length_min = 0;
  int mono_inliers = -1;    // 2-point RANSAC inliers (-1: not run)
  int stereo_inliers = -1;  // 1-point RANSAC inliers (-1: not run)
  int vision_factors = 0;   // landmarks in the last linearization
  // Mean rotation-compensated displacement of the continued tracks since the
  // previous keyframe, pixels (NaN without continued tracks): see parallax_px.
  double parallax_px = std::numeric_limits<double>::quiet_NaN();
  bool reset = false;  // the back end reset its window at this keyframe
  // The estimate right after this keyframe's optimization (body = IMU frame).
  Eigen::Matrix3d R_w_b = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_w_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_w_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d bg = Eigen::Vector3d::Zero(), ba = Eigen::Vector3d::Zero();
  // Marginal covariance of the pose [dtheta (body), dp (world)] when the back
  // end computes it (be::BackEnd::latest_pose_covariance).
  bool has_covariance = false;
  Eigen::Matrix<double, 6, 6> pose_covariance = Eigen::Matrix<double, 6, 6>::Zero();
};

// Mean over the tracks of `current` whose id is in `previous` of
// f * |x_n - pi(R_ckf_c^T f_kf)|: the displacement in undistorted normalized
// coordinates times the focal length `f`, after removing the camera rotation
// R_ckf_c since the previous keyframe (the front end's, from the IMU). NaN
// when no track is common. `continued` returns the number of common tracks.
double parallax_px(std::span<const vfe::Observation> previous,
                   std::span<const vfe::Observation> current, const Eigen::Matrix3d& R_ckf_c,
                   double f, int& continued);

}  // namespace navion::golden::vio
