// The sensor effects of the realistic presets, each against its model:
// fixed-pattern noise (per-pixel gain and offset statistics, and in a
// rendered image), auto-exposure (step times and levels, drift, lag, and the
// brightness of rendered frames), low-texture and repeated-texture surfaces,
// and the IMU's Allan deviation over a long static stream.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>

#include "navion/synth/exposure.h"
#include "navion/synth/fixed_pattern.h"
#include "navion/synth/generator.h"
#include "navion/synth/imu_model.h"
#include "navion/synth/renderer.h"
#include "navion/synth/scene.h"
#include "navion/synth/trajectory.h"

namespace navion::synth {
namespace {

struct Moments {
  double mean = 0, std = 0;
};
Moments moments(const std::vector<float>& v, double shift = 0) {
  double s = 0, q = 0;
  for (float x : v) {
    s += x - shift;
    q += (x - shift) * (x - shift);
  }
  const double n = static_cast<double>(v.size()), m = s / n;
  return {m + shift, std::sqrt(q / n - m * m)};
}

TEST(SynthFixedPattern, GainAndOffsetHaveTheirStatistics) {
  const FixedPattern a = FixedPattern::generate(3, 0, 752, 480, 0.02, 2.0);
  const FixedPattern b = FixedPattern::generate(3, 1, 752, 480, 0.02, 2.0);
  const double n = 752.0 * 480.0;
  const Moments g = moments(a.gain, 1.0), o = moments(a.offset);
  std::printf("gain mean %.6f std %.6f, offset mean %.4f std %.4f\n", g.mean, g.std, o.mean, o.std);
  EXPECT_NEAR(g.std / 0.02, 1.0, 0.01);
  EXPECT_NEAR(o.std / 2.0, 1.0, 0.01);
  EXPECT_LT(std::abs(g.mean - 1.0), 4 * 0.02 / std::sqrt(n));
  EXPECT_LT(std::abs(o.mean), 4 * 2.0 / std::sqrt(n));
  double cross = 0;
  for (std::size_t i = 0; i < a.offset.size(); ++i) cross += a.offset[i] * b.offset[i];
  EXPECT_LT(std::abs(cross / n / 4.0), 4 / std::sqrt(n)) << "the two cameras share a pattern";
  EXPECT_EQ(a.gain, FixedPattern::generate(3, 0, 752, 480, 0.02, 2.0).gain) << "not fixed";
  EXPECT_TRUE(FixedPattern::generate(3, 0, 752, 480, 0, 0).empty());
}

// Renders one view with and without the pattern (no temporal noise, no blur):
// the difference's spread is the model's, sqrt(E[I^2] sg^2 + so^2 + 2/12)
// (two roundings to 8 bits).
TEST(SynthFixedPattern, RenderedImageCarriesThePattern) {
  const Preset preset = preset_by_name("medium");
  const Scene scene = Scene::generate(4, preset);
  const Calibration cal = euroc_calibration();
  Renderer r(scene, PinholeRadTan::from(cal.cameras[0]), preset.vignetting);
  const Trajectory traj(4, preset);
  const BodyState b = traj.at(8.0);
  Eigen::Isometry3d T_w_b = Eigen::Isometry3d::Identity();
  T_w_b.linear() = b.R_w_b;
  T_w_b.translation() = b.p_w_b;
  Eigen::Isometry3d T_b_c = Eigen::Isometry3d::Identity();
  T_b_c.linear() = cal.cameras[0].T_B_S.topLeftCorner<3, 3>();
  T_b_c.translation() = cal.cameras[0].T_B_S.topRightCorner<3, 1>();
  RenderSettings s;
  const cv::Mat plain = r.render(T_w_b * T_b_c, {}, s).clone();
  const FixedPattern fp = FixedPattern::generate(4, 0, 752, 480, 0.02, 2.0);
  s.fixed_pattern = &fp;
  const cv::Mat with = r.render(T_w_b * T_b_c, {}, s);
  double sd = 0, sd2 = 0, si2 = 0, n = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 752; ++u) {
      const double I = plain.at<std::uint8_t>(v, u);
      if (I < 10 || I > 200) continue;  // away from clipping
      const double d = with.at<std::uint8_t>(v, u) - I;
      sd += d;
      sd2 += d * d;
      si2 += I * I;
      ++n;
    }
  const double measured = std::sqrt(sd2 / n - (sd / n) * (sd / n));
  const double model = std::sqrt(si2 / n * 0.02 * 0.02 + 2.0 * 2.0 + 2.0 / 12.0);
  std::printf("pattern in the image: std %.3f, model %.3f (%.0f pixels)\n", measured, model, n);
  EXPECT_GT(n, 100000);
  EXPECT_NEAR(measured / model, 1.0, 0.05);
}

TEST(SynthExposure, StepsAndDriftFollowTheirProcesses) {
  Preset p = preset_by_name("difficult");
  const double T = 50000;
  const ExposureModel e(7, p, T);
  const auto& st = e.steps();
  ASSERT_GT(st.size(), 1000u);
  double sum = 0, sq = 0;
  for (const auto& s : st) {
    sum += s.level;
    sq += s.level * s.level;
  }
  const double n = static_cast<double>(st.size());
  const double interval = st.back().t / (n - 1);
  const double level_std = std::sqrt(sq / n - (sum / n) * (sum / n));
  double ds = 0, dq = 0, lag = 0, prev = 0;
  int m = 0;
  for (double t = 0; t < T; t += 1.0, ++m) {
    const double d = e.drift(t);
    ds += d;
    dq += d * d;
    if (m > 0) lag += d * prev;
    prev = d;
  }
  const double dm = ds / m, dstd = std::sqrt(dq / m - dm * dm);
  const double rho = (lag / (m - 1) - dm * dm) / (dstd * dstd);
  std::printf(
      "%zu steps: mean interval %.3f s, level std %.4f; drift std %.4f, 1 s correlation "
      "%.4f\n",
      st.size(), interval, level_std, dstd, rho);
  EXPECT_NEAR(interval / p.exposure_interval_s, 1.0, 0.03);
  EXPECT_NEAR(level_std / p.exposure_step, 1.0, 0.03);
  EXPECT_NEAR(dstd / p.exposure_drift, 1.0, 0.06);
  EXPECT_NEAR(rho, std::exp(-1.0 / ExposureModel::kDriftTime), 0.02);

  // Lag: kSettle after a step the log level has moved 1 - 1/e of the way (no drift).
  p.exposure_drift = 0;
  const ExposureModel e2(7, p, 1000);
  int checked = 0;
  for (std::size_t k = 1; k + 1 < e2.steps().size(); ++k) {
    const auto& s = e2.steps()[k];
    if (e2.steps()[k + 1].t < s.t + ExposureModel::kSettle) continue;
    const double before = std::log(e2.factor(s.t));
    const double after = std::log(e2.factor(s.t + ExposureModel::kSettle));
    EXPECT_NEAR((after - before) / (s.level - before), 1.0 - std::exp(-1.0), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(ExposureModel(7, preset_by_name("easy"), 100).factor(50), 1.0) << "easy has none";
}

// A hovering camera (a constant pose given as --trajectory would be): the
// brightness of two frames is in the ratio of their gains (exposure x light).
TEST(SynthExposure, FrameBrightnessFollowsTheGain) {
  GeneratorOptions o;
  o.preset = "difficult";
  o.seed = 5;
  for (int k = 0; k <= 2000; ++k) {
    Pose p;
    p.t_ns = 1'000'000'000'000 + k * 10'000'000LL;
    p.p = Eigen::Vector3d(0.3, -0.2, 1.4);
    p.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                             Trajectory::R_drone_imu());
    o.path.push_back(p);
  }
  Generator g(o);
  // The frame pair of largest and smallest gain.
  std::size_t lo = 0, hi = 0;
  std::vector<double> gain;
  for (std::size_t k = 0; k < g.frame_count(); ++k) {
    gain.push_back(g.settings(0, 0.05 * static_cast<double>(k), k).gain);
    if (gain[k] < gain[lo]) lo = k;
    if (gain[k] > gain[hi]) hi = k;
  }
  const cv::Mat a = g.render_stereo(0.05 * static_cast<double>(lo), lo).first;
  const cv::Mat b = g.render_stereo(0.05 * static_cast<double>(hi), hi).first;
  double sa = 0, sb = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 752; ++u) {
      const int x = a.at<std::uint8_t>(v, u), y = b.at<std::uint8_t>(v, u);
      if (x < 8 || y < 8 || x > 247 || y > 247) continue;
      sa += x;
      sb += y;
    }
  std::printf(
      "gain %.4f (frame %zu) and %.4f (frame %zu): brightness ratio %.4f, gain ratio %.4f\n",
      gain[lo], lo, gain[hi], hi, sb / sa, gain[hi] / gain[lo]);
  EXPECT_GT(gain[hi] / gain[lo], 1.2) << "too little exposure change to test";
  EXPECT_NEAR((sb / sa) / (gain[hi] / gain[lo]), 1.0, 0.01);
  EXPECT_DOUBLE_EQ(g.settings(0, 3.0, 60).exposure_s,
                   g.preset().exposure_s * g.exposure().factor(3.0));
}

TEST(SynthScene, LowAndRepeatedTextureSurfaces) {
  const Texture plain = Texture::generate(1, TextureKind::kPlain, 0, 1024);
  const Texture brick = Texture::generate(1, TextureKind::kBrick, 0, 1024);
  double s = 0, q = 0;
  int step = 0;
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 1024; ++x) {
      const double v = plain.texel(0, x, y);
      s += v;
      q += v * v;
      step = std::max(step, std::abs(plain.texel(0, x, y) - plain.texel(0, (x + 1) & 1023, y)));
    }
  const double plain_std = std::sqrt(q / (1024.0 * 1024) - std::pow(s / (1024.0 * 1024), 2));
  auto corr = [&](int dx, int dy) {
    double sxy = 0, sx = 0, sxx = 0;
    const double n = 1024.0 * 1024;
    for (int y = 0; y < 1024; ++y)
      for (int x = 0; x < 1024; ++x) {
        const double a = brick.texel(0, x, y), b = brick.texel(0, (x + dx) & 1023, (y + dy) & 1023);
        sx += a;
        sxx += a * a;
        sxy += a * b;
      }
    const double m = sx / n;
    return (sxy / n - m * m) / (sxx / n - m * m);
  };
  const double c16 = corr(16, 0), c8 = corr(8, 0), c16v = corr(0, 16);
  std::printf(
      "plain: std %.2f, largest step %d; brick correlation at 16 texels %.3f, 8 %.3f, "
      "16 down %.3f\n",
      plain_std, step, c16, c8, c16v);
  EXPECT_LT(plain_std, 6.0);
  EXPECT_LE(step, 2);
  EXPECT_GT(c16, 0.95);
  EXPECT_GT(c16v, 0.95);
  EXPECT_LT(c8, 0.7) << "half a brick off: only the mortar rows match";

