// The spline through given poses (navion synth --trajectory): its derivatives
// against central differences, the round trip of the analytic flight sampled
// at 200 Hz (poses and IMU against the analytic ones), what the smoothing does
// to noisy poses, and the errors on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "navion/synth/spline_trajectory.h"
#include "navion/synth/trajectory.h"

namespace navion::synth {
namespace {

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

navion::Trajectory sample(const Motion& m, double duration, double rate,
                          std::int64_t t0 = 1'400'000'000'000'000'000) {
  navion::Trajectory out;
  const auto n = static_cast<int>(std::lround(duration * rate));
  for (int k = 0; k <= n; ++k) {
    const BodyState s = m.at(k / rate);
    Pose p;
    p.t_ns = t0 + std::llround(k * 1e9 / rate);
    p.p = s.p_w_b;
    p.q = Eigen::Quaterniond(s.R_w_b);
    out.push_back(p);
  }
  return out;
}

struct Errors {
  double pos_max = 0, rot_max_deg = 0, accel_rms = 0, gyro_rms = 0;
};
// Spline against the analytic flight over the whole spline (its t = 0 is the
// first pose's time + the margin).
Errors compare(const SplineTrajectory& s, const Trajectory& truth) {
  Errors e;
  double sa = 0, sg = 0;
  int n = 0;
  for (double t = 0; t <= s.duration(); t += 0.005, ++n) {
    const BodyState a = s.at(t), b = truth.at(t + s.margin());
    e.pos_max = std::max(e.pos_max, (a.p_w_b - b.p_w_b).norm());
    e.rot_max_deg =
        std::max(e.rot_max_deg, log_so3(a.R_w_b.transpose() * b.R_w_b).norm() * 180 / M_PI);
    sa += (a.specific_force_b() - b.specific_force_b()).squaredNorm();
    sg += (a.omega_b - b.omega_b).squaredNorm();
  }
  e.accel_rms = std::sqrt(sa / n);
  e.gyro_rms = std::sqrt(sg / n);
  return e;
}

TEST(SynthSpline, DerivativesMatchCentralDifferences) {
  const Trajectory truth(5, preset_by_name("difficult"));
  const SplineTrajectory s(sample(truth, 12, 200), "flight");
  const double h = 1e-5;
  double wv = 0, wa = 0, ww = 0;
  for (double t = 0.013; t < s.duration(); t += 0.0371) {
    const BodyState a = s.at(t), m = s.at(t - h), p = s.at(t + h);
    wv = std::max(wv, ((p.p_w_b - m.p_w_b) / (2 * h) - a.v_w_b).norm());
    wa = std::max(wa, ((p.v_w_b - m.v_w_b) / (2 * h) - a.a_w_b).norm());
    ww = std::max(ww, (log_so3(m.R_w_b.transpose() * p.R_w_b) / (2 * h) - a.omega_b).norm());
  }
  std::printf("largest difference: velocity %.3g m/s, acceleration %.3g m/s^2, rate %.3g rad/s\n",
              wv, wa, ww);
  EXPECT_LT(wv, 1e-6);
  EXPECT_LT(wa, 1e-5);
  EXPECT_LT(ww, 1e-5);
}

TEST(SynthSpline, RoundTripOfTheAnalyticFlight) {
  for (const std::string& name : preset_names()) {
    const Trajectory truth(5, preset_by_name(name));
    const SplineTrajectory s(sample(truth, 20, 200), name);
    EXPECT_NEAR(s.duration(), 20.0 - 2 * s.margin(), 1e-12);
    EXPECT_NEAR(s.margin(), 0.15, 1e-12);
    const Errors e = compare(s, truth);
    std::printf(
        "%s: position %.4f m, rotation %.4f deg, specific force RMS %.4f m/s^2, rate RMS "
        "%.5f rad/s\n",
        name.c_str(), e.pos_max, e.rot_max_deg, e.accel_rms, e.gyro_rms);
    EXPECT_LT(e.pos_max, 0.01) << name;
    EXPECT_LT(e.rot_max_deg, 0.5) << name;
    EXPECT_LT(e.accel_rms, 0.05) << name;
    EXPECT_LT(e.gyro_rms, 0.015) << name;
  }
}

// Motion-capture-like noise (1 mm, 0.1 deg per pose at 200 Hz): the default
// smoothing keeps the specific force sane, interpolation does not.
TEST(SynthSpline, SmoothingTamesNoisyPoses) {
  const Trajectory truth(6, preset_by_name("medium"));
  navion::Trajectory poses = sample(truth, 20, 200);
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  for (Pose& p : poses) {
    p.p += 0.001 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    const Eigen::Vector3d w = 0.1 * M_PI / 180 * Eigen::Vector3d(n(rng), n(rng), n(rng));
    p.q = p.q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized()));
  }
  const Errors smooth = compare(SplineTrajectory(poses, "noisy"), truth);
  SplineOptions raw;
  raw.smoothing_s = 0;
  const Errors interp = compare(SplineTrajectory(poses, "noisy", raw), truth);
  std::printf(
      "noisy poses: smoothed specific force RMS %.3f m/s^2, rate %.4f rad/s, position %.4f "
      "m; interpolated %.3f m/s^2, %.4f rad/s\n",
      smooth.accel_rms, smooth.gyro_rms, smooth.pos_max, interp.accel_rms, interp.gyro_rms);
  EXPECT_LT(smooth.accel_rms, 0.3);
  EXPECT_LT(smooth.gyro_rms, 0.03);
  EXPECT_LT(smooth.pos_max, 0.004);
  EXPECT_GT(interp.accel_rms, 3 * smooth.accel_rms);
}

TEST(SynthSpline, BadPosesAreErrorsNamingThePose) {
  const Trajectory truth(5, preset_by_name("easy"));
  const navion::Trajectory good = sample(truth, 2, 100);
  auto message = [](const navion::Trajectory& t) {
    try {
      SplineTrajectory s(t, "f.tum");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({good[0]}).find("f.tum: 1 pose(s)"), std::string::npos) << message({good[0]});
  navion::Trajectory dup = good;
  dup[3].t_ns = dup[2].t_ns;
  EXPECT_NE(message(dup).find("f.tum: pose 4"), std::string::npos) << message(dup);
  EXPECT_NE(message(dup).find("increase"), std::string::npos) << message(dup);
  navion::Trajectory gap = good;
  for (std::size_t k = 50; k < gap.size(); ++k) gap[k].t_ns += 600'000'000;
  EXPECT_NE(message(gap).find("pose 51"), std::string::npos) << message(gap);
  EXPECT_NE(message(gap).find("gap of 0.61 s"), std::string::npos) << message(gap);
  const navion::Trajectory shortp(good.begin(), good.begin() + 5);
  EXPECT_NE(message(shortp).find("less than two knots"), std::string::npos) << message(shortp);
}

}  // namespace
}  // namespace navion::synth
