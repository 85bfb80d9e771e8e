// Preintegration against the analytic trajectory: the closed-form deltas are
// first confirmed by an RK4 integration of the preintegration ODE at a 10 us
// step, then the 200 Hz preintegration is compared with them, and its error
// must shrink in proportion to the sample period (integrate() holds each
// rate over its step: first order); integrate_interval's midpoint rule
// between samples is measured against the same truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "navion/golden/ife/preintegration.h"
#include "navion/golden/ife/so3.h"
#include "trajectory.h"

namespace {

using namespace navion::golden::ife;
using navion::ImuSample;
namespace so3 = navion::golden::so3;
using test::Trajectory;

struct Errors {
  double rot, vel, pos;  // rad, m/s, m
};

Errors errors(const Deltas& a, const Deltas& b) {
  return {so3::Log(a.R.transpose() * b.R).norm(), (a.v - b.v).norm(), (a.p - b.p).norm()};
}

// RK4 of dR/dt = R hat(w(t)), dv/dt = R f(t), dp/dt = v from ti to tj.
Deltas rk4(const Trajectory& tr, double ti, double tj, double h) {
  struct S {
    Mat3 R;
    Vec3 v, p;
  };
  const auto deriv = [&](const S& s, double t) {
    return S{s.R * so3::hat(tr.gyro(t)), s.R * tr.accel(t), s.v};
  };
  const auto add = [](const S& s, const S& d, double k) {
    return S{s.R + k * d.R, s.v + k * d.v, s.p + k * d.p};
  };
  S s{Mat3::Identity(), Vec3::Zero(), Vec3::Zero()};
  const int n = static_cast<int>(std::llround((tj - ti) / h));
  for (int k = 0; k < n; ++k) {
    const double t = ti + k * h;
    const S k1 = deriv(s, t);
    const S k2 = deriv(add(s, k1, h / 2), t + h / 2);
    const S k3 = deriv(add(s, k2, h / 2), t + h / 2);
    const S k4 = deriv(add(s, k3, h), t + h);
    s.R += h / 6 * (k1.R + 2 * k2.R + 2 * k3.R + k4.R);
    s.v += h / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
    s.p += h / 6 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p);
  }
  return Deltas{s.R, s.v, s.p};
}

Deltas preintegrate(const Trajectory& tr, double ti, double T, double rate, const Vec3& bg,
                    const Vec3& ba) {
  ImuParams params;
  params.rate_hz = rate;
  Preintegration pim(params, bg, ba);
  const int n = static_cast<int>(std::llround(T * rate));
  for (const ImuSample& s : tr.samples(ti, rate, n, bg, ba))
    pim.integrate(s.gyro, s.accel, 1.0 / rate);
  EXPECT_NEAR(pim.delta_t(), T, 1e-12);
  return Deltas{pim.delta_R(), pim.delta_v(), pim.delta_p()};
}

TEST(PreintegrationTruth, ClosedFormAgreesWithRk4) {
  const Trajectory tr;
  const Errors e = errors(tr.deltas(0.3, 1.3), rk4(tr, 0.3, 1.3, 1e-5));
  std::printf("closed form vs RK4 (10 us): rot %.2e rad, vel %.2e m/s, pos %.2e m\n", e.rot, e.vel,
              e.pos);
  EXPECT_LT(e.rot, 1e-10);
  EXPECT_LT(e.vel, 1e-10);
  EXPECT_LT(e.pos, 1e-10);
}

TEST(PreintegrationTruth, MatchesTrajectoryAt200HzAndConvergesFirstOrder) {
  const Trajectory tr;
  const Vec3 bg(0.01, -0.02, 0.015), ba(0.1, -0.05, 0.2);  // known biases, given to the integrator
  const double ti = 0.3, T = 1.0;
  const Deltas truth = tr.deltas(ti, ti + T);
  Errors e[3];
  const double rates[3] = {200, 400, 800};
  for (int k = 0; k < 3; ++k) {
    e[k] = errors(truth, preintegrate(tr, ti, T, rates[k], bg, ba));
    std::printf("%4.0f Hz over %.1f s: rot %.3e rad, vel %.3e m/s, pos %.3e m\n", rates[k], T,
                e[k].rot, e[k].vel, e[k].pos);
  }
  // Measured at 200 Hz: rot 9.1e-3 rad, vel 4.0e-2 m/s, pos 1.4e-2 m over
  // 1 s, the zero-order hold's own error on a motion of up to 2.5 rad/s and
  // 5 m/s^2; limits 1.2x that. The ratios below are the real check.
  EXPECT_LT(e[0].rot, 1.1e-2);
  EXPECT_LT(e[0].vel, 4.8e-2);
  EXPECT_LT(e[0].pos, 1.7e-2);
  for (int k = 0; k < 2; ++k) {
    const double r_rot = e[k].rot / e[k + 1].rot, r_vel = e[k].vel / e[k + 1].vel,
                 r_pos = e[k].pos / e[k + 1].pos;
    EXPECT_NEAR(r_rot, 2.0, 0.15) << "rotation error ratio " << rates[k] << " / " << rates[k + 1]
                                  << " Hz";
    EXPECT_NEAR(r_vel, 2.0, 0.15) << "velocity error ratio";
    EXPECT_NEAR(r_pos, 2.0, 0.15) << "position error ratio";
  }
}

