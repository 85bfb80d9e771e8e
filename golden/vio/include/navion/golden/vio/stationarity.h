// Stationarity of the body at every frame, from the IMU and the images:
//  - IMU: over the rest window (vio.rest_window) ending at the frame, every
//    axis's gyro and accel standard deviation below vio.rest_gyro_std and
//    vio.rest_accel_std, the mean specific force within
//    rest.gravity_tolerance of gravity, and, once a gyro bias estimate
//    exists, the mean rate within rest.gyro_rate of it (a steady rotation
//    has no spread);
//  - images: the median displacement of the tracks since the frame one rest
//    window earlier below rest.flow_px, over at least rest.min_tracks
//    common tracks (the IMU cannot tell a constant velocity from rest; too
//    few tracks: not at rest). Over a window rather than a frame, so that
//    the trackers' jitter on noisy or flickering images stays below a
//    motion's growing displacement. A frame where fewer than half of the
//    tracks are common with the reference (the front end replaced them)
//    keeps the previous frame's verdict.
// The body is at rest when both hold.
#pragma once

#include <cstdint>
#include <deque>
#include <utility>
#include <limits>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "navion/common/imu_sample.h"
#include "navion/golden/vfe/frontend.h"
#include "navion/golden/vio/config.h"
#include "navion/golden/vio/initializer.h"

namespace navion::golden::vio {

struct RestCheck {
  bool imu = false;                                           // the IMU window is at rest
  bool images = false;                                        // the tracks are still
  double flow_px = std::numeric_limits<double>::quiet_NaN();  // median track displacement, px
  int tracks = 0;  // tracks common with the reference frame (a rest window earlier)
  bool at_rest() const { return imu && images; }
};

// The IMU criterion on a window's statistics; `gyro_bias` null before the
// estimator has one.
bool imu_at_rest(const ImuWindowStats& s, const VioParams& p, const RestParams& r, double gravity,
                 const Eigen::Vector3d* gyro_bias);

// Median over the tracks of `current` whose id is in `previous` of
// f * |x_n - x_n,previous| (undistorted normalized coordinates), NaN when
// none is common; `common` returns their number.
double median_flow_px(std::span<const vfe::Observation> previous,
                      std::span<const vfe::Observation> current, double f, int& common);

class StationarityDetector {
 public:
  // `gravity` its magnitude (m/s^2), `f` the left camera's focal length (px).
  StationarityDetector(const VioParams& params, const RestParams& rest, double gravity, double f);

  // One frame: the IMU received so far, the frame's tracks, the gyro bias
  // estimate (null before initialization). Keeps the tracks of the last
  // rest window's frames.
  RestCheck update(std::span<const ImuSample> imu, std::int64_t t_ns,
                   std::span<const vfe::Observation> features, const Eigen::Vector3d* gyro_bias);
  const RestCheck& last() const { return last_; }

 private:
  VioParams params_;
  RestParams rest_;
  double gravity_, f_;
  std::int64_t window_ns_;
  std::deque<std::pair<std::int64_t, std::vector<vfe::Observation>>> history_;  // frames' tracks
  RestCheck last_;
};

}  // namespace navion::golden::vio
