// The IFE and BE stages in C simulation (testbench/stages) against their
// golden implementations on the same inputs.
//  - be: golden's simulated world (golden/be/tests/sim_world.h: 1500
//    landmarks, noisy stereo or mono pixels, IMU with noise and biases)
//    through the golden stage (Smoother) and the csim stage (the BE tops
//    with the keyframe control in the adapter), keyframe by keyframe: every
//    window state (relative error |x_csim - x_golden| / |x_golden| over R, p,
//    v, b_g, b_a, and positions in metres), the report (window, landmarks,
//    vision factors and landmark status, marginalization, damping, reset,
//    messages word for word) and the map points. Tracks longer than the
//    track age (golden keeps the newest observations) are included; tracks
//    are continuous, as the front end reports them. The
//    damping and reset paths run on a singular H (no gauge prior).
//  - ife: IMU samples representable in single precision (the top's input
//    width) appended in frame intervals with timestamp jitter, the interval
//    so far read after every frame: every field of the preintegration
//    relative to golden's.
//  - the selection: config section, unknown values, what is not available.
// Tolerance: 1e-9 relative on every double (the ife stage 1e-8: the rates
// interpolated at a frame time reach the top rounded to float), positions
// 1e-6 m; statuses, counts and messages exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <unistd.h>

#include "backend_stages.h"
#include "navion/golden/common/yaml_params.h"
#include "navion/golden/vio/config.h"
#include "navion/stages/registry.h"
#include "sim_world.h"

