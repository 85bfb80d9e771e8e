// The oracle stages (testbench/oracle) against the generator's own geometry:
//  - ft=oracle: every tracked position within 4 sigma (per axis) of the
//    projection, by the generator's camera, of the scene point its pixel saw
//    when the track started; the measured noise standard deviation within
//    10 % of sigma; a lost track is outside the image, behind or occluded;
//  - sm=oracle: the stereo point is the scene point (1e-6 m), its right pixel
//    the rectified right projection of that point (1e-3 px);
//  - imu=oracle: equal to the generator's IMU with noise and biases off, and
//    to central differences of the motion's poses (1e-5 rad/s, 1e-4 m/s^2),
//    for the presets' flights and for the spline through given poses;
//  - an oracle on a sequence without its generator is a StageError naming
//    the stage and the dataset.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/oracle/oracle.h"
#include "navion/oracle/synthetic_truth.h"
#include "navion/stages/registry.h"
#include "navion/synth/imu_model.h"

namespace {

using namespace navion;
using oracle::SyntheticTruth;

synth::GeneratorOptions options(const std::string& preset, double duration) {
  synth::GeneratorOptions o;
  o.preset = preset;
  o.duration_s = duration;
  o.seed = 1;
  return o;
}

constexpr std::int64_t kFrameNs = 50'000'000;  // 20 Hz

TEST(OracleTrack, FollowsTheGeneratorsProjectionsWithinFourSigma) {
  const auto truth = std::make_shared<SyntheticTruth>(options("difficult", 8.0),
                                                      std::vector<dataset::GroundTruthState>{});
  const Calibration& cal = truth->generator().calibration();
  const golden::PinholeRadtan left = golden::vio::camera_from_calibration(cal.cameras[0], cal.imu);
  const golden::PinholeRadtan right = golden::vio::camera_from_calibration(cal.cameras[1], cal.imu);
  golden::vfe::VfeParams params;
  const golden::vfe::StageContext ctx{params, left, right, nullptr};
  oracle::OracleOptions oo;
  oo.pixel_sigma = 0.5;
  const auto ft = oracle::make_ft_oracle(truth, ctx, oo);
  const double border = 0.5 * (params.ft.window - 1);

  // Features on a grid at the first frame of the flight (t = 6 s, moving).
  const std::int64_t t0 = truth->start_ns() + 120 * kFrameNs;
  std::vector<cv::Point2f> prev;
  std::vector<Eigen::Vector3d> point;
  for (int y = 40; y < 480; y += 40)
    for (int x = 40; x < 752; x += 40) {
      const auto p = truth->ray_cast_pixel(0, t0, {x, y});
      if (!p) continue;
      prev.emplace_back(static_cast<float>(x), static_cast<float>(y));
      point.push_back(*p);
    }
  ASSERT_GT(prev.size(), 150u);
  const cv::Mat frame;
  ft->set_frame_time(t0);
  ft->new_frame(frame);
  double sq = 0;
  int samples = 0, beyond = 0, lost = 0;
  double worst = 0;
  for (int k = 1; k <= 20; ++k) {
    const std::int64_t t = t0 + k * kFrameNs;
    ft->set_frame_time(t);
    ft->new_frame(frame);
    std::vector<cv::Point2f> next = prev;
    std::vector<golden::vfe::TrackInfo> info(prev.size());
    ft->track(prev, next, info);
    std::vector<cv::Point2f> kept;
    std::vector<Eigen::Vector3d> kept_point;
    const Eigen::Isometry3d T_c_w = truth->T_w_c(0, t).inverse();
    for (std::size_t i = 0; i < prev.size(); ++i) {
      const Eigen::Vector3d p_c = T_c_w * point[i];
      const Eigen::Vector2d ref = truth->camera(0).project(p_c);
      const bool inside = p_c.z() > 0 && ref.x() >= border && ref.y() >= border &&
                          ref.x() <= 751 - border && ref.y() <= 479 - border;
      if (info[i].status != golden::vfe::TrackStatus::kTracked) {
        Eigen::Vector2d px;
        EXPECT_NE(truth->visible(0, t, point[i], border, px), SyntheticTruth::Visibility::kVisible)
            << "track " << i << " lost at frame " << k << " though visible at " << ref.transpose();
        ++lost;
        continue;
      }
      EXPECT_TRUE(inside) << "track " << i << " kept at " << ref.transpose() << ", outside";
      const Eigen::Vector2d d(next[i].x - ref.x(), next[i].y - ref.y());
      sq += d.squaredNorm();
      samples += 2;
      worst = std::max(worst, d.cwiseAbs().maxCoeff());
      beyond += (d.cwiseAbs().array() > 4 * oo.pixel_sigma).count();
      kept.push_back(next[i]);
      kept_point.push_back(point[i]);
    }
    prev = kept;
    point = kept_point;
  }
  const double sigma = std::sqrt(sq / samples);
  std::printf(
      "[ measured ] %d axis samples, noise std %.4f px (sigma %.2f), worst %.3f px, "
      "%d beyond 4 sigma, %d tracks lost\n",
      samples, sigma, oo.pixel_sigma, worst, beyond, lost);
  EXPECT_GT(samples, 2000);
  EXPECT_EQ(beyond, 0) << "worst " << worst << " px";
  EXPECT_NEAR(sigma, oo.pixel_sigma, 0.1 * oo.pixel_sigma);
}

TEST(OracleMatch, GivesTheTrueStereoPoint) {
  const auto truth = std::make_shared<SyntheticTruth>(options("medium", 8.0),
                                                      std::vector<dataset::GroundTruthState>{});
  const Calibration& cal = truth->generator().calibration();
  const golden::PinholeRadtan left = golden::vio::camera_from_calibration(cal.cameras[0], cal.imu);
  const golden::PinholeRadtan right = golden::vio::camera_from_calibration(cal.cameras[1], cal.imu);
  golden::vfe::VfeParams params;
  const golden::vfe::StereoRectifier rect(left, right, params.ur);
  const golden::vfe::StageContext ctx{params, left, right, &rect};
  const auto sm = oracle::make_sm_oracle(truth, ctx);
  const std::int64_t t = truth->start_ns() + 100 * kFrameNs;
  sm->set_frame_time(t);
  const cv::Mat pair(480, 752, CV_8UC1, cv::Scalar(0));
  sm->set_pair(pair, pair);
  std::vector<Eigen::Vector2d> px;
  for (int y = 30; y < 480; y += 30)
    for (int x = 30; x < 752; x += 30) px.emplace_back(x, y);
  std::vector<golden::vfe::StereoPoint> out(px.size());
  sm->match(px, out);
  const Eigen::Isometry3d T_w_c0 = truth->T_w_c(0, t);
  const auto& r = rect.rectification();
  int valid = 0;
  double worst_m = 0, worst_px = 0;
  for (std::size_t i = 0; i < px.size(); ++i) {
    if (out[i].status != golden::vfe::StereoStatus::kValid) continue;
    ++valid;
    const Eigen::Vector3d ray = r.R_rl_c0.transpose() * r.K_left.inverse() * px[i].homogeneous();
    const auto p_w = truth->ray_cast(0, t, ray);
    ASSERT_TRUE(p_w);
    worst_m = std::max(worst_m, (T_w_c0 * out[i].p_c0 - *p_w).norm());
    Eigen::Vector2d right_raw;
    ASSERT_EQ(truth->visible(1, t, *p_w, 0.0, right_raw), SyntheticTruth::Visibility::kVisible);
    const Eigen::Vector2d right_rect = rect.rectify_right(right_raw);
    worst_px = std::max(worst_px, (right_rect - out[i].right_rect).norm());
  }
  std::printf("[ measured ] %d of %zu valid, worst point error %.3g m, right pixel %.3g px\n",
              valid, px.size(), worst_m, worst_px);
  EXPECT_GT(valid, static_cast<int>(px.size() / 2));
  EXPECT_LT(worst_m, 1e-6);
  EXPECT_LT(worst_px, 1e-3);
}

// A flight through given poses (the generator's SplineTrajectory): a circle
// with a yaw swing, poses at 100 Hz.
synth::GeneratorOptions spline_options() {
  synth::GeneratorOptions o = options("easy", 6.0);
  const std::int64_t t0 = 1'403'636'579'763'555'584;
  for (int k = 0; k <= 800; ++k) {
    const double t = 0.01 * k;
    Pose p;
    p.t_ns = t0 + k * 10'000'000LL;
    p.p =
        Eigen::Vector3d(1.2 * std::cos(0.5 * t), 1.0 * std::sin(0.5 * t), 1.2 + 0.2 * std::sin(t));
    p.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.6 * std::sin(0.7 * t), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitY()));
    o.path.push_back(p);
  }
  o.path_source = "circle";
  return o;
}

