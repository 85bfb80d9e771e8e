// keyframes.csv of a run: the pipeline's per-keyframe diagnostics
// (golden/vio keyframe_diagnostics.h) with the errors against ground truth,
// one row per back-end keyframe, initialization first:
//   index, t_s (from the first frame), initialization (1 for the keyframe the
//   window started or restarted with), features, continued (tracks also at
//   the previous keyframe), track_len_mean, track_len_min (keyframes seen
//   in), mono_inliers, stereo_inliers (-1: RANSAC not run), vision_factors,
//   parallax_px (rotation-compensated, see parallax_px()),
//   rot_err_deg, trans_err_m: the keyframe pose after the run's alignment
//   (metrics.json "alignment"/"transform", SE(3) stereo, Sim(3) mono) against
//   the ground truth interpolated at its stamp;
//   rot_err_init_deg, trans_err_init_m: the same with the ground truth put in
//   the estimator's world by the position and yaw of the initialization
//   keyframe (the gauge its prior fixes; meaningful on paths too short for
//   the alignment's rotation), the error in the error state of golden/be
//   state.h ([Log(R_est^T R_true), p_true - p_est]);
//   nees_pose (6-dof), nees_rot (3-dof): that error against the pose's
//   marginal covariance from the smoother (be::BackEnd::latest_pose_covariance);
//   bg_{x,y,z}, ba_{x,y,z}: the estimated biases; bg_true_*, ba_true_*: the
//   ground truth's (nearest state).
// Unknown values are nan (no ground truth, no covariance, the stamp outside
// the ground truth).
#pragma once

#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "navion/dataset/types.h"
#include "navion/golden/vio/pipeline.h"

namespace navion::run {

struct KeyframeErrors {
  double t_s;  // from the first frame
  double rot_err_deg, trans_err_m, rot_err_init_deg, trans_err_init_m, nees_pose, nees_rot;
  Eigen::Vector3d bg_true, ba_true;
};

// Errors of every keyframe of r.keyframe_log; `R_align`, `t_align`, `s_align`
// the alignment applied to the estimate (p -> s R p + t), identity without one.
std::vector<KeyframeErrors> keyframe_errors(const golden::vio::VioResult& r,
                                            const dataset::Sequence& sequence,
                                            const Eigen::Matrix3d& R_align,
                                            const Eigen::Vector3d& t_align, double s_align);

// Writes keyframes.csv atomically; returns its summary for metrics.json
// "keyframe_diagnostics": keyframes, with_covariance, mean and median of
// nees_pose and nees_rot (over the keyframes with a covariance and ground
// truth; the initialization keyframe has none), rot_err_rmse_deg,
// trans_err_rmse_m, rot_err_init_rmse_deg, means of track_len_mean, vision_factors and parallax_px,
// and the final bias errors |bg - bg_true|, |ba - ba_true|.
nlohmann::json write_keyframe_log(const std::filesystem::path& file,
                                  const golden::vio::VioResult& r,
                                  const std::vector<KeyframeErrors>& errors);

}  // namespace navion::run