namespace {

using namespace navion;
namespace gb = golden::be;
namespace gi = golden::ife;

constexpr double kTol = 1e-9;
constexpr double kPosTol = 1e-6;

double state_error(const gb::KeyframeState& k, const gb::KeyframeState& g) {
  const double d = (k.R_w_b - g.R_w_b).squaredNorm() + (k.p_w_b - g.p_w_b).squaredNorm() +
                   (k.v_w_b - g.v_w_b).squaredNorm() + (k.bg - g.bg).squaredNorm() +
                   (k.ba - g.ba).squaredNorm();
  const double s = g.R_w_b.squaredNorm() + g.p_w_b.squaredNorm() + g.v_w_b.squaredNorm() +
                   g.bg.squaredNorm() + g.ba.squaredNorm();
  return std::sqrt(d / s);
}

struct Worst {
  double state = 0, position = 0, points = 0;
  int keyframes = 0, marginalized = 0, damped = 0, resets = 0, messages = 0;
};

void expect_same_points(std::vector<gb::MapPoint> g, std::vector<gb::MapPoint> k, Worst& w,
                        const char* what) {
  const auto by_id = [](const gb::MapPoint& a, const gb::MapPoint& b) { return a.id < b.id; };
  std::sort(g.begin(), g.end(), by_id);
  std::sort(k.begin(), k.end(), by_id);
  ASSERT_EQ(g.size(), k.size()) << what;
  for (std::size_t i = 0; i < g.size(); ++i) {
    ASSERT_EQ(g[i].id, k[i].id) << what;
    EXPECT_EQ(g[i].observations, k[i].observations) << what;
    w.points = std::max(w.points, (g[i].p_w - k[i].p_w).norm() / g[i].p_w.norm());
  }
}

// Both back ends over `keyframes` keyframes of one simulated world.
Worst run_both(const gb::test::SimOptions& o, gb::BeParams p, int keyframes,
               const gb::Mat15* prior = nullptr) {
  gb::test::SimWorld world(o);
  p.pixel_sigma = o.pixel_noise;
  p.huber_pixels = 3.0 * o.pixel_noise;
  gi::ImuParams imu;
  if (o.gyro_noise > 0) imu.gyro_noise_density = o.gyro_noise * std::sqrt(1.0 / o.imu_rate);
  if (o.accel_noise > 0) imu.accel_noise_density = o.accel_noise * std::sqrt(1.0 / o.imu_rate);
  const auto g = gb::golden_backend(p, world.camera(), o.stereo);
  const auto k = stages::make_be_csim(p, world.camera(), o.stereo);
  EXPECT_EQ(k->stats().implementation, "csim");
  gb::KeyframeState x0 = world.truth(0);
  x0.bg.setZero();
  x0.ba.setZero();
  // Tracks as the front end reports them: a track that was lost does not
  // come back under its id (the simulated world's ids may reappear after a
  // gap, which would leave the kernels' fixed pattern of H: kLmOutOfPattern).
  std::set<std::uint64_t> seen, last;
  const auto continuous = [&](const std::vector<gb::FeatureObservation>& f) {
    std::vector<gb::FeatureObservation> out;
    std::set<std::uint64_t> now;
    for (const auto& x : f)
      if (last.count(x.id) || !seen.count(x.id)) out.push_back(x), now.insert(x.id);
    seen.insert(now.begin(), now.end());
    last = now;
    return out;
  };
  const auto f0 = continuous(world.features(0));
  const gb::Mat15 info = prior ? *prior : gb::Smoother::prior_information(p, x0.R_w_b);
  g->initialize(x0.t_ns, x0, info, f0);
  k->initialize(x0.t_ns, x0, info, f0);
  Worst w;
  for (int kf = 1; kf < keyframes; ++kf) {
    // The same inputs for both: the preintegration at golden's bias point.
    const gi::Preintegration pim = world.preintegrate(kf, imu, g->latest().bg, g->latest().ba);
    const auto features = continuous(world.features(kf));
    const gb::KeyframeReport& rg = g->add_keyframe(world.truth(kf).t_ns, pim, features);
    const gb::KeyframeReport& rk = k->add_keyframe(world.truth(kf).t_ns, pim, features);
    EXPECT_EQ(rk.window, rg.window) << "keyframe " << kf;
    EXPECT_EQ(rk.landmarks, rg.landmarks) << "keyframe " << kf;
    EXPECT_EQ(rk.vision_factors, rg.vision_factors) << "keyframe " << kf;
    EXPECT_EQ(rk.landmark_status, rg.landmark_status) << "keyframe " << kf;
    EXPECT_EQ(rk.marginalized, rg.marginalized) << "keyframe " << kf;
    EXPECT_EQ(rk.damping_retries, rg.damping_retries) << "keyframe " << kf;
    EXPECT_EQ(rk.reset, rg.reset) << "keyframe " << kf;
    EXPECT_EQ(rk.iterations, rg.iterations) << "keyframe " << kf;
    EXPECT_EQ(rk.cholesky.status, rg.cholesky.status) << "keyframe " << kf;
    EXPECT_EQ(rk.messages.size(), rg.messages.size()) << "keyframe " << kf;
    for (std::size_t m = 0; m < std::min(rk.messages.size(), rg.messages.size()); ++m) {
      // Numbers in the messages (pivot ratios, step sizes) may differ in the
      // last digits; the words and the decision may not.
      const auto words = [](const std::string& s) {
        return s.substr(0, s.find_first_of("0123456789"));
      };
      EXPECT_EQ(words(rk.messages[m]), words(rg.messages[m])) << "keyframe " << kf;
    }
    EXPECT_NEAR(rk.initial_cost, rg.initial_cost, kTol * std::abs(rg.initial_cost))
        << "keyframe " << kf;
    EXPECT_EQ(k->first_id(), g->first_id()) << "keyframe " << kf;
    const auto& sg = g->states();
    const auto& sk = k->states();
    EXPECT_EQ(sk.size(), sg.size()) << "keyframe " << kf;
    for (std::size_t s = 0; s < std::min(sg.size(), sk.size()); ++s) {
      EXPECT_EQ(sk[s].t_ns, sg[s].t_ns);
      w.state = std::max(w.state, state_error(sk[s], sg[s]));
      w.position = std::max(w.position, (sk[s].p_w_b - sg[s].p_w_b).norm());
    }
    expect_same_points(g->take_finished_points(), k->take_finished_points(), w, "finished points");
    ++w.keyframes;
    w.marginalized += rg.marginalized;
    w.damped += rg.damping_retries > 0;
    w.resets += rg.reset;
    w.messages += static_cast<int>(rg.messages.size());
  }
  expect_same_points(g->active_points(), k->active_points(), w, "active points");
  EXPECT_EQ(k->stats().calls, static_cast<std::uint64_t>(keyframes - 1));
  EXPECT_LE(w.state, kTol);
  EXPECT_LE(w.position, kPosTol);
  EXPECT_LE(w.points, kTol);
  std::printf(
      "%d keyframes (%d marginalizations, %d damped, %d resets, %d messages): worst state relative "
      "error "
      "%.1e, largest position difference %.1e m, map points %.1e relative\n",
      w.keyframes, w.marginalized, w.damped, w.resets, w.messages, w.state, w.position, w.points);
  return w;
}

gb::test::SimOptions noisy(bool stereo, int track_length) {
  gb::test::SimOptions o;
  o.stereo = stereo;
  o.gyro_noise = 2e-3;
  o.accel_noise = 2e-2;
  o.bg = gb::Vec3(0.004, -0.003, 0.002);
  o.ba = gb::Vec3(0.05, -0.04, 0.03);
  o.track_length = track_length;
  return o;
}

TEST(BeStage, StereoCsimMatchesGoldenKeyframeByKeyframe) {
  // Tracks of 14 keyframes: longer than the track age (10), so golden drops
  // their oldest observations and the track memory rows change.
  const Worst w = run_both(noisy(true, 14), gb::BeParams{}, 32);
  EXPECT_EQ(w.marginalized, 12);
}

TEST(BeStage, MonoCsimMatchesGoldenKeyframeByKeyframe) {
  const Worst w = run_both(noisy(false, 8), gb::BeParams{}, 28);
  EXPECT_EQ(w.marginalized, 8);
}

TEST(BeStage, DampingAsGolden) {
  // No prior on position and yaw: H is singular along the gauge directions.
  gb::test::SimOptions o;
  gb::BeParams p;
  gb::Mat15 prior = gb::Smoother::prior_information(p, gb::test::SimWorld(o).truth(0).R_w_b);
  prior.block<3, 3>(gb::kPos, gb::kPos).setZero();
  prior.block<3, 3>(gb::kRot, gb::kRot).setZero();
  const Worst w = run_both(o, p, 8, &prior);
  EXPECT_GT(w.damped, 0) << "the case must exercise damping";
}

TEST(BeStage, ResetAsGolden) {
  gb::test::SimOptions o;
  gb::BeParams p;
  p.damping_retries = 0;  // the singular H cannot be solved: reset
  const gb::Mat15 prior = gb::Mat15::Zero();
  const Worst w = run_both(o, p, 8, &prior);
  EXPECT_GT(w.resets, 0) << "the case must exercise the reset";
}

TEST(BeStage, SizesBeyondTheTopsAreRefused) {
  gb::BeParams p;
  p.horizon = 25;
  try {
    stages::make_be_csim(p, gb::VisionCamera{}, true);
    FAIL() << "a horizon of 25 was accepted";
  } catch (const stages::StageError& e) {
    EXPECT_NE(std::string(e.what()).find("be.horizon"), std::string::npos) << e.what();
  }
  p = gb::BeParams{};
  p.max_track_age = 12;
  EXPECT_THROW(stages::make_be_csim(p, gb::VisionCamera{}, true), stages::StageError);
}

// Samples at 200 Hz with +-0.4 ms jitter, values representable in float.
std::vector<ImuSample> float_samples(int n, std::uint32_t seed, std::int64_t t0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ImuSample> s;
  for (int k = 0; k < n; ++k) {
    ImuSample x;
    x.t_ns = t0 + 5'000'000LL * k + static_cast<std::int64_t>(400'000 * u(rng));
    for (int c = 0; c < 3; ++c) {
      x.gyro[c] = static_cast<float>(1.5 * u(rng));
      x.accel[c] = static_cast<float>((c == 2 ? 9.81 : 0.0) + 3.0 * u(rng));
    }
    s.push_back(x);
  }
  return s;
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

double preint_error(const gi::Preintegration& k, const gi::Preintegration& g) {
  EXPECT_EQ(k.steps(), g.steps());
  return std::max({rel(k.delta_R(), g.delta_R()), rel(k.delta_v(), g.delta_v()),
                   rel(k.delta_p(), g.delta_p()), std::abs(k.delta_t() - g.delta_t()) / g.delta_t(),
                   rel(k.dR_dbg(), g.dR_dbg()), rel(k.dv_dbg(), g.dv_dbg()),
                   rel(k.dv_dba(), g.dv_dba()), rel(k.dp_dbg(), g.dp_dbg()),
                   rel(k.dp_dba(), g.dp_dba()), rel(k.covariance(), g.covariance()),
                   rel(k.covariance15(), g.covariance15()), rel(k.bias_gyro(), g.bias_gyro()),
                   rel(k.bias_accel(), g.bias_accel())});
}

TEST(IfeStage, CsimMatchesGoldenFrameByFrame) {
  gi::ImuParams p;
  const auto g = gi::golden_preintegration(p);
  const auto k = stages::make_ife_csim(p);
  double worst = 0;
  int reads = 0;
  for (int interval = 0; interval < 3; ++interval) {
    const std::int64_t t0 = 1'000'000'000LL + interval * 200'000'000LL;
    const auto s = float_samples(50, 17u + static_cast<std::uint32_t>(interval), t0 - 20'000'000LL);
    const gi::Vec3 bg(0.01 * interval, -0.02, 0.003), ba(0.1, 0.05 * interval, -0.2);
    g->reset(bg, ba);
    k->reset(bg, ba);
    // Four frames of 50 ms (frame times between samples), 10 ms of offset.
    for (int f = 0; f < 4; ++f) {
      const std::int64_t a = t0 + 50'000'000LL * f + 1'234'567LL, b = a + 50'000'000LL;
      g->integrate(s, a, b);
      k->integrate(s, a, b);
      worst = std::max(worst, preint_error(k->current(), g->current()));
      ++reads;
    }
    worst = std::max(worst, preint_error(k->keyframe(), g->keyframe()));
    EXPECT_GT(k->keyframe().steps(), 40);
  }
  // The adapter hands the top golden's rates at every piece boundary in the
  // top's float inputs; at a frame time they are interpolated, so rounded to
  // float (relative 6e-8) over the two pieces around it: measured 3.6e-9.
  constexpr double kIfeTol = 1e-8;
  EXPECT_LE(worst, kIfeTol);
  EXPECT_EQ(k->stats().calls, static_cast<std::uint64_t>(reads))
      << "one top call per read after new samples";
  std::printf("ife=csim: %d reads over 3 keyframe intervals, worst relative error %.1e\n", reads,
              worst);
}

TEST(IfeStage, ResetWithoutSamplesIsTheBiasPoint) {
  gi::ImuParams p;
  const auto k = stages::make_ife_csim(p);
  k->reset(gi::Vec3(0.1, 0.2, 0.3), gi::Vec3(-1, -2, -3));
  EXPECT_EQ(k->keyframe().steps(), 0);
  EXPECT_EQ(k->keyframe().bias_gyro(), gi::Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(k->keyframe().delta_R(), gi::Mat3::Identity());
}

TEST(BackEndSelection, ConfigAndErrors) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("navion_be_stages_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = [&](const std::string& text) {
    const auto path = dir / "vio.yaml";
    std::ofstream(path) << text;
    return path.string();
  };
  const golden::vio::VioConfig c =
      golden::vio::load_vio_config(file("stages: {ife: csim, be: csim}\n"));
  EXPECT_EQ(c.stages.ife, "csim");
  EXPECT_EQ(c.stages.be, "csim");
  const golden::vio::PipelineStages ps = stages::make_pipeline_stages(c.stages);
  EXPECT_TRUE(ps.ife && ps.be) << "csim factories for ife and be";
  EXPECT_FALSE(ps.vfe) << "the VFE stays golden";
  try {
    golden::vio::load_vio_config(file("stages:\n  be: verilog\n"));
    FAIL() << "be: verilog accepted";
  } catch (const golden::ParamError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("stages.be"), std::string::npos) << m;
    EXPECT_NE(m.find("verilog"), std::string::npos) << m;
  }
  std::filesystem::remove_all(dir);

  golden::vio::StageSelection s;
  EXPECT_THROW(s.set("be", "fpga"), std::invalid_argument);
  s.set_from_assignment("be=rtl");
#if defined(NAVION_STAGES_RTL_BE)
  EXPECT_TRUE(stages::available("be", "rtl"));
  EXPECT_TRUE(stages::make_pipeline_stages(s).be) << "an rtl factory for be";
#else
  EXPECT_FALSE(stages::available("be", "rtl"));
  try {
    stages::make_pipeline_stages(s);
    FAIL() << "be=rtl accepted";
  } catch (const stages::StageError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "stage be=rtl: this navion was built without the BE tops' RTL models"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("-DNAVION_BE_WINDOW_RTL=ON"), std::string::npos)
        << e.what();
  }
#endif
  EXPECT_TRUE(stages::available("be", "csim"));
  EXPECT_TRUE(stages::available("ife", "csim"));
}

}  // namespace
