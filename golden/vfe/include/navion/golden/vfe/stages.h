// The VFE's kernels as exchangeable stages. VisionFrontEnd keeps the logic
// (keyframe selection, track management, the order of the kernels) and calls
// one implementation per stage through these interfaces:
//   ft  pyramid of every new frame and pyramidal LK from the previous one
//   fd  candidate list of a keyframe (pre-detection) and selection from it
//   ur  rectification of the keyframe's pair into 8-bit frames
//   sm  stereo matching of features given at rectified left positions
//   gv  mono 2-point and stereo 1-point RANSAC
// The golden implementations (golden_stages) are the floating-point modules
// of this library; testbench/stages adds the C-simulation and RTL ones
// (the fixed-point kernels of hls/, through adapters).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "navion/golden/common/camera.h"
#include "navion/golden/vfe/lk_tracker.h"
#include "navion/golden/vfe/params.h"
#include "navion/golden/vfe/ransac.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vfe/shi_tomasi.h"
#include "navion/golden/vfe/stereo_match.h"

namespace navion::golden::vfe {

// What every stage reports: its implementation, calls and, for RTL stages,
// the clock cycles of the Verilated model (0 otherwise).
struct StageStats {
  std::string stage;           // ft, fd, ur, sm, gv
  std::string implementation;  // golden, csim, rtl
  std::uint64_t calls =
      0;  // frames (ft), keyframes (fd, ur), batches (sm), RANSAC runs (gv), frames (fc)
  std::uint64_t cycles = 0;      // RTL clock cycles over the run
  std::uint64_t max_cycles = 0;  // largest cycle count of one frame's calls
};

class Stage {
 public:
  virtual ~Stage() = default;
  StageStats stats() const { return stats_; }
  // Starts a new frame's cycle count (max_cycles is per frame).
  void begin_frame() { frame_cycles_ = 0; }
  void end_frame() { stats_.max_cycles = std::max(stats_.max_cycles, frame_cycles_); }
  // The time stamp of the frame being processed, given before any call of
  // that frame: the kernels do not need it; stages computed from the
  // sequence's ground truth (testbench/oracle) do.
  virtual void set_frame_time(std::int64_t /*timestamp_ns*/) {}

 protected:
  Stage(const char* stage, const char* implementation) {
    stats_.stage = stage;
    stats_.implementation = implementation;
  }
  void add_cycles(std::uint64_t c) {
    stats_.cycles += c;
    frame_cycles_ += c;
  }
  StageStats stats_;

 private:
  std::uint64_t frame_cycles_ = 0;
};

class TrackStage : public Stage {
 public:
  using Stage::Stage;
  // Builds the pyramid of a new frame; the previous frame's stays for track().
  virtual void new_frame(const cv::Mat& left8) = 0;
  // Tracks features of the previous frame into the new one; `next` holds the
  // predicted positions on entry and the tracked ones on return.
  virtual void track(std::span<const cv::Point2f> prev, std::span<cv::Point2f> next,
                     std::span<TrackInfo> info) = 0;
};

class DetectStage : public Stage {
 public:
  using Stage::Stage;
  // The candidate list of a frame (independent of the tracks: it can run
  // while FT and GV run, the paper's pre-detection).
  virtual DetectStatus detect(const cv::Mat& left8) = 0;
  // Up to `needed` features from the last candidate list, at least
  // min_distance from `existing` and from each other.
  virtual std::vector<cv::Point2f> select(const cv::Mat& left8,
                                          std::span<const cv::Point2f> existing, int needed) = 0;
};

class RectifyStage : public Stage {
 public:
  using Stage::Stage;
  // Rectified 8-bit frames; `right8` may be empty (then `right_rect` is left empty).
  virtual void rectify(const cv::Mat& left8, const cv::Mat& right8, cv::Mat& left_rect,
                       cv::Mat& right_rect) = 0;
};

class MatchStage : public Stage {
 public:
  using Stage::Stage;
  // The keyframe's rectified pair, written once into the stage's frame
  // buffers (right empty: every point kNoRightImage). The frames must stay
  // alive and unchanged until the next set_pair.
  virtual void set_pair(const cv::Mat& left_rect, const cv::Mat& right_rect) = 0;
  // Matches features given at rectified left positions on the pair.
  virtual void match(std::span<const Eigen::Vector2d> left_px, std::span<StereoPoint> out) = 0;
};

class VerifyStage : public Stage {
 public:
  using Stage::Stage;
  virtual RansacResult mono(std::span<const Eigen::Vector3d> f_prev,
                            std::span<const Eigen::Vector3d> f_curr,
                            const Eigen::Matrix3d& R_curr_prev) = 0;
  virtual RansacResult stereo(std::span<const Eigen::Vector3d> p_prev,
                              std::span<const Eigen::Vector3d> p_curr,
                              const Eigen::Matrix3d& R_curr_prev) = 0;
};

// What a stage implementation is built from.
struct StageContext {
  const VfeParams& params;
  const PinholeRadtan& left;
  const PinholeRadtan& right;
  const StereoRectifier* rectifier;  // null in mono mode
};

struct VfeStages {
  std::unique_ptr<TrackStage> ft;
  std::unique_ptr<DetectStage> fd;
  std::unique_ptr<RectifyStage> ur;
  std::unique_ptr<MatchStage> sm;
  std::unique_ptr<VerifyStage> gv;
  std::vector<std::shared_ptr<Stage>> extra;  // stages the others use (fc), reported with them
};

// Builds the stages a VisionFrontEnd uses; members left null are golden.
using StageFactory = std::function<VfeStages(const StageContext&)>;

std::unique_ptr<TrackStage> golden_ft(const StageContext& c);
std::unique_ptr<DetectStage> golden_fd(const StageContext& c);
std::unique_ptr<RectifyStage> golden_ur(const StageContext& c);
std::unique_ptr<MatchStage> golden_sm(const StageContext& c);
std::unique_ptr<VerifyStage> golden_gv(const StageContext& c);

}  // namespace navion::golden::vfe
