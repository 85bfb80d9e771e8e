// Trajectory derivatives and the synthesized IMU: exact integration and noise model.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "navion/common/calibration.h"
#include "navion/synth/imu_model.h"
#include "navion/synth/scene.h"
#include "navion/synth/trajectory.h"

namespace navion::synth {
namespace {

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

TEST(SynthTrajectory, AnalyticDerivativesMatchNumerical) {
  for (const std::string& name : preset_names()) {
    const Trajectory traj(11, preset_by_name(name));
    const double h = 1e-4;
    double ev = 0, ea = 0, ew = 0;
    for (double t = 0.2; t < 30; t += 0.173) {
      const BodyState s = traj.at(t), sp = traj.at(t + h), sm = traj.at(t - h);
      ev = std::max(ev, ((sp.p_w_b - sm.p_w_b) / (2 * h) - s.v_w_b).norm());
      ea = std::max(ea, ((sp.v_w_b - sm.v_w_b) / (2 * h) - s.a_w_b).norm());
      // Body angular velocity: R(t-h)^T R(t+h) = exp(2h [w]x) + O(h^3).
      ew = std::max(ew, (log_so3(sm.R_w_b.transpose() * sp.R_w_b) / (2 * h) - s.omega_b).norm());
    }
    EXPECT_LT(ev, 1e-6) << name << ": velocity vs dp/dt";
    EXPECT_LT(ea, 1e-5) << name << ": acceleration vs dv/dt";
    EXPECT_LT(ew, 1e-5) << name << ": angular rate vs dR/dt";
  }
}

// --rest: still on the ground until rest_s, then the default schedule
// shifted by rest_s - kRestEnd.
TEST(SynthTrajectory, LongerRestShiftsTheSchedule) {
  const Preset p = preset_by_name("medium");
  const Trajectory base(7, p), rest(7, p, 2.0);
  const BodyState s0 = rest.at(0.0);
  for (double t = 0.0; t <= 2.0; t += 0.05) {
    const BodyState s = rest.at(t);
    EXPECT_EQ((s.p_w_b - s0.p_w_b).norm(), 0.0) << "moved at " << t << " s";
    EXPECT_EQ(s.v_w_b.norm() + s.a_w_b.norm() + s.omega_b.norm(), 0.0) << "at " << t << " s";
  }
  EXPECT_GT(rest.at(2.5).v_w_b.norm(), 1e-3) << "the take-off starts at 2 s";
  for (double t = 0.5; t < 20; t += 0.37) {
    const BodyState a = base.at(t), b = rest.at(t + 1.5);
    EXPECT_LT((a.p_w_b - b.p_w_b).norm() + (a.R_w_b - b.R_w_b).norm(), 1e-12) << "at " << t << " s";
  }
  EXPECT_THROW(Trajectory(7, p, -1.0), std::invalid_argument);
}

// Vibration: the tones add zero-mean signals of the requested RMS per axis.
TEST(SynthImu, VibrationHasTheRequestedRms) {
  const Trajectory traj(3, preset_by_name("easy"), 10.0);
  const ImuCalibration imu = navion::euroc_calibration().imu;
  ImuSynthOptions quiet;
  quiet.white_noise = quiet.bias_walk = false;
  ImuSynthOptions shaking = quiet;
  shaking.vibration_accel = 0.1;
  shaking.vibration_gyro = 0.01;
  const InertialStreams a = synthesize_inertial(traj, imu, 0, 8.0, 3, quiet);
  const InertialStreams b = synthesize_inertial(traj, imu, 0, 8.0, 3, shaking);
  ASSERT_EQ(a.imu.size(), b.imu.size());
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mg = ma, sa = ma, sg = ma;
  for (std::size_t k = 0; k < a.imu.size(); ++k) {
    const Eigen::Vector3d da = b.imu[k].accel - a.imu[k].accel, dg = b.imu[k].gyro - a.imu[k].gyro;
    ma += da;
    mg += dg;
    sa += da.cwiseAbs2();
    sg += dg.cwiseAbs2();
  }
  const double n = static_cast<double>(a.imu.size());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(sa[i] / n), 0.1, 0.01) << "accel RMS, axis " << i;
    EXPECT_NEAR(std::sqrt(sg[i] / n), 0.01, 0.001) << "gyro RMS, axis " << i;
    EXPECT_LT(std::abs(ma[i] / n), 0.005) << "accel mean, axis " << i;
    EXPECT_LT(std::abs(mg[i] / n), 0.0005) << "gyro mean, axis " << i;
  }
  EXPECT_EQ(a.ground_truth.back().p_w_b, b.ground_truth.back().p_w_b) << "ground truth unchanged";
}

