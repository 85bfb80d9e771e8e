// The golden VIO pipeline: vision front end (golden/vfe), IMU preintegration
// (golden/ife) and the fixed-lag smoother (golden/be), frame by frame.
//
// Every frame: the IMU between the previous frame and this one is
// preintegrated (its rotation predicts the features for FT) and added to the
// preintegration since the last keyframe; the VFE tracks. Before the first
// state is known, keyframes go to the initialization (initializer.h): from
// rest, from motion (stereo: keyframes are collected until motion_keyframes
// intervals of stereo motion are there) or, in mono, from gravity with a
// loose velocity prior; the keyframe's stereo depths start the first
// landmarks. After that, every keyframe goes to the back end (IMU factor,
// vision factors, marginalization); a keyframe without features is IMU only.
// The tracking-rate pose of every frame is the newest keyframe state
// propagated by the IMU. The testbench runs it over a dataset sequence
// (navion/run/run_vio.h).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "navion/common/calibration.h"
#include "navion/common/imu_sample.h"
#include "navion/common/pose.h"
#include "navion/golden/be/smoother.h"
#include "navion/golden/be/stage.h"
#include "navion/golden/common/camera.h"
#include "navion/golden/ife/preintegration.h"
#include "navion/golden/ife/stage.h"
#include "navion/golden/vfe/frontend.h"
#include "navion/golden/vio/config.h"
#include "navion/golden/vio/initializer.h"
#include "navion/golden/vio/stationarity.h"
#include "navion/golden/vio/keyframe_diagnostics.h"

namespace navion::golden::vio {

// CPU time of the pipeline's thread per stage, milliseconds (sums over the
// run; one core, independent of other load on the machine).
struct StageTimes {
  double image_load_ms = 0;    // PNG decoding
  double vfe_ms = 0;           // all frames
  double vfe_keyframe_ms = 0;  // the keyframes' share of vfe_ms
  double ife_ms = 0;           // preintegration
  double be_linearize_ms = 0;
  double be_solve_ms = 0;
  double be_marginalize_ms = 0;
  double be_retract_ms = 0;
  double be_ms() const { return be_linearize_ms + be_solve_ms + be_marginalize_ms + be_retract_ms; }
  double total_ms = 0;  // the whole run, image loading included (set by the runner)
  double wall_ms = 0;   // the whole run in wall-clock time (set by the runner)
};

struct VioResult {
  Trajectory keyframes;  // each keyframe's state right after its own optimization (causal)
  Trajectory
      smoothed_keyframes;  // each keyframe's state when it left the window (fixed-lag smoothed)
  Trajectory tracking;     // every frame after initialization, IMU-propagated (tracking rate)
  std::vector<be::MapPoint> map;   // landmarks triangulated by the back end
  std::size_t frames = 0;          // frames processed
  std::size_t vfe_keyframes = 0;   // keyframes chosen by the front end
  std::size_t be_keyframes = 0;    // keyframes optimized by the back end (after initialization)
  std::size_t resets = 0;          // back-end resets
  std::size_t damped_solves = 0;   // keyframes that needed damping
  std::size_t vision_factors = 0;  // summed over keyframes
  std::array<std::size_t, be::kLandmarkStatusCount> landmark_status{};  // summed over keyframes
  std::size_t h_nonzero_blocks = 0;  // summed over keyframes (lower triangle, 15x15 blocks)
  std::string init_mode;             // rest | motion | gravity (mono from motion) | none
  std::int64_t init_t_ns = 0;
  std::size_t rest_frames = 0;     // frames the stationarity detector found at rest (rest.detect)
  std::size_t rest_keyframes = 0;  // back-end keyframes added at rest (zero-velocity updates)
  std::size_t rest_tracked_keyframes =
      0;  // front-end keyframes at rest the back end did not take (vio.rest_keyframe_interval)
  // Mono from rest: when the tracks' parallax let vision into the back end
  // (0: vision from the start or never).
  std::int64_t vision_t_ns = 0;
  StageTimes times;
  double fps_tracking = 0;              // frames / total CPU time (image loading included)
  double ms_per_keyframe = 0;           // (VFE at keyframes + BE) / back-end keyframes
  std::vector<vfe::StageStats> stages;  // implementation, calls and RTL cycles of every VFE stage
  ife::StageStats
      ife_stage;  // the same for the IFE (calls: keyframe intervals) and the BE (keyframes)
  ife::StageStats be_stage;
  std::size_t vfe_frame_keyframes = 0;  // keyframes among `frames` (for cycles per frame)
  std::vector<std::string> messages;    // first vio.max_messages messages
  std::size_t dropped_messages = 0;
  std::vector<KeyframeDiagnostics> keyframe_log;  // every back-end keyframe, initialization first
};

// Camera models from the rig calibration (T_B_S of the camera relative to
// the IMU, which is the estimator's body frame).
PinholeRadtan camera_from_calibration(const CameraCalibration& cam, const ImuCalibration& imu);

// The stage implementations of a run: factories for the VFE's stages, the
// IFE and the BE; a null factory is golden (testbench/stages makes the C-sim
// and RTL ones).
struct PipelineStages {
  vfe::StageFactory vfe;
  vfe::FrontEndFactory frontend;  // set: the whole front end (then `vfe` is not used)
  ife::PreintegrationFactory ife;
  be::BackEndFactory be;
  // Set: the first state at a keyframe time (the true one, testbench/oracle)
  // instead of the initializer's; used at the first keyframe after the rest
  // window (init mode "oracle"), nullopt to wait for a later keyframe.
  std::function<std::optional<be::KeyframeState>(std::int64_t t_ns)> initial_state;
  PipelineStages() = default;
  PipelineStages(vfe::StageFactory v) : vfe(std::move(v)) {}  // NOLINT: the VFE's stages only
};

class VioPipeline {
 public:
  // `stages` makes the stage implementations (default: golden).
  VioPipeline(const VioConfig& config, const Calibration& calibration,
              const PipelineStages& stages = {});
  ~VioPipeline();