// ideal_imu against the generator's IMU with noise and biases off (equal)
// and against central differences of the motion's poses.
void check_ideal_imu(const std::string& what, const synth::GeneratorOptions& o, double duration,
                     double ha) {
  const SyntheticTruth truth(o, {});
  const synth::Generator& g = truth.generator();
  const Calibration& cal = g.calibration();
  synth::ImuSynthOptions clean;
  clean.white_noise = false;
  clean.bias_walk = false;
  const synth::InertialStreams ref =
      synth::synthesize_inertial(g.trajectory(), cal.imu, g.start_ns(), duration, o.seed, clean);
  const synth::InertialStreams noisy = synth::synthesize_inertial(
      g.trajectory(), cal.imu, g.start_ns(), duration, o.seed, g.imu_options());
  const std::vector<ImuSample> ideal = oracle::ideal_imu(truth, noisy.imu);
  ASSERT_EQ(ideal.size(), ref.imu.size()) << what;
  double gyro_fd = 0, accel_fd = 0;
  // Steps: small for the rotation (pieces of the motion join with a jump in
  // angular acceleration, where a central difference errs by O(h)), larger
  // for the second difference of position (rounding grows as 1/h^2).
  const double hg = 1e-5;
  for (std::size_t i = 0; i < ideal.size(); ++i) {
    EXPECT_EQ(ideal[i], ref.imu[i]) << what << " sample " << i;
    const double t = truth.seconds(ideal[i].t_ns);
    if (t < ha || t > duration - ha) continue;
    const auto at = [&](double u) { return g.trajectory().at(u); };
    const synth::BodyState b = at(t);
    const Eigen::AngleAxisd d(at(t - hg).R_w_b.transpose() * at(t + hg).R_w_b);
    const Eigen::Vector3d omega = d.angle() * d.axis() / (2 * hg);
    const Eigen::Vector3d acc = (at(t + ha).p_w_b - 2 * b.p_w_b + at(t - ha).p_w_b) / (ha * ha);
    const Eigen::Vector3d f = b.R_w_b.transpose() * (acc + Eigen::Vector3d(0, 0, synth::kGravity));
    gyro_fd = std::max(gyro_fd, (omega - ideal[i].gyro).norm());
    accel_fd = std::max(accel_fd, (f - ideal[i].accel).norm());
  }
  std::printf(
      "[ measured ] %s: largest difference to central differences: gyro %.3g rad/s, "
      "accel %.3g m/s^2\n",
      what.c_str(), gyro_fd, accel_fd);
  EXPECT_LT(gyro_fd, 1e-5) << what;
  EXPECT_LT(accel_fd, 1e-4) << what;
}

