// A simulated world for the back-end tests: an analytic body trajectory with
// exact IMU samples, random landmarks around it, and keyframe measurements
// projected through the true poses (rectified stereo or mono) with Gaussian
// pixel noise. Track ids change every few keyframes, so that no track is
// older than the feature age, as the front end reports them.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "navion/golden/be/smoother.h"
#include "navion/golden/ife/preintegration.h"
#include "navion/golden/ife/so3.h"

namespace navion::golden::be::test {

namespace so3 = navion::golden::so3;

struct SimTrajectory {
  double gravity = 9.81;
  // phi_k(t) = A_k sin(W_k t + P_k) (rotation vector), p_k(t) = B_k sin(V_k t + Q_k).
  Vec3 A{0.15, 0.12, 0.7}, W{0.9, 0.7, 0.45}, P{0.0, 0.4, 0.2};
  Vec3 B{1.5, 1.0, 0.3}, V{0.5, 0.4, 0.7}, Q{0.3, 1.2, 0.0};

  Vec3 g() const { return Vec3(0, 0, -gravity); }
  static Vec3 sines(const Vec3& a, const Vec3& w, const Vec3& ph, double t, int derivative) {
    Vec3 out;
    for (int k = 0; k < 3; ++k) {
      const double x = w[k] * t + ph[k];
      const double wk = std::pow(w[k], derivative);
      switch (derivative % 4) {
        case 0:
          out[k] = a[k] * wk * std::sin(x);
          break;
        case 1:
          out[k] = a[k] * wk * std::cos(x);
          break;
        case 2:
          out[k] = -a[k] * wk * std::sin(x);
          break;
        default:
          out[k] = -a[k] * wk * std::cos(x);
          break;
      }
    }
    return out;
  }
  Vec3 phi(double t) const { return sines(A, W, P, t, 0); }
  Mat3 R(double t) const { return so3::Exp(phi(t)); }
  Vec3 p(double t) const { return sines(B, V, Q, t, 0); }
  Vec3 v(double t) const { return sines(B, V, Q, t, 1); }
  Vec3 a(double t) const { return sines(B, V, Q, t, 2); }
  Vec3 gyro(double t) const { return so3::right_jacobian(phi(t)) * sines(A, W, P, t, 1); }
  Vec3 accel(double t) const { return R(t).transpose() * (a(t) - g()); }

  KeyframeState state(double t, const Vec3& bg = Vec3::Zero(),
                      const Vec3& ba = Vec3::Zero()) const {
    KeyframeState s;
    s.t_ns = std::llround(t * 1e9);
    s.R_w_b = R(t);
    s.p_w_b = p(t);
    s.v_w_b = v(t);
    s.bg = bg;
    s.ba = ba;
    return s;
  }
};

struct SimOptions {
  bool stereo = true;
  double pixel_noise = 0.5;  // pixels
  double gyro_noise = 0.0;   // per-sample sigma, rad/s
  double accel_noise = 0.0;  // per-sample sigma, m/s^2
  Vec3 bg = Vec3::Zero();    // constant biases added to the IMU
  Vec3 ba = Vec3::Zero();
  int landmarks = 1500;
  int max_features = 120;    // per keyframe
  int track_length = 8;      // keyframes per track id
  double kf_interval = 0.2;  // s
  double imu_rate = 200.0;   // Hz
  std::uint32_t seed = 7;
};

class SimWorld {
 public:
  explicit SimWorld(const SimOptions& o) : o_(o), rng_(o.seed) {
    // Camera looking along body x, its y down along -body z (a forward camera).
    Mat3 R_b_c;
    R_b_c.col(0) = Vec3(0, -1, 0);
    R_b_c.col(1) = Vec3(0, 0, -1);
    R_b_c.col(2) = Vec3(1, 0, 0);
    cam_.R_c_b = R_b_c.transpose();
    cam_.t_c_b = -cam_.R_c_b * Vec3(0.05, 0.02, 0.01);
    cam_.f = 435.0;
    if (o.stereo) {
      cam_.cx = 367.0;
      cam_.cy = 252.0;
      cam_.cx_right = 367.0;
      cam_.baseline = 0.11;
    }
    std::uniform_real_distribution<double> u(-1, 1), r(4.0, 9.0);
    for (int k = 0; k < o.landmarks; ++k) {
      Vec3 d(u(rng_), u(rng_), 0.5 * u(rng_));
      points_.push_back(d.normalized() * r(rng_) + Vec3(0, 0, 0.5));
    }
  }