TEST(SynthTrajectory, StartsAtRestAndStaysInsideTheRoom) {
  for (const std::string& name : preset_names()) {
    for (std::uint64_t seed : {1, 2, 3, 4}) {
      const Trajectory traj(seed, preset_by_name(name));
      const BodyState s0 = traj.at(0.0);
      EXPECT_EQ(s0.v_w_b.norm(), 0.0);
      EXPECT_EQ(s0.omega_b.norm(), 0.0);
      // At rest the accelerometer reads gravity along the IMU x axis (EuRoC's IMU x is up).
      EXPECT_NEAR(s0.specific_force_b().x(), kGravity, 1e-12);
      double max_v = 0, max_w = 0;
      for (double t = 0; t < 120; t += 0.05) {
        const BodyState s = traj.at(t);
        EXPECT_LT(std::abs(s.p_w_b.x()), Scene::kFreeX - 0.3)
            << name << " seed " << seed << " t " << t;
        EXPECT_LT(std::abs(s.p_w_b.y()), Scene::kFreeY - 0.3)
            << name << " seed " << seed << " t " << t;
        EXPECT_GT(s.p_w_b.z(), 0.1);
        EXPECT_LT(s.p_w_b.z(), Scene::kHeight - 0.8);
        max_v = std::max(max_v, s.v_w_b.norm());
        max_w = std::max(max_w, s.omega_b.norm());
      }
      // Presets order the dynamics; figures are recorded in docs/datasets.md.
      if (name == "easy") {
        EXPECT_LT(max_v, 1.3) << "seed " << seed;
        EXPECT_LT(max_w, 1.0) << "seed " << seed;
      }
      if (name == "difficult") {
        EXPECT_GT(max_v, 1.2) << "seed " << seed;
        EXPECT_GT(max_w, 1.2) << "seed " << seed;
      }
    }
  }
}

// Integrates IMU samples with RK4; mid-step measurements from a cubic through four samples.
struct State {
  Eigen::Quaterniond q;
  Eigen::Vector3d v, p;
};

TEST(SynthImu, NoiseFreeIntegrationReproducesGroundTruth) {
  const Trajectory traj(21, preset_by_name("difficult"));
  ImuCalibration cal = euroc_calibration().imu;
  ImuSynthOptions opt;
  opt.white_noise = false;
  opt.bias_walk = false;
  opt.initial_gyro_bias = Eigen::Vector3d(0.003, -0.002, 0.001);
  opt.initial_accel_bias = Eigen::Vector3d(-0.05, 0.08, 0.02);
  const InertialStreams st = synthesize_inertial(traj, cal, 0, 10.5, 9, opt);
  const double dt = 1.0 / cal.rate_hz;
  const Eigen::Vector3d g(0, 0, -kGravity);
  auto meas = [&](std::size_t k) {
    Eigen::Matrix<double, 6, 1> m;
    m << st.imu[k].gyro - st.ground_truth[k].gyro_bias,
        st.imu[k].accel - st.ground_truth[k].accel_bias;
    return m;
  };
  auto deriv = [&](const State& s, const Eigen::Matrix<double, 6, 1>& m, State& d) {
    const Eigen::Quaterniond w(0, m[0], m[1], m[2]);
    d.q.coeffs() = 0.5 * (s.q * w).coeffs();
    d.v = s.q.normalized() * m.tail<3>() + g;
    d.p = s.v;
  };
  State s{st.ground_truth[0].q_w_b, st.ground_truth[0].v_w_b, st.ground_truth[0].p_w_b};
  double worst = 0, worst_rot = 0;
  const std::size_t steps = static_cast<std::size_t>(std::llround(10.0 / dt));
  for (std::size_t k = 0; k < steps; ++k) {
    const auto m0 = meas(k), m1 = meas(k + 1);
    const auto mm1 = k > 0 ? meas(k - 1) : Eigen::Matrix<double, 6, 1>(2 * m0 - m1),
               m2 = meas(k + 2);
    const Eigen::Matrix<double, 6, 1> mid =
        (-mm1 + 9 * m0 + 9 * m1 - m2) / 16;  // cubic at the midpoint
    auto add = [](const State& a, const State& d, double h) {
      State r;
      r.q.coeffs() = a.q.coeffs() + h * d.q.coeffs();
      r.v = a.v + h * d.v;
      r.p = a.p + h * d.p;
      return r;
    };
    State k1, k2, k3, k4;
    deriv(s, m0, k1);
    deriv(add(s, k1, dt / 2), mid, k2);
    deriv(add(s, k2, dt / 2), mid, k3);
    deriv(add(s, k3, dt), m1, k4);
    s.q.coeffs() +=
        dt / 6 * (k1.q.coeffs() + 2 * k2.q.coeffs() + 2 * k3.q.coeffs() + k4.q.coeffs());
    s.q.normalize();
    s.v += dt / 6 * (k1.v + 2 * k2.v + 2 * k3.v + k4.v);
    s.p += dt / 6 * (k1.p + 2 * k2.p + 2 * k3.p + k4.p);
    const dataset::GroundTruthState& gt = st.ground_truth[k + 1];
    worst = std::max(worst, (s.p - gt.p_w_b).norm());
    worst_rot = std::max(worst_rot, gt.q_w_b.angularDistance(s.q));
  }
  EXPECT_LT(worst, 1e-3) << "position drift over 10 s: " << worst << " m";
  EXPECT_LT(worst_rot, 1e-5) << "rotation drift over 10 s: " << worst_rot << " rad";
  std::printf(
      "noise-free IMU integration over 10 s: max position error %.3g m, rotation %.3g rad\n", worst,
      worst_rot);
}