  // Surfaces per preset: the ceiling first, then walls or whole objects.
  for (const std::string& name : preset_names()) {
    const Preset p = preset_by_name(name);
    const Scene sc = Scene::generate(2, p);
    int plain_surfaces = sc.room.faces[5].texture == Scene::kPlainTexture ? 1 : 0,
        brick_surfaces = 0;
    for (int f = 0; f < 4; ++f) {
      plain_surfaces += sc.room.faces[static_cast<std::size_t>(f)].texture == Scene::kPlainTexture;
      brick_surfaces += sc.room.faces[static_cast<std::size_t>(f)].texture == Scene::kBrickTexture;
    }
    for (const Box& b : sc.objects) {
      plain_surfaces += b.faces[0].texture == Scene::kPlainTexture;
      brick_surfaces += b.faces[0].texture == Scene::kBrickTexture;
    }
    EXPECT_EQ(plain_surfaces, p.low_texture_surfaces) << name;
    EXPECT_EQ(brick_surfaces, p.repeated_texture_surfaces) << name;
    EXPECT_EQ(sc.room.faces[5].texture == Scene::kPlainTexture, p.low_texture_surfaces > 0) << name;
    EXPECT_NE(sc.room.faces[4].texture, Scene::kPlainTexture) << "the floor keeps its tiles";
  }
}

