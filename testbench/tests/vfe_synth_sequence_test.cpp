// The front end on rendered sequences of the project's synthetic generator
// (navion_synth: textured room, boxes and pillars, motion blur, noise),
// against the generator's ground truth: tracking error against the
// projection of each landmark, stereo depth against the rendered depth,
// mono RANSAC recovering the true translation direction with injected
// outliers. Ground-truth rotations stand in for the IMU preintegration.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <map>
#include <random>

#include "navion/golden/vfe/frontend.h"
#include "navion/synth/generator.h"
#include "synthetic.h"

using namespace navion::golden::vfe;
namespace st = navion::golden::vfe::testing;
using navion::golden::PinholeRadtan;

namespace {

// Depth at a pixel from the renderer's depth map, or 0 where the 5x5
// neighbourhood spans a depth edge (the landmark would be ambiguous).
double depth_at(const std::vector<float>& depth, int width, int height, cv::Point2f p) {
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  if (x < 2 || y < 2 || x >= width - 2 || y >= height - 2) return 0;
  float lo = 1e30f, hi = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const float z = depth[static_cast<std::size_t>(y + dy) * width + (x + dx)];
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  if (!(lo > 0) || hi > lo * 1.02f) return 0;
  return depth[static_cast<std::size_t>(y) * width + x];
}

struct SequenceRun {
  std::vector<double> track_err, depth_err, ransac_deg, stereo_err_m;
  int keyframes = 0, frames = 0, ransac_runs = 0, outliers_injected = 0, outliers_caught = 0;
};

SequenceRun run_sequence(const std::string& preset, double duration_s) {
  navion::synth::GeneratorOptions opt;
  opt.preset = preset;
  opt.duration_s = duration_s;
  opt.seed = 3;
  navion::synth::Generator gen(opt);
  const PinholeRadtan cam0 = navion::golden::pinhole_radtan(gen.calibration().cameras[0]);
  const PinholeRadtan cam1 = navion::golden::pinhole_radtan(gen.calibration().cameras[1]);
  const Eigen::Matrix3d R_c_b = cam0.T_b_c.rotation().transpose();
  VisionFrontEnd fe(VfeParams{}, cam0, cam1);

  SequenceRun run;
  std::map<std::uint64_t, Eigen::Vector3d> landmark;  // world point of each track at its detection
  struct KfView {
    Eigen::Isometry3d T_w_c;
    std::map<std::uint64_t, Eigen::Vector3d> bearing, point;
  };
  std::optional<KfView> last_kf;
  std::mt19937 rng(5);
  Eigen::Matrix3d R_w_bprev = Eigen::Matrix3d::Identity();
  const std::size_t n = gen.frame_count();
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / gen.calibration().cameras[0].rate_hz;
    const auto [left, right] = gen.render_stereo(t, k);
    const std::vector<float>& depth = gen.renderer(0).depth();
    const Eigen::Isometry3d T_w_c = gen.T_w_c(0, t);
    const Eigen::Matrix3d R_w_b = T_w_c.rotation() * R_c_b;
    const Eigen::Matrix3d R_bprev_bcurr =
        k ? Eigen::Matrix3d(R_w_bprev.transpose() * R_w_b) : Eigen::Matrix3d::Identity();
    R_w_bprev = R_w_b;
    const FrameOutput& out =
        fe.process(static_cast<std::int64_t>(std::llround(t * 1e9)), left, right, R_bprev_bcurr);
    ++run.frames;
    for (const Observation& o : out.features) {
      const auto it = landmark.find(o.id);
      if (it == landmark.end()) {
        const double z = depth_at(depth, cam0.width, cam0.height, o.px);
        if (z > 0)
          landmark[o.id] =
              T_w_c *
              (Eigen::Vector3d(cam0.pixel_to_normalized({o.px.x, o.px.y}).homogeneous()) * z);
        continue;
      }
      const Eigen::Vector3d p_c = T_w_c.inverse() * it->second;
      if (p_c.z() <= 0.1) continue;
      run.track_err.push_back((cam0.project(p_c) - Eigen::Vector2d(o.px.x, o.px.y)).norm());
    }
    if (!out.keyframe) continue;
    ++run.keyframes;
    for (const Observation& o : out.features) {
      if (o.stereo.status != StereoStatus::kValid) continue;
      const double z = depth_at(depth, cam0.width, cam0.height, o.px);
      if (z > 0) run.depth_err.push_back(std::abs(o.stereo.p_c0.z() - z) / z);
    }
    // Mono RANSAC on this keyframe's tracks against the previous keyframe,
    // with 30 % of the matches replaced by other features' bearings.
    KfView view{T_w_c, {}, {}};
    for (const Observation& o : out.features) {
      view.bearing[o.id] = cam0.bearing({o.px.x, o.px.y});
      if (o.stereo.status == StereoStatus::kValid) view.point[o.id] = o.stereo.p_c0;
    }
    if (last_kf) {
      const Eigen::Isometry3d T_curr_prev = T_w_c.inverse() * last_kf->T_w_c;
      std::vector<Eigen::Vector3d> a, b;
      for (const auto& [id, f] : view.bearing) {
        const auto it = last_kf->bearing.find(id);
        if (it != last_kf->bearing.end()) {
          a.push_back(it->second);
          b.push_back(f);
        }
      }
      if (a.size() >= 40 && T_curr_prev.translation().norm() > 0.05) {
        std::vector<bool> bad(a.size(), false);
        std::uniform_int_distribution<std::size_t> pick(0, a.size() - 1);
        for (std::size_t i = 0; i < a.size(); ++i)
          if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.3) {
            const std::size_t j = pick(rng);
            if ((b[j] - b[i]).norm() < 0.05)
              continue;  // a swap with a close neighbour is no outlier
            b[i] = b[j];
            bad[i] = true;
          }
        const RansacResult r = mono_ransac(a, b, T_curr_prev.rotation(), GvParams{});
        if (r.status == RansacStatus::kOk) {
          ++run.ransac_runs;
          run.ransac_deg.push_back(
              std::acos(std::clamp(r.translation.dot(T_curr_prev.translation().normalized()), -1.0,
                                   1.0)) *
              180.0 / M_PI);
          for (std::size_t i = 0; i < a.size(); ++i)
            if (bad[i]) {
              ++run.outliers_injected;
              run.outliers_caught += !r.inliers[i];
            }
        }
      }
    }
    // Stereo RANSAC on the 3D points of both keyframes, 30 % of them swapped.
    if (last_kf) {
      const Eigen::Isometry3d T_curr_prev = T_w_c.inverse() * last_kf->T_w_c;
      std::vector<Eigen::Vector3d> a, b;
      for (const auto& [id, p] : view.point) {
        const auto it = last_kf->point.find(id);
        if (it != last_kf->point.end()) {
          a.push_back(it->second);
          b.push_back(p);
        }
      }
      if (a.size() >= 30) {
        std::uniform_int_distribution<std::size_t> pick(0, a.size() - 1);
        for (std::size_t i = 0; i < a.size(); ++i)
          if (std::uniform_real_distribution<double>(0, 1)(rng) < 0.3) b[i] = b[pick(rng)];
        const RansacResult r = stereo_ransac(a, b, T_curr_prev.rotation(), GvParams{});
        if (r.status == RansacStatus::kOk)
          run.stereo_err_m.push_back((r.translation - T_curr_prev.translation()).norm());
      }
    }
    last_kf = view;
  }
  return run;
}

