// The whole chip (navion_chip_top in C simulation: front end, IFE and BE
// on the chip, golden's initializer on the host; chip::run_chip) against
// the stage pipeline it replaces: golden VioPipeline with every VFE stage,
// the IFE and the BE in C simulation (--vfe csim --stage ife=csim --stage
// be=csim), both on the settings of the same register words
// (chip::chip_run), on a synthetic easy sequence (4 s, 80 frames).
//
// The sequence's IMU is rounded to binary32 first: the chip takes binary32
// words (the paper's IMU interface), while the stage pipeline's host
// computes the gyro rotation between frames (the front end's
// R_bprev_bcurr) from the samples as they are; rounded, both see the same
// samples. The rotation is then the IFE kernel's on the chip (its
// polynomial sin / cos) and golden's on the host, equal to about 1e-16
// rad; FT's starting points are those rotations' predictions rounded to
// float, so a rounding that flips would move one track (measured without
// the rounding on this sequence: none flips, poses within 5.5e-11 m).
//  - the same keyframes (time stamps), frame for frame the same tracking
//    poses, the same map size;
//  - keyframe, smoothed and tracking positions within 1e-9 m, orientations
//    within 1e-9 (quaternion components);
//  - the same messages (the chip's status words decoded on the host).
// Four runs: stereo (4 s), every step rejected (window resets, 1.5 s),
// mono (2 s) and stereo with the frames between IMU samples (2 s); about
// 35 s of one core in all.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "navion/chip/chip_pipeline.h"
#include "navion/dataset/reader.h"
#include "navion/run/run_vio.h"
#include "navion/stages/registry.h"
#include "navion/synth/generator.h"
#include "vio_result_compare.h"

namespace {

using namespace navion;

struct ChipSetup {
  dataset::Sequence seq;
  chip::RegisterWords words{};
  golden::vio::VioConfig config;
};

ChipSetup make_setup(const std::filesystem::path& dir, double duration,
                     const golden::vio::VioConfig& config = {}) {
  synth::GeneratorOptions o;
  o.preset = "easy";
  o.duration_s = duration;
  o.seed = 5;
  synth::Generator(o).write(dir);
  ChipSetup s{dataset::read_sequence(dir), {}, {}};
  for (ImuSample& m : s.seq.imu)
    for (int c = 0; c < 3; ++c) {
      m.gyro[c] = static_cast<float>(m.gyro[c]);
      m.accel[c] = static_cast<float>(m.accel[c]);
    }
  const chip::ChipRun run = chip::chip_run(config, s.seq.calibration);
  s.words = run.words;
  s.config = run.settings.config;
  s.seq.calibration = run.settings.calibration;
  return s;
}

// Both runs on the same settings; the checks of the file's header.
void expect_same_vio(const ChipSetup& s, std::size_t min_keyframes) {
  golden::vio::VioConfig cfg = s.config;
  // The chip's control has no stationarity detection yet (golden only).
  cfg.rest.detect = false;
  cfg.stages.set_vfe("csim");
  cfg.stages.ife = "csim";
  cfg.stages.be = "csim";
  const golden::vio::VioResult a =
      run::run_vio(s.seq, cfg, {}, stages::make_pipeline_stages(cfg.stages));
  const golden::vio::VioResult b = chip::run_chip(s.seq, cfg, s.words);

  ASSERT_GE(a.be_keyframes, min_keyframes);
  navion::test::expect_same_result(a, b, {1e-9, 1e-6});
}

std::filesystem::path temp_dir(const char* name) {
  return std::filesystem::temp_directory_path() /
         (std::string(name) + "_" + std::to_string(::getpid()));
}

TEST(ChipTop, WholeVioMatchesTheCsimStagePipeline) {
  const auto dir = temp_dir("navion_chip_top_test");
  const ChipSetup s = make_setup(dir, 4.0);
  expect_same_vio(s, 10);
  std::filesystem::remove_all(dir);
}

// Every step rejected as implausible (be.max_step_position at its least,
// 1e-6 m): the damping retries, their messages and a window reset with the
// looser prior at every keyframe, on the chip as in the stage pipeline.
TEST(ChipTop, ResetsMatchTheCsimStagePipeline) {
  const auto dir = temp_dir("navion_chip_top_reset_test");
  golden::vio::VioConfig c;
  c.be.max_step_position = 1e-6;
  c.be.damping_retries = 2;
  const ChipSetup s = make_setup(dir, 1.5, c);
  expect_same_vio(s, 3);
  std::filesystem::remove_all(dir);
}

// Monocular: the initialization from gravity, the back end's features f
// (xn, yn, 0), the mono landmarks.
TEST(ChipTop, MonoMatchesTheCsimStagePipeline) {
  const auto dir = temp_dir("navion_chip_top_mono_test");
  golden::vio::VioConfig c;
  c.vfe.keyframe.stereo = false;
  const ChipSetup s = make_setup(dir, 2.0, c);
  expect_same_vio(s, 5);
  std::filesystem::remove_all(dir);
}

// Frame times between IMU samples (every stamp moved 1.7 ms later; the
// generator's frames fall on samples): the IFE interpolates the rates at
// each frame's time, so the chip needs the first sample after it before the
// frame, as the stage pipeline has it (measured: with the samples only up
// to the frame sent, the chip holds the last one and 8 of the 9 keyframes
// differ, by up to 1.8 mm; with it, 4.2e-10 m).
TEST(ChipTop, FramesBetweenImuSamplesMatchTheCsimStagePipeline) {
  const auto dir = temp_dir("navion_chip_top_offset_test");
  ChipSetup s = make_setup(dir, 2.0);
  for (ImuSample& m : s.seq.imu) m.t_ns += 1'700'000;
  expect_same_vio(s, 5);
  std::filesystem::remove_all(dir);
}

}  // namespace
