// End to end with the VFE in C simulation: a short synthetic sequence (easy
// preset, 12 s) through the VIO with golden stages, with every VFE stage but
// FT in C-sim (fd ur sm gv, frame buffers compressed by fc), and with the
// whole VFE in C-sim, each evaluated against the generator's ground truth
// (keyframes, SE(3) alignment).
//  - fd ur sm gv fc in C-sim: at most golden + 0.06 percentage points, the
//    issue's bound (the degradation the paper reports for fixed point and
//    compression).
//  - the whole VFE: FT tracks the compressed level 0 of its pyramid through
//    a 3x3 smoothing (lk_track.md), which costs about 0.1 points on this
//    short sequence (2.7 m; 0.28 points without the smoothing); the bound is
//    golden + 0.2 points, a regression guard. The issue's +0.06 is measured
//    on the 60 s sequences (docs/results.md), too long for this suite.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "navion/dataset/reader.h"
#include "navion/eval/metrics.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/run_vio.h"
#include "navion/stages/registry.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;

constexpr double kDuration = 12.0;
constexpr double kKernelExtraPct = 0.06;  // fd ur sm gv fc in C-sim, percentage points
constexpr double kVfeExtraPct = 0.2;      // the whole VFE (FT on compressed frames)

TEST(VfeStagesE2e, CsimVfeErrorStaysNearGolden) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("navion_vfe_stages_e2e_" + std::to_string(::getpid()));
  synth::GeneratorOptions o;
  o.preset = "easy";
  o.duration_s = kDuration;
  o.seed = 3;
  synth::Generator(o).write(dir);
  const dataset::Sequence seq = dataset::read_sequence(dir);
  const Trajectory gt = eval::from_ground_truth(seq.ground_truth);

  golden::vio::VioConfig cfg;
  const golden::vio::VioResult g = run::run_vio(seq, cfg);
  golden::vio::VioConfig kc = cfg;
  kc.stages.set_vfe("csim");
  kc.stages.ft = "golden";
  const golden::vio::VioResult k = run::run_vio(seq, kc, {}, stages::make_vfe_stages(kc.stages));
  golden::vio::VioConfig vc = cfg;
  vc.stages.set_vfe("csim");
  const golden::vio::VioResult c = run::run_vio(seq, vc, {}, stages::make_vfe_stages(vc.stages));
  std::filesystem::remove_all(dir);

  const eval::Metrics mg = eval::evaluate(g.keyframes, gt);
  const eval::Metrics mk = eval::evaluate(k.keyframes, gt);
  const eval::Metrics mc = eval::evaluate(c.keyframes, gt);
  const auto show = [](const char* what, const eval::Metrics& m, const golden::vio::VioResult& r) {
    std::printf(
        "[ measured ] %-22s %zu keyframes, ATE %.4f m over %.2f m, normalized %.3f %%, "
        "VFE %.1f ms per frame (CPU)\n",
        what, m.matched, m.ate_rmse_m, m.path_length_m, m.normalized_error_pct,
        r.times.vfe_ms / static_cast<double>(r.frames));
  };
  show("golden VFE:", mg, g);
  show("fd ur sm gv fc csim:", mk, k);
  show("whole VFE csim:", mc, c);
  for (const golden::vio::VioResult* r : {&k, &c}) {
    EXPECT_EQ(r->frames, seq.frames.size());
    EXPECT_EQ(r->resets, 0u);
  }
  EXPECT_GT(mc.path_length_m, 2.0);
  EXPECT_GE(mk.matched, mg.matched * 9 / 10) << "keyframes evaluated";
  EXPECT_GE(mc.matched, mg.matched * 9 / 10) << "keyframes evaluated";
  EXPECT_LT(mk.normalized_error_pct, mg.normalized_error_pct + kKernelExtraPct)
      << "golden " << mg.normalized_error_pct << " %";
  EXPECT_LT(mc.normalized_error_pct, mg.normalized_error_pct + kVfeExtraPct)
      << "golden " << mg.normalized_error_pct << " %";
  ASSERT_FALSE(c.stages.empty());
  for (const auto& s : c.stages) EXPECT_EQ(s.implementation, "csim") << s.stage;
  for (const auto& s : k.stages)
    EXPECT_EQ(s.implementation, s.stage == "ft" ? "golden" : "csim") << s.stage;
}

}  // namespace
