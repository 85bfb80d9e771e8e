#include "navion/synth/preset.h"

#include <stdexcept>

namespace navion::synth {

Preset preset_by_name(const std::string& name) {
  Preset p;
  p.name = name;
  if (name == "easy") {
    // Slow flight (0.4 m/s mean, 0.7 rad/s peak), rich texture, constant light, sharp images.
    p.frequency_scale = 1.3;
    p.xy_amplitude_m = 1.3;
    p.z_amplitude_m = 0.3;
    p.yaw_amplitude_rad = 0.8;
    p.texture_detail = 1.0;
    p.objects = 10;
    p.light_change = 0.0;
    p.flicker = 0.0;
    p.exposure_s = 0.002;
    p.noise_sigma = 1.0;
    p.shot_noise = 0.01;
    p.vignetting = 0.15;
    p.stereo_gain_ratio = 1.0;
  } else if (name == "medium") {
    // 0.75 m/s mean, 1.3 rad/s peak, some plain patches, slow light change, visible blur,
    // and the sensor effects of a real camera and IMU at moderate strength.
    p.frequency_scale = 2.0;
    p.xy_amplitude_m = 1.5;
    p.z_amplitude_m = 0.4;
    p.yaw_amplitude_rad = 1.2;
    p.texture_detail = 0.7;
    p.objects = 8;
    p.light_change = 0.15;
    p.flicker = 0.0;
    p.exposure_s = 0.006;
    p.noise_sigma = 2.0;
    p.shot_noise = 0.03;
    p.vignetting = 0.25;
    p.stereo_gain_ratio = 0.97;
    p.fixed_pattern_gain = 0.01;
    p.fixed_pattern_offset = 1.0;
    p.exposure_step = 0.12;
    p.exposure_interval_s = 4.0;
    p.exposure_drift = 0.05;
    p.illumination = 0.55;
    p.low_texture_surfaces = 2;
    p.repeated_texture_surfaces = 1;
    p.gyro_bias_sigma = 0.003;
    p.accel_bias_sigma = 0.03;
  } else if (name == "difficult") {
    // Aggressive flight (1.1 m/s mean, 2.4 m/s and 2.4 rad/s peak), sparse texture,
    // strong light change and flicker, long exposure, noisy images, strong sensor effects.
    p.frequency_scale = 2.8;
    p.xy_amplitude_m = 1.6;
    p.z_amplitude_m = 0.5;
    p.yaw_amplitude_rad = 1.6;
    p.texture_detail = 0.5;
    p.objects = 6;
    p.light_change = 0.35;
    p.flicker = 0.05;
    p.exposure_s = 0.008;
    p.noise_sigma = 3.0;
    p.shot_noise = 0.06;
    p.vignetting = 0.35;
    p.stereo_gain_ratio = 0.93;
    p.fixed_pattern_gain = 0.02;
    p.fixed_pattern_offset = 2.0;
    p.exposure_step = 0.2;
    p.exposure_interval_s = 2.5;
    p.exposure_drift = 0.1;
    p.illumination = 0.55;
    p.low_texture_surfaces = 3;
    p.repeated_texture_surfaces = 2;
    p.gyro_bias_sigma = 0.005;
    p.accel_bias_sigma = 0.05;
  } else {
    throw std::invalid_argument("unknown preset '" + name + "' (choose easy, medium or difficult)");
  }
  return p;
}

std::vector<std::string> preset_names() { return {"easy", "medium", "difficult"}; }

}  // namespace navion::synth
