// Parameters of the IMU front end (preintegration between keyframes). The
// in-class defaults are the EuRoC ADIS16448 figures of the dataset's
// imu0/sensor.yaml; golden/ife/ife.yaml repeats them.
#pragma once

#include <ostream>
#include <string>

#include "navion/golden/common/yaml_params.h"

namespace navion::golden::ife {

struct ImuParams {
  double gyro_noise_density = 1.6968e-4;  // gyroscope white noise, rad/s/sqrt(Hz)
  double gyro_random_walk = 1.9393e-5;    // gyroscope bias random walk, rad/s^2/sqrt(Hz)
  double accel_noise_density = 2.0e-3;    // accelerometer white noise, m/s^2/sqrt(Hz)
  double accel_random_walk = 3.0e-3;      // accelerometer bias random walk, m/s^3/sqrt(Hz)
  double rate_hz = 200.0;                 // nominal sample rate, Hz
  double gravity = 9.81;                  // gravity magnitude, along -z of the world frame, m/s^2
  double max_gap = 0.02;         // a longer interval between samples is reported as a gap, s
  bool bias_random_walk = true;  // also propagate the 15x15 covariance with bias random walk

  template <class S, class V>
  static void fields(S& s, V&& v) {
    v("gyro_noise_density", s.gyro_noise_density, Range{1e-12, 1e3, "rad/s/sqrt(Hz)"});
    v("gyro_random_walk", s.gyro_random_walk, Range{1e-12, 1e3, "rad/s^2/sqrt(Hz)"});
    v("accel_noise_density", s.accel_noise_density, Range{1e-12, 1e3, "m/s^2/sqrt(Hz)"});
    v("accel_random_walk", s.accel_random_walk, Range{1e-12, 1e3, "m/s^3/sqrt(Hz)"});
    v("rate_hz", s.rate_hz, Range{1, 1e5, "Hz"});
    v("gravity", s.gravity, Range{0.1, 100, "m/s^2"});
    v("max_gap", s.max_gap, Range{1e-6, 3600, "s"});
    v("bias_random_walk", s.bias_random_walk);
  }
  void check(const YamlReader& r) const;
  bool operator==(const ImuParams&) const = default;
};

// Loads an IFE parameter file with one section `imu`; every field is
// optional (defaults kept). A bad field or an unknown key is a ParamError
// naming the file, the field and the line.
ImuParams load_ife_params(const std::string& path);

std::ostream& operator<<(std::ostream& os, const ImuParams& p);

}  // namespace navion::golden::ife