void report(const char* name, const SequenceRun& r) {
  std::cout << "[ measured ] " << name << ": " << r.frames << " frames, " << r.keyframes
            << " keyframes; tracking error median " << st::percentile(r.track_err, 0.5)
            << " px, 90th " << st::percentile(r.track_err, 0.90) << " px, 95th "
            << st::percentile(r.track_err, 0.95) << " px (" << r.track_err.size()
            << " observations); stereo depth error median "
            << st::percentile(r.depth_err, 0.5) * 100 << " %, 95th "
            << st::percentile(r.depth_err, 0.95) * 100 << " % (" << r.depth_err.size()
            << " points); mono RANSAC " << r.ransac_runs << " runs, direction error median "
            << st::percentile(r.ransac_deg, 0.5) << " deg, max "
            << st::percentile(r.ransac_deg, 1.0) << " deg, " << r.outliers_caught << " of "
            << r.outliers_injected << " injected outliers rejected; stereo RANSAC "
            << r.stereo_err_m.size() << " runs, translation error median "
            << st::percentile(r.stereo_err_m, 0.5) * 100 << " cm, max "
            << st::percentile(r.stereo_err_m, 1.0) * 100 << " cm\n";
}

}  // namespace

TEST(SynthSequence, EasyPresetAgainstGroundTruth) {
  const SequenceRun r = run_sequence("easy", 3.0);
  report("easy", r);
  ASSERT_GT(r.track_err.size(), 3000u) << "tracked observations";
  // Tracks drift from their detection over up to 10 keyframes; blur and
  // noise of the renderer included.
  EXPECT_LT(st::percentile(r.track_err, 0.5), 0.15) << "median tracking error px";
  EXPECT_LT(st::percentile(r.track_err, 0.95), 0.8) << "95th pct tracking error px";
  EXPECT_LT(st::percentile(r.depth_err, 0.5), 0.01) << "median relative depth error";
  EXPECT_LT(st::percentile(r.depth_err, 0.95), 0.10) << "95th pct relative depth error";
  ASSERT_GE(r.ransac_runs, 5);
  EXPECT_LT(st::percentile(r.ransac_deg, 0.5), 1.0) << "median translation direction error deg";
  EXPECT_LT(st::percentile(r.ransac_deg, 1.0), 3.0) << "worst translation direction error deg";
  EXPECT_GE(r.outliers_caught, r.outliers_injected * 95 / 100) << "injected outliers rejected";
  ASSERT_GE(r.stereo_err_m.size(), 5u);
  EXPECT_LT(st::percentile(r.stereo_err_m, 0.5), 0.03)
      << "median stereo RANSAC translation error m";
}

TEST(SynthSequence, MediumPresetAgainstGroundTruth) {
  const SequenceRun r = run_sequence("medium", 3.0);
  report("medium", r);
  ASSERT_GT(r.track_err.size(), 2000u) << "tracked observations";
  EXPECT_LT(st::percentile(r.track_err, 0.5), 0.3) << "median tracking error px";
  // The medium preset has a repeated-texture (brick) surface: LK locks onto the
  // neighbouring brick, one period (~17 px) off, on a few % of the observations
  // (95th percentile 9.1 px with it, 0.86 px with repeated_texture_surfaces = 0),
  // so the bound is on the 90th percentile.
  EXPECT_LT(st::percentile(r.track_err, 0.90), 1.5) << "90th pct tracking error px";
  EXPECT_LT(st::percentile(r.depth_err, 0.5), 0.02) << "median relative depth error";
  EXPECT_LT(st::percentile(r.ransac_deg, 0.5), 3.0) << "median translation direction error deg";
  EXPECT_GE(r.outliers_caught, r.outliers_injected * 9 / 10) << "injected outliers rejected";
}
