// The whole chip's RTL (rtl_gen's Verilog of navion_chip_top, Verilated;
// built with -DNAVION_CHIP_RTL=ON) against its C simulation, both through
// chip::run_chip on the same register words and a synthetic easy stereo
// sequence: bit-identical outputs (every keyframe, smoothed and tracking
// pose, every map point, the messages, the counters), and the RTL's clock
// cycles per frame call. NAVION_CHIP_RTL_SECONDS sets the sequence's length
// (default 1.2 s: the rest window, the initialization and back-end
// keyframes); prints the cycles and the model's speed.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "navion/chip/chip_binding.h"
#include "navion/chip/chip_pipeline.h"
#include "navion/dataset/reader.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const Trajectory& a, const Trajectory& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].t_ns, b[k].t_ns) << what << " " << k;
    bool same = true;
    for (int c = 0; c < 3; ++c) same = same && same_bits(a[k].p[c], b[k].p[c]);
    for (int c = 0; c < 4; ++c) same = same && same_bits(a[k].q.coeffs()[c], b[k].q.coeffs()[c]);
    if (!same && differ++ < 3)
      ADD_FAILURE() << what << " " << k << ": C-sim p (" << a[k].p.transpose() << "), RTL p ("
                    << b[k].p.transpose() << ")";
  }
  EXPECT_EQ(differ, 0u) << what << ": poses not bit-identical";
  std::printf("%s: %zu poses, %zu differ\n", what, a.size(), differ);
}

TEST(ChipRtl, WholeChipRtlIsBitIdenticalToItsCsim) {
  const chip::ChipBinding* rtl = chip::chip_rtl_binding();
  ASSERT_NE(rtl, nullptr) << "this test is registered only where chip_top_rtl is built";
  const char* env = std::getenv("NAVION_CHIP_RTL_SECONDS");
  const double seconds = env ? std::atof(env) : 1.2;
  ASSERT_GT(seconds, 0.1) << "NAVION_CHIP_RTL_SECONDS=" << env;

  const auto dir = std::filesystem::temp_directory_path() /
                   ("navion_chip_rtl_test_" + std::to_string(::getpid()));
  synth::GeneratorOptions o;
  o.preset = "easy";
  o.duration_s = seconds;
  o.seed = 5;
  synth::Generator(o).write(dir);
  dataset::Sequence seq = dataset::read_sequence(dir);  // images read as the runs go
  const chip::ChipRun run = chip::chip_run(golden::vio::VioConfig{}, seq.calibration);
  seq.calibration = run.settings.calibration;
  const golden::vio::VioConfig& cfg = run.settings.config;

  const golden::vio::VioResult c = chip::run_chip(seq, cfg, run.words);
  chip::ChipRunOptions ro;
  ro.binding = rtl;
  chip::ChipCycles cycles;
  const auto t0 = std::chrono::steady_clock::now();
  const golden::vio::VioResult r = chip::run_chip(seq, cfg, run.words, {}, ro, &cycles);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::filesystem::remove_all(dir);
  ASSERT_GE(c.frames, static_cast<std::size_t>(seconds * 20) - 1) << "frames of the C simulation";
  ASSERT_GE(c.be_keyframes, 1u) << "no back-end keyframe: lengthen NAVION_CHIP_RTL_SECONDS";
  EXPECT_EQ(c.frames, r.frames);
  EXPECT_EQ(c.init_mode, r.init_mode);
  EXPECT_EQ(c.init_t_ns, r.init_t_ns);
  EXPECT_EQ(c.vfe_keyframes, r.vfe_keyframes);
  EXPECT_EQ(c.be_keyframes, r.be_keyframes);
  EXPECT_EQ(c.vision_factors, r.vision_factors);
  EXPECT_EQ(c.h_nonzero_blocks, r.h_nonzero_blocks);
  EXPECT_EQ(c.landmark_status, r.landmark_status);
  EXPECT_EQ(c.resets, r.resets);
  EXPECT_EQ(c.damped_solves, r.damped_solves);
  EXPECT_EQ(c.messages, r.messages);
  expect_identical(c.keyframes, r.keyframes, "keyframes");
  expect_identical(c.smoothed_keyframes, r.smoothed_keyframes, "smoothed keyframes");
  expect_identical(c.tracking, r.tracking, "tracking");
  ASSERT_EQ(c.map.size(), r.map.size());
  for (std::size_t k = 0; k < c.map.size(); ++k) {
    EXPECT_EQ(c.map[k].id, r.map[k].id) << "map point " << k;
    EXPECT_EQ(c.map[k].observations, r.map[k].observations) << "map point " << k;
    for (int a = 0; a < 3; ++a)
      EXPECT_TRUE(same_bits(c.map[k].p_w[a], r.map[k].p_w[a]))
          << "map point " << k << " axis " << a;
  }
  EXPECT_EQ(cycles.frames.size(), r.frames);
  const nlohmann::json j = chip::cycles_json(cycles);
  std::printf("%zu frames, %zu front-end keyframes, %zu back-end keyframes, %zu map points\n",
              r.frames, r.vfe_keyframes, r.be_keyframes, r.map.size());
  std::printf("chip cycles: %s\n", j.dump().c_str());
  std::printf("RTL wall time %.1f s, %.0f cycles/s\n", wall,
              static_cast<double>(j["total"].get<std::uint64_t>()) / wall);
}

}  // namespace
