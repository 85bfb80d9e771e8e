// The fixed-lag smoother of the back end (paper 2.3): a window of at most
// `horizon` keyframes, IMU factors between consecutive ones, structureless
// vision factors on the landmarks they observe, and one linear prior (the
// first keyframe's, later the marginalization prior). At every keyframe:
//   1. a full window marginalizes its oldest keyframe (Schur complement of
//      every factor touching it, which become the new prior, section 2.3),
//   2. the new keyframe is predicted from the previous one by the IMU,
//   3. Gauss-Newton on the manifold (`iterations` times, one by default as on
//      the chip): linearize into H dx = e (15x15 blocks), block-sparse
//      Cholesky and back-substitution, retract.
// A Cholesky failure, an ill-conditioned H or an implausible step is retried
// with Levenberg damping; when the retries run out the window is reset to the
// newest keyframe (IMU-predicted) with a fresh prior. Every such event is a
// message in the report. Keyframes added while the pipeline reports rest
// (set_stationary) get a zero-velocity factor, and two consecutive ones a
// zero-motion factor (ZuptParams).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "navion/golden/be/cholesky.h"
#include "navion/golden/be/imu_factor.h"
#include "navion/golden/be/linear_system.h"
#include "navion/golden/be/mono_factor.h"
#include "navion/golden/be/params.h"
#include "navion/golden/be/prior_factor.h"
#include "navion/golden/be/smart_factor.h"
#include "navion/golden/be/state.h"
#include "navion/golden/be/stereo_factor.h"
#include "navion/golden/be/zero_motion_factor.h"
#include "navion/golden/be/zero_velocity_factor.h"

namespace navion::golden::be {

// One feature of a keyframe, as the vision front end reports it.
//  stereo: z = (u_l, v, u_r) on the rectified pair (has_right when matched);
//  mono:   z = (f x, f y, 0) for the undistorted normalized point (x, y).
struct FeatureObservation {
  std::uint64_t id = 0;  // track id: the same landmark keeps its id across keyframes
  Vec3 z = Vec3::Zero();
  bool has_right = false;
};

struct MapPoint {
  std::uint64_t id = 0;
  Vec3 p_w = Vec3::Zero();
  int observations = 0;
  // Quality at export (NaN where the back end does not compute it), of the landmark
  // refined from p_w at the window's current states (p_w itself is the triangulation
  // of the last linearization, as the chip exports it). Output only: the smoother's
  // estimate does not use them.
  double reprojection_rms_px = std::numeric_limits<double>::quiet_NaN();  // per residual row
  // Distance from the last observing camera, and its standard deviation along that
  // camera's ray from the landmark's 3x3
  // information sum E^T E / pixel_sigma^2 (poses fixed; inf if singular).
  double depth_m = std::numeric_limits<double>::quiet_NaN();
  double depth_sigma_m = std::numeric_limits<double>::quiet_NaN();
};

struct KeyframeReport {
  std::int64_t t_ns = 0;
  int window = 0;          // keyframes in the window after this one was added
  int landmarks = 0;       // landmarks with at least one observation in the window
  int vision_factors = 0;  // landmarks that entered H (last linearization)
  std::array<int, kLandmarkStatusCount>
      landmark_status{};     // by LandmarkStatus (last linearization)
  int h_nonzero_blocks = 0;  // 15x15 blocks of H's lower triangle that factors touched
  bool stationary = false;   // this keyframe was added at rest
  int zupt_factors = 0;      // zero-velocity and zero-motion factors in H (last linearization)
  int iterations = 0;
  int damping_retries = 0;
  bool marginalized = false;
  bool reset = false;
  CholeskyReport cholesky;  // of the last solve
  double initial_cost = 0;  // at the first linearization
  double final_cost = 0;    // at the last linearization
  double step_norm = 0;     // |dx| of the last step
  double linearize_ms = 0, solve_ms = 0, marginalize_ms = 0, retract_ms = 0;
  std::vector<std::string> messages;
};

class Smoother {
 public:
  // `camera` is the rectified left camera with its baseline (stereo) or the
  // undistorted left camera (mono).
  Smoother(const BeParams& params, const VisionCamera& camera, bool stereo);

  bool initialized() const { return !states_.empty(); }
  // Starts the window with the first keyframe and a prior on it.
  void initialize(std::int64_t t_ns, const KeyframeState& x0, const Mat15& prior_information,
                  const std::vector<FeatureObservation>& features);
  // Adds a keyframe; `pim` integrates from the previous keyframe to this one.
  const KeyframeReport& add_keyframe(std::int64_t t_ns, const ife::Preintegration& pim,
                                     const std::vector<FeatureObservation>& features);

