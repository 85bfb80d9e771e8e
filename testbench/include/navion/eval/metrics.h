// Trajectory metrics as the community computes them: association by timestamp,
// alignment, ATE, relative error over sub-trajectories, normalized error, JSON.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "navion/eval/align.h"
#include "navion/eval/trajectory.h"

namespace navion::eval {

struct AssociationOptions {
  bool interpolate = true;  // interpolate ground truth at estimate stamps (else nearest)
  double max_gap_s = 0.1;   // interpolation: largest gap between bracketing GT samples
  double max_dt_s = 0.02;   // nearest: largest stamp difference
};

// Both limits must lie in [0, kMaxAssociationS] seconds (finite, so their
// nanoseconds fit int64); associate() throws std::invalid_argument otherwise.
constexpr double kMaxAssociationS = 3600.0;

// Pairs of poses at the estimate's stamps.
struct Association {
  Trajectory est, gt;
};

Association associate(const Trajectory& est, const Trajectory& gt,
                      const AssociationOptions& opt = {});

struct RelativeError {
  double fraction = 0;  // sub-trajectory length as a fraction of the path length
  double distance_m = 0;
  std::size_t pairs = 0;
  double trans_rmse_m = 0, trans_mean_m = 0, trans_median_m = 0;
  double trans_mean_pct = 0;  // mean of 100 * error / travelled distance
  double rot_rmse_deg = 0, rot_mean_deg = 0;
};

struct EvalOptions {
  Alignment alignment = Alignment::kSE3;
  AssociationOptions association;
  std::vector<double> rpe_fractions = {0.1, 0.2, 0.3, 0.4, 0.5};
};

struct Metrics {
  std::size_t est_poses = 0, gt_poses = 0, matched = 0;
  Alignment alignment = Alignment::kSE3;
  Similarity transform;  // applied to the estimate
  double ate_rmse_m = 0, ate_mean_m = 0, ate_median_m = 0, ate_max_m = 0, ate_std_m = 0;
  double ate_rot_rmse_deg = 0;
  double path_length_m = 0;         // ground truth, over the matched time span
  double normalized_error_pct = 0;  // 100 * ate_rmse / path_length (the paper's metric)
  std::vector<RelativeError> rpe;
  double rpe_trans_mean_m = 0, rpe_trans_mean_pct = 0,
         rpe_rot_mean_deg = 0;  // averaged over lengths
  // Without alignment: the estimate put on the ground truth at the first
  // matched pose only (rotation and position, scale 1), as a user flying it
  // would see it: the position error at the last matched pose, as a
  // percentage of the path, and the RMSE of position and orientation.
  double drift_final_m = 0, drift_pct = 0;
  double first_pose_rmse_m = 0, first_pose_rot_rmse_deg = 0;
  // Spread of the matched ground-truth positions: standard deviation along
  // their principal axes (largest first), and along the largest horizontal
  // direction; the alignment's rotation needs two axes (one horizontal for
  // position + yaw) of at least kMinSpreadM.
  double spread_m[3] = {0, 0, 0};
  double horizontal_spread_m = 0;
  Trajectory aligned_est;  // aligned estimate at matched stamps
  Trajectory matched_gt;
  std::vector<double> position_errors_m;
  // Degenerate input that still gives an ATE, each "name: explanation":
  // stationary_ground_truth (path below kMinPathM: normalized error and
  // relative error are NaN, "null" in JSON, never 0 %), short_overlap
  // (matched span below kMinSpanS, or under half the estimate's poses
  // matched), no_relative_error (no sub-trajectory pair: relative errors NaN),
  // rotation_unobservable (the path too short or too straight for the
  // alignment's rotation: ate_rot_rmse_deg and the aligned errors are not
  // meaningful, first_pose_* are), scale_far_from_one (Sim(3) scale off 1 by
  // more than kMaxScaleError: the free scale hides a scale error; drift_* do
  // not).
  std::vector<std::string> warnings;
};

constexpr double kMinPathM = 1e-3;      // a shorter ground-truth path is stationary
constexpr double kMinSpanS = 1.0;       // a shorter matched span is a short overlap
constexpr double kMinSpreadM = 0.05;    // see Metrics::spread_m
constexpr double kMaxScaleError = 0.1;  // see scale_far_from_one

// Throws std::invalid_argument naming the defect for input that gives no
// meaningful error: too_few_ground_truth_poses (under 2), not_finite (a pose
// of either trajectory), no_overlap (under 3 estimate poses matched, with
// both time spans), estimate_diverged (ATE not finite). Warns (Metrics::
// warnings) on the degenerate cases listed there.
Metrics evaluate(const Trajectory& est, const Trajectory& gt, const EvalOptions& opt = {});

// Relative error over sub-trajectories of the given lengths (pairs of aligned poses).
std::vector<RelativeError> relative_errors(const Trajectory& est, const Trajectory& gt,
                                           const std::vector<double>& distances_m,
                                           double path_length_m);

nlohmann::json to_json(const Metrics& m);

}  // namespace navion::eval
