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
