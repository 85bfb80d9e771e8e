// Presets mirroring EuRoC's easy / medium / difficult sequences.
#pragma once

#include <string>
#include <vector>

namespace navion::synth {

struct Preset {
  std::string name;
  // Motion
  double frequency_scale = 1.0;    // scales every trajectory frequency (speed, rotation rate)
  double xy_amplitude_m = 1.4;     // horizontal excursion from the hover point
  double z_amplitude_m = 0.35;     // vertical excursion
  double yaw_amplitude_rad = 1.0;  // yaw swing
  // Scene and images
  double texture_detail = 1.0;     // 1 = fine structure everywhere, lower = plain patches
  int objects = 8;                 // boxes and pillars at several depths
  double light_change = 0.0;       // relative amplitude of the slow global illumination change
  double flicker = 0.0;            // relative amplitude of fast (4.3 Hz) illumination flicker
  double exposure_s = 0.002;       // exposure time (motion blur)
  double noise_sigma = 1.0;        // read noise [grey levels]
  double shot_noise = 0.01;        // shot noise variance per grey level
  double vignetting = 0.15;        // brightness loss at the image corners
  double stereo_gain_ratio = 1.0;  // right / left camera gain
  // What real cameras and IMUs add (each 0 = off)
  double fixed_pattern_gain = 0.0;    // per-pixel gain non-uniformity (PRNU), relative std
  double fixed_pattern_offset = 0.0;  // per-pixel offset non-uniformity (DSNU) [grey levels]
  double exposure_step = 0.0;         // auto-exposure: std of the log gain level it settles on
  double exposure_interval_s = 4.0;   // mean time between auto-exposure steps
  double exposure_drift = 0.0;        // std of the slow log gain drift between steps
  double distortion_scale = 1.0;      // lens distortion relative to EuRoC's cam0/cam1
  double illumination = 1.0;          // scene light relative to easy's (< 1: a dim room)
  int low_texture_surfaces = 0;       // room faces or objects painted almost plain
  int repeated_texture_surfaces = 0;  // room faces or objects with a periodic brick pattern
  double gyro_bias_sigma = 0.0;       // turn-on gyroscope bias, std per axis [rad/s]
  double accel_bias_sigma = 0.0;      // turn-on accelerometer bias, std per axis [m/s^2]
  bool imu_noise = true;              // white noise of the sensor.yaml noise densities
  bool imu_bias_walk = true;          // bias random walk of the sensor.yaml
};

Preset preset_by_name(const std::string& name);  // throws std::invalid_argument
std::vector<std::string> preset_names();

}  // namespace navion::synth