  // Observations of keyframe `kf` (an id in the window) given after it was
  // added: the mono pipeline's deferred vision hands the last rest
  // keyframe's tracks once there is parallax. Kept in keyframe order; a
  // landmark that already has an observation at `kf` keeps it. False when
  // `kf` is not in the window.
  bool add_observations(std::uint64_t kf, const std::vector<FeatureObservation>& features);

  // Whether the keyframes initialized or added from now on are at rest (the
  // pipeline's stationarity detector); with zupt.enabled they get the
  // zero-velocity and zero-motion factors of these sigmas.
  void set_stationary(bool at_rest) { stationary_ = at_rest; }
  void set_zupt_params(const ZuptParams& p) { zupt_ = p; }
  bool stationary() const { return stationary_; }
  // Per window slot: that keyframe was added at rest.
  const std::deque<bool>& rest_flags() const { return rest_; }

  // Prior information on a first keyframe at orientation R_w_b: roll/pitch
  // and yaw sigmas about the world axes, the rest per axis.
  static Mat15 prior_information(const BeParams& p, const Mat3& R_w_b);

  const KeyframeState& latest() const { return states_.back(); }
  const std::deque<KeyframeState>& states() const { return states_; }
  std::uint64_t first_id() const { return first_id_; }
  const LinearPrior& prior() const { return prior_; }
  const std::deque<ImuFactor>& imu_factors() const { return imu_; }
  const KeyframeReport& report() const { return report_; }
  std::size_t landmark_count() const { return landmarks_.size(); }
  // Marginal covariance of the pose [dtheta, dp] (state.h's error state) of
  // window slot `slot` (0 = oldest): the 6x6 block of H^-1, H the information
  // matrix of the window's last linearization (prior, IMU and vision
  // factors, undamped, at the states before that iteration's step). False
  // when no keyframe was optimized since the window started or was reset, or
  // H is not positive definite.
  bool pose_covariance(int slot, Eigen::Matrix<double, 6, 6>& covariance) const;
  // That information matrix H (null when pose_covariance has none).
  const BlockSystem* last_information() const { return have_H_ ? &last_H_ : nullptr; }

  // Landmarks that left the window since the last call (moved out).
  std::vector<MapPoint> take_finished_points();
  // Landmarks of the window with a valid triangulation.
  std::vector<MapPoint> active_points() const;

  // Linearizes every factor of the window at the current states into H
  // (reset to the window's size); returns the total cost. `only_oldest`
  // keeps only the factors that touch the oldest keyframe (and the prior):
  // what marginalization removes.
  double linearize(BlockSystem& H, bool only_oldest = false);
  // Marginalizes the oldest keyframe into the prior and drops it.
  void marginalize_oldest();
  // Replaces the window states (tests).
  void set_states(const std::deque<KeyframeState>& s) {
    states_ = s;
    rest_.resize(s.size(), false);
  }

 private:
  struct Obs {
    std::uint64_t kf;
    Vec3 z;
    bool has_right;
  };
  struct Landmark {
    std::vector<Obs> obs;  // oldest first, at most max_track_age
    Vec3 p_w = Vec3::Zero();
    bool valid = false;  // p_w from a valid triangulation
    int total = 0;       // observations ever added
  };

  void add_features(std::uint64_t kf, const std::vector<FeatureObservation>& features);
  bool solve_step(BlockSystem& H, Eigen::VectorXd& dx);
  void reset_window(const std::string& why);
  int slot(std::uint64_t kf) const { return static_cast<int>(kf - first_id_); }
  LandmarkLinearization linearize_landmark(Landmark& l) const;
  double linearize_zupt(BlockSystem& H, bool only_oldest);
  MapPoint export_point(std::uint64_t id, const Landmark& l) const;

  BeParams params_;
  bool stereo_;
  StereoFactor stereo_factor_;
  MonoFactor mono_factor_;
  std::deque<KeyframeState> states_;
  std::deque<bool> rest_;  // rest_[k]: slot k was added at rest
  bool stationary_ = false;
  ZuptParams zupt_;
  std::deque<ImuFactor> imu_;  // imu_[k] links slots k and k + 1
  std::uint64_t first_id_ = 0;
  LinearPrior prior_;
  std::map<std::uint64_t, Landmark> landmarks_;
  std::vector<MapPoint> finished_;
  BlockCholesky cholesky_;
  KeyframeReport report_;
  BlockSystem last_H_;  // the last linearization's H (pose_covariance)
  bool have_H_ = false;
};

}  // namespace navion::golden::be