  const VisionCamera& camera() const { return cam_; }
  const SimTrajectory& trajectory() const { return traj_; }
  double time(int kf) const { return 1.0 + kf * o_.kf_interval; }
  KeyframeState truth(int kf) const { return traj_.state(time(kf), o_.bg, o_.ba); }

  // Preintegration from keyframe kf - 1 to kf, IMU sampled at mid-interval.
  ife::Preintegration preintegrate(int kf, const ife::ImuParams& params,
                                   const Vec3& bg_lin = Vec3::Zero(),
                                   const Vec3& ba_lin = Vec3::Zero()) {
    ife::Preintegration pim(params, bg_lin, ba_lin);
    const double t0 = time(kf - 1);
    const int n = static_cast<int>(std::lround(o_.kf_interval * o_.imu_rate));
    const double dt = 1.0 / o_.imu_rate;
    std::normal_distribution<double> ng(0.0, o_.gyro_noise > 0 ? o_.gyro_noise : 1.0),
        na(0.0, o_.accel_noise > 0 ? o_.accel_noise : 1.0);
    for (int k = 0; k < n; ++k) {
      const double t = t0 + (k + 0.5) * dt;
      Vec3 w = traj_.gyro(t) + o_.bg, a = traj_.accel(t) + o_.ba;
      if (o_.gyro_noise > 0) w += Vec3(ng(rng_), ng(rng_), ng(rng_));
      if (o_.accel_noise > 0) a += Vec3(na(rng_), na(rng_), na(rng_));
      pim.integrate(w, a, dt);
    }
    return pim;
  }

  // The features of keyframe kf: visible landmarks with noisy measurements.
  std::vector<FeatureObservation> features(int kf) {
    const KeyframeState x = truth(kf);
    std::normal_distribution<double> noise(0.0, o_.pixel_noise);
    std::vector<FeatureObservation> out;
    const SmartVisionFactor proj(cam_, BeParams{});
    for (std::size_t j = 0; j < points_.size() && static_cast<int>(out.size()) < o_.max_features;
         ++j) {
      const Vec3 c = proj.to_camera(x, points_[j]);
      if (c.z() < 0.5) continue;
      const double ul = cam_.f * c.x() / c.z() + cam_.cx, v = cam_.f * c.y() / c.z() + cam_.cy;
      const double ur = cam_.f * (c.x() - cam_.baseline) / c.z() + cam_.cx_right;
      const double half_w = o_.stereo ? 0 : 376, half_h = o_.stereo ? 0 : 240;
      if (ul + half_w < 0 || ul + half_w >= 752 || v + half_h < 0 || v + half_h >= 480) continue;
      if (o_.stereo && (ur < 0 || ur >= 752)) continue;
      FeatureObservation f;
      // A new id every track_length keyframes, phase shifted per landmark.
      const int segment =
          (kf + static_cast<int>(j % static_cast<std::size_t>(o_.track_length))) / o_.track_length;
      f.id = static_cast<std::uint64_t>(j) * 100000u + static_cast<std::uint64_t>(segment);
      f.z = Vec3(ul + noise(rng_), v + noise(rng_), o_.stereo ? ur + noise(rng_) : 0.0);
      f.has_right = o_.stereo;
      out.push_back(f);
    }
    return out;
  }

  const std::vector<Vec3>& points() const { return points_; }

 private:
  SimOptions o_;
  std::mt19937 rng_;
  SimTrajectory traj_;
  VisionCamera cam_;
  std::vector<Vec3> points_;
};

}  // namespace navion::golden::be::test
