// The vision front end: keyframe selection and feature-track management
// around FT, FD, UR, SM and GV, in mono or stereo mode.
//
// Every frame: FT tracks all features from the previous frame, starting from
// the positions the gyro rotation predicts. A frame becomes a keyframe when
// `interval` has passed since the last one or fewer than `min_tracked`
// features remain. At a keyframe, in this order: mono RANSAC (2-point)
// removes tracks inconsistent with the rotation since the last keyframe;
// in stereo mode UR rectifies the pair, SM triangulates every track and
// stereo RANSAC (1-point) removes 3D outliers; tracks older than
// `max_track_age` keyframes end; FD tops the features back up to
// `max_features` from the frame's candidate list (SM triangulates the new
// ones too).
//
// The rotation between frames comes from outside (IMU preintegration or
// ground truth) as R_bprev_bcurr: the body orientation of the current frame
// in the body frame of the previous one (Delta R_ij of Forster et al.).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "navion/golden/common/camera.h"
#include "navion/golden/vfe/lk_tracker.h"
#include "navion/golden/vfe/params.h"
#include "navion/golden/vfe/pyramid.h"
#include "navion/golden/vfe/ransac.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vfe/shi_tomasi.h"
#include "navion/golden/vfe/stages.h"
#include "navion/golden/vfe/stereo_match.h"

namespace navion::golden::vfe {

enum class FrameStatus {
  kOk,
  kAllTracksLost,  // every feature of the previous frame was lost (a keyframe re-detects)
  kNoFeatures,     // the frame ends with no feature at all (e.g. a textureless view)
};
const char* to_string(FrameStatus s);

// One feature as the back end sees it.
struct Observation {
  std::uint64_t id = 0;
  cv::Point2f px;  // raw (distorted) left pixel
  Eigen::Vector2d xn =
      Eigen::Vector2d::Zero();  // undistorted normalized left coordinates (x/z, y/z)
  int age = 1;  // keyframes the track has been seen in (1 = detected at the last keyframe)
  StereoPoint
      stereo;  // keyframes in stereo mode: the match and 3D point; otherwise status kNoRightImage
};

struct FrameOutput {
  std::int64_t timestamp_ns = 0;
  bool keyframe = false;
  FrameStatus status = FrameStatus::kOk;
  std::vector<Observation> features;  // the tracks after this frame
  int tracked = 0;                    // FT successes this frame
  int lost = 0;                       // FT failures this frame
  // Keyframes only.
  RansacResult mono;       // status kTooFewPoints when not run
  RansacResult stereo;     // status kTooFewPoints when not run
  int mono_removed = 0;    // tracks removed as mono outliers
  int stereo_removed = 0;  // tracks removed as stereo outliers
  int aged_out = 0;        // tracks ended by max_track_age
  int detected = 0;        // new features
  DetectStatus detect_status = DetectStatus::kOk;
  bool predetected = false;  // FD's candidate list was started before FT (interval keyframe)
  Eigen::Matrix3d R_ckf_c =
      Eigen::Matrix3d::Identity();  // left camera rotation since the last keyframe
};

// A vision front end as the VIO pipeline drives it: golden's
// VisionFrontEnd, or another implementation of the same control (the chip's,
// testbench/chip) that reports the same FrameOutput.
class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  virtual const FrameOutput& process(std::int64_t timestamp_ns, const cv::Mat& left,
                                     const cv::Mat& right,
                                     const Eigen::Matrix3d& R_bprev_bcurr) = 0;
  // The stereo rectification (stereo mode), null in mono mode.
  virtual const StereoRectifier* rectifier() const = 0;
  virtual std::size_t keyframes() const = 0;
  virtual std::vector<StageStats> stage_stats() const = 0;
};

// Makes the front end of a pipeline from its parameters and cameras.
using FrontEndFactory = std::function<std::unique_ptr<FrontEnd>(
    const VfeParams& params, const PinholeRadtan& left, const PinholeRadtan& right)>;

class VisionFrontEnd final : public FrontEnd {
 public:
  // `right` is used in stereo mode only. `stages` chooses the implementation
  // of each kernel (null or members left null: golden).
  VisionFrontEnd(const VfeParams& params, const PinholeRadtan& left, const PinholeRadtan& right,
                 const StageFactory& stages = {});

  // Processes one frame (8-bit grey). `right` may be empty on non-keyframes
  // and in mono mode; in stereo mode a keyframe without it gets no 3D points.
  // A frame of the wrong size or type, or a time stamp that does not
  // increase, is a std::invalid_argument saying which and why.
  const FrameOutput& process(std::int64_t timestamp_ns, const cv::Mat& left, const cv::Mat& right,
                             const Eigen::Matrix3d& R_bprev_bcurr) override;

  const VfeParams& params() const { return params_; }
  const StereoRectifier* rectifier() const override { return rectifier_.get(); }
  std::size_t keyframes() const override { return keyframes_; }
  // Implementation, calls and RTL cycles of every stage (ft, fd, gv; ur, sm in stereo mode).
  std::vector<StageStats> stage_stats() const override;

 private:
  struct Track {
    std::uint64_t id;
    cv::Point2f px;
    int age;
    Eigen::Vector3d f_kf;  // unit bearing at the last keyframe
    bool has_p_kf;
    Eigen::Vector3d p_kf;  // stereo point at the last keyframe
    StereoPoint stereo;    // this keyframe's match
  };

  void track(const Eigen::Matrix3d& R_curr_prev);
  void keyframe(const cv::Mat& left, const cv::Mat& right);
  void remove_flagged(const std::vector<std::size_t>& index,
                      const std::vector<std::uint8_t>& inlier, int& removed);
  void triangulate(std::size_t first, const cv::Mat& right);

  VfeParams params_;
  PinholeRadtan left_, right_;
  Eigen::Matrix3d R_b_c_;
  std::unique_ptr<StereoRectifier> rectifier_;
  VfeStages stages_;

  bool first_ = true;
  std::int64_t last_kf_ns_ = 0;
  std::int64_t last_ns_ = 0;
  std::size_t keyframes_ = 0;
  std::uint64_t next_id_ = 0;
  Eigen::Matrix3d R_ckf_c_ = Eigen::Matrix3d::Identity();

  std::vector<Track> tracks_;
  FrameOutput out_;
  // Scratch reused every frame.
  std::vector<cv::Point2f> prev_pts_, next_pts_;
  std::vector<TrackInfo> info_;
  std::vector<Eigen::Vector2d> rect_px_;
  std::vector<StereoPoint> matches_;
  cv::Mat left_rect_, right_rect_;
};

}  // namespace navion::golden::vfe