// integrate_interval (rates averaged between samples) on the same motion,
// the interval's ends between samples.
Deltas preintegrate_interval(const Trajectory& tr, double ti, double T, double rate) {
  ImuParams params;
  params.rate_hz = rate;
  Preintegration pim(params);
  const int n = static_cast<int>(std::llround(T * rate)) + 3;
  const double t0 = ti - 0.3 / rate;  // samples from 0.3 periods before ti
  const IntegrationReport r = integrate_interval(
      pim, tr.samples(t0, rate, n), std::llround(ti * 1e9), std::llround((ti + T) * 1e9));
  EXPECT_TRUE(r.ok()) << r.describe();
  EXPECT_EQ(r.end_holds, 0);
  EXPECT_NEAR(pim.delta_t(), T, 1e-12);
  return Deltas{pim.delta_R(), pim.delta_v(), pim.delta_p()};
}

TEST(PreintegrationTruth, IntervalBetweenSamplesAgainstTrajectory) {
  const Trajectory tr;
  const double ti = 0.3, T = 1.0;
  const Deltas truth = tr.deltas(ti, ti + T);
  Errors e[3], hold[3];
  const double rates[3] = {200, 400, 800};
  for (int k = 0; k < 3; ++k) {
    e[k] = errors(truth, preintegrate_interval(tr, ti, T, rates[k]));
    hold[k] = errors(truth, preintegrate(tr, ti, T, rates[k], Vec3::Zero(), Vec3::Zero()));
    std::printf(
        "%4.0f Hz over %.1f s between samples: rot %.3e rad, vel %.3e m/s, pos %.3e m "
        "(each sample held: rot %.3e, vel %.3e, pos %.3e)\n",
        rates[k], T, e[k].rot, e[k].vel, e[k].pos, hold[k].rot, hold[k].vel, hold[k].pos);
  }
  // Measured at 200 Hz: rot 5.2e-6 rad (held: 9.1e-3), vel 7.6e-3 m/s
  // (4.0e-2), pos 3.3e-3 m (1.4e-2); limits 1.25x. The rotation, a mean rate
  // per piece, converges second order; velocity and position, which still
  // rotate each piece's force by the rotation at its start, first order.
  EXPECT_LT(e[0].rot, 6.5e-6);
  EXPECT_LT(e[0].vel, 9.5e-3);
  EXPECT_LT(e[0].pos, 4.1e-3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(e[k].rot, hold[k].rot / 100) << rates[k] << " Hz";
    EXPECT_LT(e[k].vel, hold[k].vel / 4) << rates[k] << " Hz";
    EXPECT_LT(e[k].pos, hold[k].pos / 4) << rates[k] << " Hz";
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(e[k].rot / e[k + 1].rot, 4.0, 0.3)
        << "rotation error ratio " << rates[k] << " / " << rates[k + 1] << " Hz";
    EXPECT_NEAR(e[k].vel / e[k + 1].vel, 2.0, 0.15) << "velocity error ratio";
    EXPECT_NEAR(e[k].pos / e[k + 1].pos, 2.0, 0.15) << "position error ratio";
  }
}

TEST(PreintegrationTruth, PredictsTheNextKeyframeState) {
  const Trajectory tr;
  const double ti = 2.0, T = 0.2;  // one keyframe interval
  ImuParams params;
  Preintegration pim(params);
  for (const ImuSample& s : tr.samples(ti, 200, 40)) pim.integrate(s.gyro, s.accel, 1.0 / 200);
  const NavState j = pim.predict(tr.state(ti), Vec3::Zero(), Vec3::Zero());
  const NavState truth = tr.state(ti + T);
  const double rot = so3::Log(truth.R_w_b.transpose() * j.R_w_b).norm();
  const double vel = (truth.v_w - j.v_w).norm(), pos = (truth.p_w - j.p_w).norm();
  std::printf("0.2 s keyframe interval at 200 Hz: rot %.2e rad, vel %.2e m/s, pos %.2e m\n", rot,
              vel, pos);
  // Measured: rot 1.8e-3 rad, vel 2.1e-3 m/s, pos 1.8e-4 m; limits 1.25x.
  EXPECT_LT(rot, 2.2e-3);
  EXPECT_LT(vel, 2.6e-3);
  EXPECT_LT(pos, 2.3e-4);
}

}  // namespace
