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
#include "navion/run/run_vio.h"
#include "navion/synth/generator.h"
#include "vio_result_compare.h"

namespace {

using namespace navion;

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
  // Progress on stderr: a frame of the RTL takes seconds of simulation.
  golden::vio::VioConfig rcfg = cfg;
  rcfg.vio.progress_every = 1;
  const auto progress = [&](const run::Progress& p) {
    std::fprintf(stderr, "RTL: frame %zu of %zu, %zu keyframes, %.1f s\n", p.frames_done,
                 p.frames_total, p.keyframes,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  const golden::vio::VioResult r = chip::run_chip(seq, rcfg, run.words, progress, ro, &cycles);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::filesystem::remove_all(dir);
  ASSERT_GE(c.frames, static_cast<std::size_t>(seconds * 20) - 1) << "frames of the C simulation";
  ASSERT_GE(c.be_keyframes, 1u) << "no back-end keyframe: lengthen NAVION_CHIP_RTL_SECONDS";
  navion::test::expect_same_result(c, r, {0, 0});
  EXPECT_EQ(cycles.frames.size(), r.frames);
  const nlohmann::json j = chip::cycles_json(cycles);
  std::printf("%zu frames, %zu front-end keyframes, %zu back-end keyframes, %zu map points\n",
              r.frames, r.vfe_keyframes, r.be_keyframes, r.map.size());
  std::printf("chip cycles: %s\n", j.dump().c_str());
  std::printf("RTL wall time %.1f s, %.0f cycles/s\n", wall,
              static_cast<double>(j["total"].get<std::uint64_t>()) / wall);
}

}  // namespace
