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
};

Preset preset_by_name(const std::string& name);  // throws std::invalid_argument
std::vector<std::string> preset_names();

}  // namespace navion::synth
