#include "navion/synth/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "navion/synth/random.h"

namespace navion::synth {
namespace {

// Septic smoothstep from 0 (t <= t0) to 1 (t >= t1): value and three derivatives, C3.
std::array<double, 4> ramp(double t, double t0, double t1) {
  if (t <= t0) return {0, 0, 0, 0};
  if (t >= t1) return {1, 0, 0, 0};
  const double T = t1 - t0, x = (t - t0) / T;
  const double x2 = x * x, x3 = x2 * x, x4 = x3 * x, x5 = x4 * x, x6 = x5 * x, x7 = x6 * x;
  return {35 * x4 - 84 * x5 + 70 * x6 - 20 * x7, (140 * x3 - 420 * x4 + 420 * x5 - 140 * x6) / T,
          (420 * x2 - 1680 * x3 + 2100 * x4 - 840 * x5) / (T * T),
          (840 * x - 5040 * x2 + 8400 * x3 - 4200 * x4) / (T * T * T)};
}

// Derivatives of a product s * f up to the third (Leibniz).
std::array<double, 4> product(const std::array<double, 4>& s, const std::array<double, 4>& f) {
  return {s[0] * f[0], s[1] * f[0] + s[0] * f[1], s[2] * f[0] + 2 * s[1] * f[1] + s[0] * f[2],
          s[3] * f[0] + 3 * s[2] * f[1] + 3 * s[1] * f[2] + s[0] * f[3]};
}

}  // namespace

std::array<double, 4> Trajectory::Sines::eval(double tau) const {
  std::array<double, 4> r{0, 0, 0, 0};
  for (int k = 0; k < kTerms; ++k) {
    const double w = omega[k], s = std::sin(w * tau), c = std::cos(w * tau);
    r[0] += amp[k] * s;
    r[1] += amp[k] * w * c;
    r[2] -= amp[k] * w * w * s;
    r[3] -= amp[k] * w * w * w * c;
  }
  return r;
}

Eigen::Matrix3d Trajectory::R_drone_imu() {
  Eigen::Matrix3d R;
  // Columns: IMU x = drone up, IMU y = drone right, IMU z = drone forward.
  R << 0, 0, 1,  //
      0, -1, 0,  //
      1, 0, 0;
  return R;
}

Trajectory::Trajectory(std::uint64_t seed, const Preset& p, double rest_s)
    : shift_(rest_s - kRestEnd) {
  if (!(rest_s >= 0 && rest_s <= 3600))
    throw std::invalid_argument("rest time must be in [0, 3600] s");
  Rng rng(hash_combine(seed, 0x7A1EC7));
  start_ = Eigen::Vector3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0.12);
  yaw0_ = rng.uniform(-M_PI, M_PI);
  hover_z_ = rng.uniform(1.2, 1.5);
  auto make = [&](double amplitude) {
    Sines s;
    double wsum = 0;
    std::array<double, kTerms> w{};
    for (int k = 0; k < kTerms; ++k) wsum += (w[k] = rng.uniform(0.25, 1.0));
    for (int k = 0; k < kTerms; ++k) {
      s.amp[k] = amplitude * w[k] / wsum * (rng.uniform() < 0.5 ? -1.0 : 1.0);
      s.omega[k] = 2 * M_PI * rng.uniform(0.04, 0.12) * p.frequency_scale;
    }
    return s;
  };
  axis_[0] = make(p.xy_amplitude_m);
  axis_[1] = make(0.75 * p.xy_amplitude_m);
  axis_[2] = make(p.z_amplitude_m);
  yaw_ = make(p.yaw_amplitude_rad);
}

BodyState Trajectory::at(double t) const {
  // Before kRestEnd the schedule is at rest, so clamping keeps the body still.
  BodyState s = at_schedule(std::max(0.0, t - shift_));
  s.t = t;
  return s;
}

BodyState Trajectory::at_schedule(double t) const {
  const std::array<double, 4> fly = ramp(t, kFlightStart, kFlightRampEnd);
  const std::array<double, 4> lift = ramp(t, kRestEnd, kTakeoffEnd);
  const double tau = t - kFlightStart;
  std::array<double, 4> pos[3];
  for (int k = 0; k < 3; ++k) pos[k] = product(fly, axis_[k].eval(tau));
  pos[0][0] += start_.x();
  pos[1][0] += start_.y();
  for (int d = 0; d < 4; ++d) pos[2][d] += lift[d] * (hover_z_ - start_.z());
  pos[2][0] += start_.z();
  const std::array<double, 4> yaw = product(fly, yaw_.eval(tau));
  const double psi = yaw0_ + yaw[0], psi_d = yaw[1];

  BodyState s;
  s.t = t;
  s.p_w_b = Eigen::Vector3d(pos[0][0], pos[1][0], pos[2][0]);
  s.v_w_b = Eigen::Vector3d(pos[0][1], pos[1][1], pos[2][1]);
  s.a_w_b = Eigen::Vector3d(pos[0][2], pos[1][2], pos[2][2]);
  const Eigen::Vector3d jerk(pos[0][3], pos[1][3], pos[2][3]);

  // Roll and pitch follow the horizontal acceleration in the yaw frame, as a multirotor's
  // thrust does: pitch = a_forward / g, roll = -a_left / g.
  const double c = std::cos(psi), sn = std::sin(psi);
  const double af = c * s.a_w_b.x() + sn * s.a_w_b.y(), al = -sn * s.a_w_b.x() + c * s.a_w_b.y();
  const double af_d = c * jerk.x() + sn * jerk.y() + psi_d * al;
  const double al_d = -sn * jerk.x() + c * jerk.y() - psi_d * af;
  const double theta = af / kGravity, theta_d = af_d / kGravity;
  const double phi = -al / kGravity, phi_d = -al_d / kGravity;

  const Eigen::Matrix3d R_w_d = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  const Eigen::Vector3d omega_d(phi_d - psi_d * std::sin(theta),
                                theta_d * std::cos(phi) + psi_d * std::sin(phi) * std::cos(theta),
                                -theta_d * std::sin(phi) + psi_d * std::cos(phi) * std::cos(theta));
  s.R_w_b = R_w_d * R_drone_imu();
  s.omega_b = R_drone_imu().transpose() * omega_d;
  return s;
}

}  // namespace navion::synth