TEST(OracleImu, EqualsTheMotionsDerivatives) {
  for (const char* preset : {"easy", "difficult"})
    check_ideal_imu(preset, options(preset, 10.0), 10.0, 1e-3);
  // The spline's acceleration has a jump in its derivative at every knot: a
  // smaller step for its second difference.
  const synth::GeneratorOptions o = spline_options();
  const SyntheticTruth spline(o, {});
  check_ideal_imu("spline through poses", o, spline.generator().duration(), 1e-4);
}

TEST(OracleStages, RefusedWithoutTheGeneratorsTruth) {
  golden::vio::StageSelection s;
  s.ft = "oracle";
  stages::OracleContext none;
  none.dataset = "/data/MH_01_easy";
  try {
    stages::make_pipeline_stages(s, &none);
    FAIL() << "ft=oracle without a truth was accepted";
  } catch (const stages::StageError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("stage ft=oracle"), std::string::npos) << m;
    EXPECT_NE(m.find("/data/MH_01_easy"), std::string::npos) << m;
  }
  golden::vio::StageSelection f;
  f.fd = "oracle";
  try {
    stages::make_pipeline_stages(f, &none);
    FAIL() << "fd=oracle was accepted";
  } catch (const stages::StageError& e) {
    EXPECT_NE(std::string(e.what()).find("stage fd=oracle: this stage has no oracle"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
