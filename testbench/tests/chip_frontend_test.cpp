// The chip's front end (navion_chip_vfe_top in C simulation) against the
// stage pipeline it replaces: golden's VisionFrontEnd with every VFE stage
// in C simulation (--vfe csim), both configured from the same register
// words (chip::chip_run: the configuration and calibration decoded from
// them, the host's rectification rounded as the RECT registers hold it), on
// a synthetic easy sequence (4 s, 80 frames, 20 keyframes).
//  - Front end alone, fed the ground-truth rotations: every output of every
//    frame must be bit-identical (keyframe decisions, RANSAC results, track
//    ids, positions, normalized coordinates, ages, stereo matches and 3D
//    points): the chip's point geometry is binary64 in golden's order and
//    its kernels are the stages' kernels.
//  - The whole VIO (IFE and BE in C simulation in both): the same keyframes
//    and the keyframe trajectory within 1e-9 m.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "navion/chip/chip_frontend.h"
#include "navion/dataset/reader.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/run_vio.h"
#include "navion/stages/registry.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;
namespace gv = golden::vfe;

constexpr double kDuration = 4.0;

struct TestRun {
  dataset::Sequence seq;
  chip::RegisterWords words{};
  golden::vio::VioConfig config;
};

TestRun make_setup(const std::filesystem::path& dir) {
  synth::GeneratorOptions o;
  o.preset = "easy";
  o.duration_s = kDuration;
  o.seed = 5;
  synth::Generator(o).write(dir);
  TestRun s{dataset::read_sequence(dir), {}, {}};
  const chip::ChipRun run = chip::chip_run(golden::vio::VioConfig{}, s.seq.calibration);
  s.words = run.words;
  s.config = run.settings.config;
  s.seq.calibration = run.settings.calibration;
  return s;
}

// Body rotation from the previous frame to this one from the ground truth
// (the nearest state to each time stamp).
Eigen::Matrix3d gt_rotation(const dataset::Sequence& seq, std::int64_t t0, std::int64_t t1) {
  const auto at = [&](std::int64_t t) {
    const auto it = std::lower_bound(
        seq.ground_truth.begin(), seq.ground_truth.end(), t,
        [](const dataset::GroundTruthState& g, std::int64_t v) { return g.timestamp_ns < v; });
    return (it == seq.ground_truth.end() ? seq.ground_truth.back() : *it).q_w_b;
  };
  return (at(t0).conjugate() * at(t1)).toRotationMatrix();
}