  // Processes one frame; `imu` holds every IMU sample received so far (at
  // least those from before the previous frame to this one), in time order.
  // `right` may be empty on frames that are not keyframes and in mono mode.
  void process(std::int64_t t_ns, const cv::Mat& left, const cv::Mat& right,
               std::span<const ImuSample> imu);

  // Moves the results out (active landmarks added to the map, the window's
  // states to the smoothed trajectory).
  VioResult finish();

  VioResult& result() { return result_; }
  bool initialized() const { return backend_ && backend_->initialized(); }
  const be::BackEnd* backend() const { return backend_.get(); }
  const vfe::FrontEnd& frontend() const { return *vfe_; }

 private:
  std::vector<be::FeatureObservation> features_for_backend(
      const std::vector<vfe::Observation>& features) const;
  std::vector<be::FeatureObservation> features_for_backend(const vfe::FrameOutput& out) const {
    return features_for_backend(out.features);
  }
  // Mono deferred vision: the features the back end gets at this keyframe
  // (none until the parallax since the last rest keyframe is enough).
  std::vector<be::FeatureObservation> deferred_features(const vfe::FrameOutput& out, bool at_rest);
  bool try_initialize(const vfe::FrameOutput& out, std::span<const ImuSample> imu);
  void start(std::int64_t t_ns, const be::KeyframeState& x, const be::Mat15& prior,
             const std::vector<be::FeatureObservation>& features);
  void message(const std::string& m);
  void record(const vfe::FrameOutput& out, const be::KeyframeReport* report);
  Pose to_pose(std::int64_t t_ns, const Eigen::Matrix3d& R_w_b, const Eigen::Vector3d& p_w_b) const;

  VioConfig config_;
  ife::ImuParams imu_params_;
  PinholeRadtan left_, right_;
  Eigen::Isometry3d T_B_imu_;  // IMU in the calibration's body frame
  std::unique_ptr<vfe::FrontEnd> vfe_;
  std::unique_ptr<be::BackEnd> backend_;
  be::VisionCamera be_camera_;
  std::unique_ptr<ife::PreintegrationStage> ife_;  // the IMU since the last keyframe
  Initializer initializer_;
  std::function<std::optional<be::KeyframeState>(std::int64_t)> initial_state_;
  std::vector<vfe::Observation> previous_keyframe_;  // the last recorded keyframe's tracks
  bool have_prev_ = false;
  std::int64_t prev_t_ns_ = 0;
  std::int64_t first_t_ns_ = 0;
  std::vector<MotionKeyframe> pending_;  // keyframes collected for the initialization from motion
  std::uint64_t smoothed_next_ = 0;      // next keyframe id to record as smoothed
  bool waiting_reported_ = false;
  // Stationarity (stationarity.h) and the keyframe rule at rest.
  StationarityDetector rest_;
  bool rest_since_keyframe_ = true;  // every frame since the last back-end keyframe at rest
  bool last_keyframe_rest_ = false;  // the last back-end keyframe was at rest
  std::int64_t last_keyframe_t_ns_ = 0;
  bool zupt_reported_ = false;
  // Mono from rest: vision waits for parallax since the anchor, the last
  // back-end keyframe at rest (its tracks, its id, the body's rotation since).
  bool vision_deferred_ = false;
  std::vector<vfe::Observation> anchor_features_;
  std::uint64_t anchor_id_ = 0;
  Eigen::Matrix3d R_anchor_b_ = Eigen::Matrix3d::Identity();
  VioResult result_;
};

}  // namespace navion::golden::vio
