// The synthetic stereo-inertial sequence generator behind `navion synth`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <opencv2/core.hpp>

#include "navion/common/pose.h"
#include "navion/dataset/types.h"
#include "navion/synth/exposure.h"
#include "navion/synth/fixed_pattern.h"
#include "navion/synth/imu_model.h"
#include "navion/synth/preset.h"
#include "navion/synth/renderer.h"
#include "navion/synth/scene.h"
#include "navion/synth/spline_trajectory.h"
#include "navion/synth/trajectory.h"

namespace navion::synth {

// Bumped whenever the same options give other data (cached sequences are keyed by it).
inline constexpr int kGeneratorVersion = 3;

struct GeneratorOptions {
  std::string preset = "easy";
  double duration_s = 30.0;
  std::uint64_t seed = 1;
  std::int64_t start_ns = 1403636579763555584;  // first stamp (EuRoC MH_01's first image)
  int png_compression = 1;                      // zlib level of the written PNGs
  // The preset's flight only: time at rest on the ground before the take-off [s]
  // (Trajectory::kRestEnd when negative), and the IMU's vibration
  // (ImuSynthOptions::vibration_accel, vibration_gyro; RMS per axis, 0 = off).
  double rest_s = -1;
  double vibration_accel = 0.0;  // m/s^2
  double vibration_gyro = 0.0;   // rad/s
  // Poses to fly instead of the preset's flight (SplineTrajectory): the sequence then
  // starts at the spline's start_ns() (the first stamp + its margin) and lasts
  // min(duration_s, its duration()); the room is fitted around the path
  // (SceneBounds::around).
  navion::Trajectory path;
  std::string path_source;  // the poses' file, for messages
  SplineOptions spline;
  // IMU noise densities and random walks (a sensor.yaml's) instead of the EuRoC ones;
  // the rate and T_BS stay those of the EuRoC calibration.
  std::optional<ImuCalibration> imu_densities;
  // Asked before every frame: true stops write() there (stats.stopped): the
  // folder then holds the frames written so far, a partial sequence that the
  // caller must not mark complete.
  std::function<bool()> stop;
};

struct GeneratorStats {
  std::size_t frames = 0, imu_samples = 0, ground_truth = 0;
  double render_s = 0, write_s = 0;          // wall time spent rendering and encoding/writing
  double render_cpu_s = 0, write_cpu_s = 0;  // processor time of the same
  bool stopped = false;                      // options.stop ended write() early
};

class Generator {
 public:
  explicit Generator(const GeneratorOptions& options);

  // Stereo images at time t [s from the start]; deterministic for (seed, frame_index).
  std::pair<cv::Mat, cv::Mat> render_stereo(double t, std::uint64_t frame_index);
  // Camera cam (0 left, 1 right) pose in world at time t.
  Eigen::Isometry3d T_w_c(int cam, double t) const;

  // Writes <out>/mav0/... in EuRoC ASL format.
  GeneratorStats write(const std::filesystem::path& out);

  const GeneratorOptions& options() const { return options_; }
  const Preset& preset() const { return preset_; }
  const Calibration& calibration() const { return calibration_; }
  const Scene& scene() const { return *scene_; }
  // The motion flown: the preset's Trajectory or a SplineTrajectory through `path`.
  const Motion& trajectory() const { return *motion_; }
  const ExposureModel& exposure() const { return exposure_; }
  const FixedPattern& fixed_pattern(int cam) const {
    return patterns_[static_cast<std::size_t>(cam)];
  }
  double duration() const { return duration_; }
  std::int64_t start_ns() const { return start_ns_; }
  // Turn-on biases of the IMU (the preset's gyro_bias_sigma, accel_bias_sigma).
  const ImuSynthOptions& imu_options() const { return imu_options_; }
  Renderer& renderer(int cam) { return *renderers_[static_cast<std::size_t>(cam)]; }
  RenderSettings settings(int cam, double t, std::uint64_t frame_index) const;
  std::size_t frame_count() const;

 private:
  GeneratorOptions options_;
  Preset preset_;
  Calibration calibration_;
  std::unique_ptr<Motion> motion_;
  double duration_ = 0;
  std::int64_t start_ns_ = 0;
  std::unique_ptr<Scene> scene_;
  ExposureModel exposure_;
  std::array<FixedPattern, 2> patterns_;
  ImuSynthOptions imu_options_;
  std::array<std::unique_ptr<Renderer>, 2> renderers_;
};

}  // namespace navion::synth