// Turn-on biases over 4000 seeds: per-axis std of the preset (3 %), uncorrelated
// between the axes; off in easy.
TEST(SynthImu, TurnOnBiasesFollowThePreset) {
  const Preset p = preset_by_name("difficult");
  const int n = 4000;
  Eigen::Vector3d sg = Eigen::Vector3d::Zero(), sa = Eigen::Vector3d::Zero();
  double cross = 0;
  for (int seed = 0; seed < n; ++seed) {
    const ImuSynthOptions o = imu_options(static_cast<std::uint64_t>(seed), p);
    sg += o.initial_gyro_bias.cwiseAbs2();
    sa += o.initial_accel_bias.cwiseAbs2();
    cross += o.initial_gyro_bias.x() * o.initial_gyro_bias.y();
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(sg[k] / n) / p.gyro_bias_sigma, 1.0, 0.03) << "gyro axis " << k;
    EXPECT_NEAR(std::sqrt(sa[k] / n) / p.accel_bias_sigma, 1.0, 0.03) << "accel axis " << k;
  }
  EXPECT_LT(std::abs(cross / n) / (p.gyro_bias_sigma * p.gyro_bias_sigma), 4 / std::sqrt(n));
  std::printf("turn-on bias std: gyro %.5f %.5f %.5f rad/s, accel %.4f %.4f %.4f m/s^2\n",
              std::sqrt(sg[0] / n), std::sqrt(sg[1] / n), std::sqrt(sg[2] / n),
              std::sqrt(sa[0] / n), std::sqrt(sa[1] / n), std::sqrt(sa[2] / n));
  EXPECT_TRUE(imu_options(3, preset_by_name("easy")).initial_gyro_bias.isZero());
}