TEST(SynthImu, NoiseStatisticsMatchTheDiscreteModel) {
  const Trajectory traj(5, preset_by_name("medium"));
  const ImuCalibration cal = euroc_calibration().imu;
  const double dt = 1.0 / cal.rate_hz, T = 120.0;
  ImuSynthOptions clean, white, walk;
  clean.white_noise = clean.bias_walk = false;
  white.bias_walk = false;
  walk.white_noise = false;
  const InertialStreams a = synthesize_inertial(traj, cal, 0, T, 1, clean);
  const InertialStreams b = synthesize_inertial(traj, cal, 0, T, 1, white);
  const InertialStreams c = synthesize_inertial(traj, cal, 0, T, 1, walk);
  const std::size_t n = a.imu.size();
  ASSERT_EQ(n, static_cast<std::size_t>(T * cal.rate_hz) + 1);
  auto check = [&](const char* what, double expected_sigma, auto&& sample, std::size_t count) {
    for (int axis = 0; axis < 3; ++axis) {
      double sum = 0, sq = 0, lag = 0, prev = 0;
      for (std::size_t k = 0; k < count; ++k) {
        const double e = sample(k)[axis];
        sum += e;
        sq += e * e;
        if (k > 0) lag += e * prev;
        prev = e;
      }
      const double N = static_cast<double>(count), mean = sum / N,
                   sigma = std::sqrt(sq / N - mean * mean);
      const double rho = (lag / (N - 1) - mean * mean) / (sigma * sigma);
      EXPECT_NEAR(sigma / expected_sigma, 1.0, 0.03)
          << what << " axis " << axis << ": sigma " << sigma << " expected " << expected_sigma;
      EXPECT_LT(std::abs(mean), 4 * expected_sigma / std::sqrt(N))
          << what << " axis " << axis << ": mean " << mean;
      EXPECT_LT(std::abs(rho), 4 / std::sqrt(N))
          << what << " axis " << axis << ": lag-1 correlation " << rho;
    }
  };
  check(
      "gyro white noise", cal.gyroscope_noise_density / std::sqrt(dt),
      [&](std::size_t k) { return Eigen::Vector3d(b.imu[k].gyro - a.imu[k].gyro); }, n);
  check(
      "accel white noise", cal.accelerometer_noise_density / std::sqrt(dt),
      [&](std::size_t k) { return Eigen::Vector3d(b.imu[k].accel - a.imu[k].accel); }, n);
  check(
      "gyro bias walk step", cal.gyroscope_random_walk * std::sqrt(dt),
      [&](std::size_t k) {
        return Eigen::Vector3d(c.ground_truth[k + 1].gyro_bias - c.ground_truth[k].gyro_bias);
      },
      n - 1);
  check(
      "accel bias walk step", cal.accelerometer_random_walk * std::sqrt(dt),
      [&](std::size_t k) {
        return Eigen::Vector3d(c.ground_truth[k + 1].accel_bias - c.ground_truth[k].accel_bias);
      },
      n - 1);
  // Without white noise the measurement is the ideal value plus the recorded bias.
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) {
    worst = std::max(worst, (c.imu[k].gyro - c.ground_truth[k].gyro_bias - a.imu[k].gyro).norm());
    worst =
        std::max(worst, (c.imu[k].accel - c.ground_truth[k].accel_bias - a.imu[k].accel).norm());
  }
  EXPECT_LT(worst, 1e-12) << "measurement minus ground-truth bias differs from the ideal IMU by "
                          << worst;
}

}  // namespace
}  // namespace navion::synth