TEST(ChipFrontEnd, MatchesTheCsimStagePipeline) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("navion_chip_frontend_" + std::to_string(::getpid()));
  const TestRun s = make_setup(dir);
  golden::vio::VioConfig cfg = s.config;
  cfg.stages.set_vfe("csim");
  const golden::PinholeRadtan left =
      golden::vio::camera_from_calibration(s.seq.calibration.cameras[0], s.seq.calibration.imu);
  const golden::PinholeRadtan right =
      golden::vio::camera_from_calibration(s.seq.calibration.cameras[1], s.seq.calibration.imu);
  gv::VisionFrontEnd stages(cfg.vfe, left, right, stages::make_vfe_stages(cfg.stages));
  const auto chip = chip::make_chip_frontend(cfg.vfe, left, right, s.words);

  std::size_t frames = 0, keyframes = 0, features = 0, differ = 0, frames_differ = 0;
  double worst_px = 0, worst_p = 0;
  for (std::size_t i = 0; i < s.seq.frames.size(); ++i) {
    const std::int64_t t = s.seq.frames[i].timestamp_ns;
    const Eigen::Matrix3d R = i == 0 ? Eigen::Matrix3d::Identity()
                                     : gt_rotation(s.seq, s.seq.frames[i - 1].timestamp_ns, t);
    const cv::Mat l = s.seq.left(i), r = s.seq.right(i);
    const gv::FrameOutput a = stages.process(t, l, r, R);
    const gv::FrameOutput& b = chip->process(t, l, r, R);
    ++frames;
    keyframes += a.keyframe;
    ASSERT_EQ(a.keyframe, b.keyframe) << "frame " << i << ": keyframe decision";
    bool same = a.features.size() == b.features.size() && a.tracked == b.tracked &&
                a.mono.status == b.mono.status && a.mono.inlier_count == b.mono.inlier_count &&
                a.stereo.status == b.stereo.status &&
                a.stereo.inlier_count == b.stereo.inlier_count && a.detected == b.detected;
    for (std::size_t k = 0; k < std::min(a.features.size(), b.features.size()); ++k) {
      const gv::Observation &f = a.features[k], &g = b.features[k];
      ++features;
      const bool d = f.id != g.id || f.px != g.px || f.xn != g.xn || f.age != g.age ||
                     f.stereo.status != g.stereo.status ||
                     f.stereo.left_rect != g.stereo.left_rect ||
                     f.stereo.disparity != g.stereo.disparity || f.stereo.p_c0 != g.stereo.p_c0;
      if (d) {
        ++differ;
        if (f.id == g.id) {
          worst_px = std::max(worst_px, static_cast<double>(cv::norm(f.px - g.px)));
          worst_p = std::max(worst_p, (f.stereo.p_c0 - g.stereo.p_c0).norm());
        }
        if (differ <= 5)
          std::printf(
              "frame %zu feature %zu: id %llu/%llu px (%.4f %.4f)/(%.4f %.4f) stereo %d/%d "
              "left_rect (%.9f %.9f)/(%.9f %.9f) disparity %.6f/%.6f\n",
              i, k, static_cast<unsigned long long>(f.id), static_cast<unsigned long long>(g.id),
              f.px.x, f.px.y, g.px.x, g.px.y, static_cast<int>(f.stereo.status),
              static_cast<int>(g.stereo.status), f.stereo.left_rect.x(), f.stereo.left_rect.y(),
              g.stereo.left_rect.x(), g.stereo.left_rect.y(), f.stereo.disparity,
              g.stereo.disparity);
      }
      same = same && !d;
    }
    frames_differ += !same;
  }
  std::filesystem::remove_all(dir);
  std::printf(
      "chip front end vs csim stages: %zu frames (%zu keyframes), %zu features compared, "
      "%zu differ (%.3f %%), %zu frames with a difference; largest position difference "
      "%.4f px, 3D point %.3g m\n",
      frames, keyframes, features, differ, 100.0 * differ / std::max<std::size_t>(1, features),
      frames_differ, worst_px, worst_p);
  EXPECT_GT(keyframes, 5u);
  EXPECT_GT(features, 5000u);
  EXPECT_EQ(differ, 0u) << "features that differ";
  EXPECT_EQ(frames_differ, 0u) << "frames with a difference";
}

TEST(ChipFrontEnd, WholeVioMatchesTheCsimStagePipeline) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("navion_chip_frontend_vio_" + std::to_string(::getpid()));
  const TestRun s = make_setup(dir);
  golden::vio::VioConfig cfg = s.config;
  cfg.stages.set_vfe("csim");
  cfg.stages.ife = "csim";
  cfg.stages.be = "csim";
  const golden::vio::VioResult a =
      run::run_vio(s.seq, cfg, {}, stages::make_pipeline_stages(cfg.stages));
  golden::vio::PipelineStages chip_stages = stages::make_pipeline_stages(cfg.stages);
  chip_stages.frontend = chip::chip_frontend_factory(s.words);
  const golden::vio::VioResult b = run::run_vio(s.seq, cfg, {}, chip_stages);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(a.keyframes.size(), b.keyframes.size());
  ASSERT_GT(a.keyframes.size(), 5u);
  double worst = 0;
  for (std::size_t k = 0; k < a.keyframes.size(); ++k) {
    EXPECT_EQ(a.keyframes[k].t_ns, b.keyframes[k].t_ns) << "keyframe " << k;
    worst = std::max(worst, (a.keyframes[k].p - b.keyframes[k].p).norm());
  }
  std::printf(
      "whole VIO: %zu keyframes, %zu tracking poses; largest keyframe position difference "
      "%.3g m\n",
      a.keyframes.size(), a.tracking.size(), worst);
  EXPECT_LE(worst, 1e-9);
  EXPECT_EQ(a.tracking.size(), b.tracking.size());
  EXPECT_EQ(a.map.size(), b.map.size());
}

}  // namespace
