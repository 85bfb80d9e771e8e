// End to end with the whole back end (BE tops: track memory, linearization,
// solver, marginalization, prediction, retraction, with the keyframe control
// of testbench/stages/src/be_csim.cpp) and the IMU front end (the IFE
// preintegration top) in C simulation: a short synthetic sequence (easy
// preset, 10 s, seed 3) through the VIO with golden stages and with
// --stage be=csim --stage ife=csim, stereo and mono. Every estimated keyframe
// pose (the causal trajectory the chip outputs) must be within 1e-6 m of
// golden's, with the same keyframes. The IFE top takes the IMU in single
// precision (the chip's input width), so the difference is dominated by the
// samples' rounding (about 1e-8 m here); the back end alone differs by
// about 1e-10 m (docs/kernels/be_stages.md).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "navion/dataset/reader.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/run_vio.h"
#include "navion/stages/registry.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;

constexpr double kBoundM = 1e-6;

class BeStagesE2e : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() /
           ("navion_be_stages_e2e_" + std::to_string(::getpid()));
    synth::GeneratorOptions o;
    o.preset = "easy";
    o.duration_s = 10.0;
    o.seed = 3;
    synth::Generator(o).write(dir_);
    seq_ = new dataset::Sequence(dataset::read_sequence(dir_));
  }
  static void TearDownTestSuite() {
    delete seq_;
    std::filesystem::remove_all(dir_);
  }

  static void compare(bool stereo) {
    golden::vio::VioConfig cfg;
    cfg.vfe.keyframe.stereo = stereo;
    // The BE kernels have no zero-velocity factor yet (golden only).
    cfg.rest.detect = false;
    const golden::vio::VioResult g = run::run_vio(*seq_, cfg);
    golden::vio::VioConfig kc = cfg;
    kc.stages.set_from_assignment("be=csim");
    kc.stages.set_from_assignment("ife=csim");
    const golden::vio::VioResult k =
        run::run_vio(*seq_, kc, {}, stages::make_pipeline_stages(kc.stages));
    EXPECT_EQ(k.be_stage.implementation, "csim");
    EXPECT_EQ(k.ife_stage.implementation, "csim");
    EXPECT_EQ(g.be_stage.implementation, "golden");
    EXPECT_EQ(k.be_stage.calls, k.be_keyframes);
    EXPECT_GT(k.ife_stage.calls, k.be_keyframes) << "the top runs for every frame's prediction too";
    ASSERT_GT(g.be_keyframes, 30u)
        << "the sequence must exercise the full window and its marginalization";
    EXPECT_EQ(k.init_mode, g.init_mode);
    EXPECT_EQ(k.resets, g.resets);
    EXPECT_EQ(k.vision_factors, g.vision_factors);
    ASSERT_EQ(k.keyframes.size(), g.keyframes.size());
    double worst = 0, worst_rot = 0;
    for (std::size_t i = 0; i < g.keyframes.size(); ++i) {
      ASSERT_EQ(k.keyframes[i].t_ns, g.keyframes[i].t_ns) << "keyframe " << i;
      worst = std::max(worst, (k.keyframes[i].p - g.keyframes[i].p).norm());
      worst_rot = std::max(worst_rot, k.keyframes[i].q.angularDistance(g.keyframes[i].q));
    }
    double worst_tracking = 0;
    ASSERT_EQ(k.tracking.size(), g.tracking.size());
    for (std::size_t i = 0; i < g.tracking.size(); ++i)
      worst_tracking = std::max(worst_tracking, (k.tracking[i].p - g.tracking[i].p).norm());
    std::printf(
        "%s: %zu keyframes, largest keyframe position difference csim vs golden %.2e m (rotation "
        "%.2e rad), "
        "tracking %.2e m; BE %.2f ms/keyframe csim vs %.2f golden\n",
        stereo ? "stereo" : "mono", g.keyframes.size(), worst, worst_rot, worst_tracking,
        k.times.be_ms() / static_cast<double>(k.be_keyframes),
        g.times.be_ms() / static_cast<double>(g.be_keyframes));
    EXPECT_LE(worst, kBoundM) << "largest keyframe position difference " << worst << " m";
    EXPECT_LE(worst_tracking, kBoundM)
        << "largest tracking position difference " << worst_tracking << " m";
  }

  static std::filesystem::path dir_;
  static dataset::Sequence* seq_;
};

std::filesystem::path BeStagesE2e::dir_;
dataset::Sequence* BeStagesE2e::seq_ = nullptr;

TEST_F(BeStagesE2e, StereoKeyframesMatchGolden) { compare(true); }
TEST_F(BeStagesE2e, MonoKeyframesMatchGolden) { compare(false); }

}  // namespace
