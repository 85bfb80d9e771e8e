// An analytic body trajectory for the preintegration tests: orientation
// R(t) = Exp(phi(t)) and position p(t) as sums of sinusoids, so that the
// body rate w(t) = Jr(phi) phi'(t), the specific force
// f(t) = R^T (p''(t) - g) and every delta between two times are known in
// closed form.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "navion/golden/ife/preintegration.h"
#include "navion/golden/ife/so3.h"

namespace navion::golden::ife::test {

struct Trajectory {
  double gravity = 9.81;
  // phi_k(t) = A_k sin(W_k t + P_k), p_k(t) = B_k sin(V_k t + Q_k)
  Vec3 A{0.8, 0.6, 1.2}, W{2.1, 1.7, 1.3}, P{0.0, 0.4, 0.9};
  Vec3 B{2.0, 1.5, 0.8}, V{0.9, 1.1, 1.7}, Q{0.0, 1.5708, 0.3};

  Vec3 g() const { return Vec3(0, 0, -gravity); }
  Vec3 phi(double t) const {
    return Vec3(A[0] * std::sin(W[0] * t + P[0]), A[1] * std::sin(W[1] * t + P[1]),
                A[2] * std::sin(W[2] * t + P[2]));
  }
  Vec3 phi_dot(double t) const {
    return Vec3(A[0] * W[0] * std::cos(W[0] * t + P[0]), A[1] * W[1] * std::cos(W[1] * t + P[1]),
                A[2] * W[2] * std::cos(W[2] * t + P[2]));
  }
  Mat3 R(double t) const { return so3::Exp(phi(t)); }
  Vec3 p(double t) const {
    return Vec3(B[0] * std::sin(V[0] * t + Q[0]), B[1] * std::sin(V[1] * t + Q[1]),
                B[2] * std::sin(V[2] * t + Q[2]));
  }
  Vec3 v(double t) const {
    return Vec3(B[0] * V[0] * std::cos(V[0] * t + Q[0]), B[1] * V[1] * std::cos(V[1] * t + Q[1]),
                B[2] * V[2] * std::cos(V[2] * t + Q[2]));
  }
  Vec3 a(double t) const {
    return Vec3(-B[0] * V[0] * V[0] * std::sin(V[0] * t + Q[0]),
                -B[1] * V[1] * V[1] * std::sin(V[1] * t + Q[1]),
                -B[2] * V[2] * V[2] * std::sin(V[2] * t + Q[2]));
  }
  // What an ideal IMU measures.
  Vec3 gyro(double t) const { return so3::right_jacobian(phi(t)) * phi_dot(t); }
  Vec3 accel(double t) const { return R(t).transpose() * (a(t) - g()); }

  NavState state(double t) const { return NavState{R(t), v(t), p(t)}; }

  // The true deltas between ti and tj.
  Deltas deltas(double ti, double tj) const {
    const double T = tj - ti;
    const Mat3 Ri = R(ti);
    Deltas d;
    d.R = Ri.transpose() * R(tj);
    d.v = Ri.transpose() * (v(tj) - v(ti) - g() * T);
    d.p = Ri.transpose() * (p(tj) - p(ti) - v(ti) * T - 0.5 * g() * T * T);
    return d;
  }

  // IMU samples at rate_hz from t0 (seconds) for n samples, biases added.
  std::vector<ImuSample> samples(double t0, double rate_hz, int n, const Vec3& bg = Vec3::Zero(),
                                 const Vec3& ba = Vec3::Zero()) const {
    std::vector<ImuSample> out;
    for (int k = 0; k < n; ++k) {
      const double t = t0 + k / rate_hz;
      out.push_back(
          ImuSample{static_cast<std::int64_t>(std::llround(t * 1e9)), gyro(t) + bg, accel(t) + ba});
    }
    return out;
  }
};

}  // namespace navion::golden::ife::test