struct Hover : Motion {
  BodyState at(double t) const override {
    BodyState s;
    s.t = t;
    return s;
  }
};

// Overlapping Allan deviation of a static stream against the noise model
// sigma(tau)^2 = N^2 / tau + K^2 tau / 3 (white noise density N, bias random
// walk K of the sensor.yaml).
TEST(SynthImu, AllanDeviationMatchesTheSensorYaml) {
  const ImuCalibration cal = euroc_calibration().imu;
  const double T = 1800, dt = 1.0 / cal.rate_hz;
  const InertialStreams st = synthesize_inertial(Hover{}, cal, 0, T, 3);
  const std::size_t n = st.imu.size();
  const double taus[] = {0.1, 1.0, 10.0, 100.0}, tol[] = {0.05, 0.05, 0.10, 0.30};
  for (int sensor = 0; sensor < 2; ++sensor) {
    const double N = sensor == 0 ? cal.gyroscope_noise_density : cal.accelerometer_noise_density;
    const double K = sensor == 0 ? cal.gyroscope_random_walk : cal.accelerometer_random_walk;
    for (int i = 0; i < 4; ++i) {
      const double tau = taus[i];
      const auto m = static_cast<std::size_t>(std::lround(tau / dt));
      double avar = 0;
      for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> theta(n + 1, 0.0);
        for (std::size_t k = 0; k < n; ++k) {
          const Eigen::Vector3d y =
              sensor == 0 ? Eigen::Vector3d(st.imu[k].gyro)
                          : Eigen::Vector3d(st.imu[k].accel - Eigen::Vector3d(0, 0, kGravity));
          theta[k + 1] = theta[k] + y[axis] * dt;
        }
        double s = 0;
        for (std::size_t k = 0; k + 2 * m <= n; ++k) {
          const double d = theta[k + 2 * m] - 2 * theta[k + m] + theta[k];
          s += d * d;
        }
        avar += s / (2 * tau * tau * static_cast<double>(n + 1 - 2 * m)) / 3;
      }
      const double measured = std::sqrt(avar), model = std::sqrt(N * N / tau + K * K * tau / 3);
      std::printf("%s tau %6.1f s: Allan deviation %.4g, model %.4g (ratio %.3f)\n",
                  sensor == 0 ? "gyro " : "accel", tau, measured, model, measured / model);
      EXPECT_NEAR(measured / model, 1.0, tol[i])
          << (sensor == 0 ? "gyro" : "accel") << " tau " << tau;
    }
  }
}

}  // namespace
}  // namespace navion::synth
