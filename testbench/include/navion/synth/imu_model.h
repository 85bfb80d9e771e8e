// IMU and ground truth from a Motion: analytic angular rate and specific force plus
// the EuRoC noise model discretised at the sample rate (white noise sigma_c / sqrt(dt),
// bias random walk sigma_c * sqrt(dt) per step).
#pragma once

#include <cstdint>
#include <vector>

#include "navion/dataset/types.h"
#include "navion/synth/motion.h"
#include "navion/synth/preset.h"

namespace navion::synth {

struct ImuSynthOptions {
  bool white_noise = true;
  bool bias_walk = true;
  Eigen::Vector3d initial_gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d initial_accel_bias = Eigen::Vector3d::Zero();
  // Vibration of the airframe (motors, the ground): per axis a sum of
  // kVibrationTones sinusoids of 25-90 Hz with phases and frequencies from the
  // seed, of this RMS; 0 = off. Its displacement (below a micrometre) is left
  // out of the ground truth and the images.
  double vibration_accel = 0.0;  // m/s^2 RMS per axis
  double vibration_gyro = 0.0;   // rad/s RMS per axis
};

inline constexpr int kVibrationTones = 4;

struct InertialStreams {
  std::vector<ImuSample> imu;
  std::vector<dataset::GroundTruthState> ground_truth;  // same stamps as imu, biases included
};

// The switches of the preset and its turn-on biases, each axis N(0, gyro_bias_sigma^2)
// and N(0, accel_bias_sigma^2), drawn from the seed.
ImuSynthOptions imu_options(std::uint64_t seed, const Preset& preset);

// Samples at start_ns + k / rate_hz for t in [0, duration_s].
InertialStreams synthesize_inertial(const Motion& traj, const ImuCalibration& imu,
                                    std::int64_t start_ns, double duration_s, std::uint64_t seed,
                                    const ImuSynthOptions& options = {});

}  // namespace navion::synth
