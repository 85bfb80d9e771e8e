// The back end as an exchangeable pipeline stage: the public role of the
// fixed-lag smoother (smoother.h) as the pipeline (golden/vio) uses it:
// start the window, add a keyframe (marginalize, predict, Gauss-Newton with
// its safeguards), read the window's states and the keyframe's report, and
// collect the map points. The golden implementation is Smoother;
// testbench/stages adds the BE kernels' tops in C simulation.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include "navion/golden/be/smoother.h"
#include "navion/golden/ife/stage.h"

namespace navion::golden::be {

using StageStats = ife::StageStats;

class BackEnd {
 public:
  virtual ~BackEnd() = default;
  virtual bool initialized() const = 0;
  // Starts the window with the first keyframe and a prior on it.
  virtual void initialize(std::int64_t t_ns, const KeyframeState& x0,
                          const Mat15& prior_information,
                          const std::vector<FeatureObservation>& features) = 0;
  // Adds a keyframe; `pim` integrates from the previous keyframe to this one.
  virtual const KeyframeReport& add_keyframe(std::int64_t t_ns, const ife::Preintegration& pim,
                                             const std::vector<FeatureObservation>& features) = 0;
  virtual const KeyframeState& latest() const = 0;
  virtual const std::deque<KeyframeState>& states() const = 0;  // oldest first
  virtual std::uint64_t first_id() const = 0;                   // keyframe id of states()[0]
  virtual const KeyframeReport& report() const = 0;
  // Landmarks that left the window since the last call.
  virtual std::vector<MapPoint> take_finished_points() = 0;
  // Landmarks of the window with a valid triangulation.
  virtual std::vector<MapPoint> active_points() const = 0;
  // Marginal covariance of the newest keyframe's pose [dtheta, dp] from the
  // window's information matrix (Smoother::pose_covariance); false where the
  // implementation does not compute it.
  virtual bool latest_pose_covariance(Eigen::Matrix<double, 6, 6>& /*covariance*/) const {
    return false;
  }
  // Zero-velocity updates (Smoother::set_stationary): whether this back end
  // has them, and the rest flag of the keyframes initialized or added from
  // now on. An implementation without them ignores the flag (the pipeline
  // says so once).
  virtual bool supports_zupt() const { return false; }
  virtual void set_stationary(bool /*at_rest*/) {}
  virtual void set_zupt_params(const ZuptParams& /*params*/) {}
  // Smoother::add_observations; false where the implementation has no such
  // entry (the pipeline then starts the landmarks at the current keyframe).
  virtual bool add_observations(std::uint64_t /*kf*/,
                                const std::vector<FeatureObservation>& /*features*/) {
    return false;
  }
  const StageStats& stats() const { return stats_; }

 protected:
  explicit BackEnd(const char* implementation) {
    stats_.stage = "be";
    stats_.implementation = implementation;
  }
  StageStats stats_;
};

// Builds the back end for the pipeline: parameters, the camera of the
// vision factors (rectified left with baseline, or undistorted left for
// mono) and the mode.
using BackEndFactory = std::function<std::unique_ptr<BackEnd>(
    const BeParams& params, const VisionCamera& camera, bool stereo)>;

// The Smoother: the golden back end.
std::unique_ptr<BackEnd> golden_backend(const BeParams& params, const VisionCamera& camera,
                                        bool stereo);

}  // namespace navion::golden::be
