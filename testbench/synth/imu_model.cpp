#include "navion/synth/imu_model.h"

#include <cmath>
#include <stdexcept>

#include "navion/synth/random.h"

namespace navion::synth {

ImuSynthOptions imu_options(std::uint64_t seed, const Preset& preset) {
  ImuSynthOptions o;
  o.white_noise = preset.imu_noise;
  o.bias_walk = preset.imu_bias_walk;
  Rng rng(hash_combine(seed, 0xB1A5));
  for (int k = 0; k < 3; ++k) {
    o.initial_gyro_bias[k] = preset.gyro_bias_sigma * rng.normal();
    o.initial_accel_bias[k] = preset.accel_bias_sigma * rng.normal();
  }
  return o;
}

InertialStreams synthesize_inertial(const Motion& traj, const ImuCalibration& imu,
                                    std::int64_t start_ns, double duration_s, std::uint64_t seed,
                                    const ImuSynthOptions& options) {
  if (!(options.vibration_accel >= 0 && options.vibration_gyro >= 0))
    throw std::invalid_argument("synthesize_inertial: vibration RMS must be >= 0");
  if (!imu.T_B_S.isIdentity(1e-12)) {
    throw std::invalid_argument(
        "synthesize_inertial: the IMU must define the body frame (T_BS = identity)");
  }
  const double dt = 1.0 / imu.rate_hz;
  const std::int64_t dt_ns = std::llround(1e9 * dt);
  const double sg = imu.gyroscope_noise_density / std::sqrt(dt);
  const double sa = imu.accelerometer_noise_density / std::sqrt(dt);
  const double wg = imu.gyroscope_random_walk * std::sqrt(dt);
  const double wa = imu.accelerometer_random_walk * std::sqrt(dt);
  Rng rng(hash_combine(seed, 0x1A10));
  auto gauss3 = [&] { return Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()); };

  // Vibration tones: [sensor][axis][tone] frequency (rad/s) and phase.
  struct Tone {
    double omega = 0, phase = 0;
  };
  Tone tones[2][3][kVibrationTones];
  Rng vib(hash_combine(seed, 0x51B7));
  for (auto& sensor : tones)
    for (auto& axis : sensor)
      for (Tone& tone : axis) tone = {2 * M_PI * vib.uniform(25.0, 90.0), vib.uniform(0, 2 * M_PI)};
  // Each tone of amplitude A adds A^2 / 2 to the variance.
  const double tone_amp = std::sqrt(2.0 / kVibrationTones);
  const auto vibration = [&](int sensor, double t, double rms) {
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    if (rms == 0) return v;
    for (int a = 0; a < 3; ++a)
      for (const Tone& tone : tones[sensor][a])
        v[a] += rms * tone_amp * std::sin(tone.omega * t + tone.phase);
    return v;
  };

  InertialStreams out;
  Eigen::Vector3d bg = options.initial_gyro_bias, ba = options.initial_accel_bias;
  const std::int64_t n = static_cast<std::int64_t>(std::floor(duration_s * imu.rate_hz + 1e-9));
  out.imu.reserve(static_cast<std::size_t>(n + 1));
  out.ground_truth.reserve(static_cast<std::size_t>(n + 1));
  for (std::int64_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k * dt_ns) * 1e-9;
    const BodyState s = traj.at(t);
    ImuSample m;
    m.t_ns = start_ns + k * dt_ns;
    m.gyro = s.omega_b + bg;
    m.accel = s.specific_force_b() + ba;
    m.gyro += vibration(0, t, options.vibration_gyro);
    m.accel += vibration(1, t, options.vibration_accel);
    if (options.white_noise) {
      m.gyro += sg * gauss3();
      m.accel += sa * gauss3();
    }
    dataset::GroundTruthState g;
    g.timestamp_ns = m.t_ns;
    g.p_w_b = s.p_w_b;
    g.q_w_b = Eigen::Quaterniond(s.R_w_b).normalized();
    if (g.q_w_b.w() < 0) g.q_w_b.coeffs() *= -1.0;
    g.v_w_b = s.v_w_b;
    g.gyro_bias = bg;
    g.accel_bias = ba;
    out.imu.push_back(m);
    out.ground_truth.push_back(g);
    if (options.bias_walk) {
      bg += wg * gauss3();
      ba += wa * gauss3();
    }
  }
  return out;
}

}  // namespace navion::synth
