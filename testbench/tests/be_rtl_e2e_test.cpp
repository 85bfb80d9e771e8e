// End to end with the back end's tops as RTL (--stage be=rtl: the Verilated
// models of the linearization, step, retraction, marginalization and
// prediction tops) against the same back end in C simulation (be=csim): a
// short synthetic sequence (easy preset, seed 3, 2 s: 8 keyframes, since a
// keyframe of the Verilated linearization at a full window costs minutes)
// through the VIO, stereo, with a window of 4 keyframes (so the
// marginalization top runs). Every keyframe pose and
// every tracking pose must be bit-identical, with the same keyframes, resets
// and vision factors; the RTL cycles of every keyframe are printed, split by
// top (the stage's stats must hold their sum).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <unistd.h>

#include "navion/dataset/reader.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/run_vio.h"
#include "navion/stages/registry.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;
namespace gb = golden::be;

// A short window: the marginalization top runs within a few keyframes, and
// the linearization of a small window takes seconds, not minutes.
constexpr int kHorizon = 4;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Forwards to the selected back end and records its cycles per keyframe.
class Recorder final : public gb::BackEnd {
 public:
  Recorder(std::unique_ptr<gb::BackEnd> in, std::vector<stages::BeCycles>* log)
      : BackEnd("rtl"), in_(std::move(in)), log_(log) {
    stats_ = in_->stats();
  }
  bool initialized() const override { return in_->initialized(); }
  void initialize(std::int64_t t, const gb::KeyframeState& x0, const gb::Mat15& prior,
                  const std::vector<gb::FeatureObservation>& f) override {
    in_->initialize(t, x0, prior, f);
    stats_ = in_->stats();
  }
  const gb::KeyframeReport& add_keyframe(std::int64_t t, const golden::ife::Preintegration& pim,
                                         const std::vector<gb::FeatureObservation>& f) override {
    const gb::KeyframeReport& r = in_->add_keyframe(t, pim, f);
    stats_ = in_->stats();
    const stages::BeCycles* c = stages::be_cycles(*in_);
    if (c) {
      log_->push_back(*c);
      std::printf("  keyframe %zu (window %d): %llu cycles\n", log_->size(), r.window,
                  static_cast<unsigned long long>(c->total()));
      std::fflush(stdout);
    }
    return r;
  }
  const gb::KeyframeState& latest() const override { return in_->latest(); }
  const std::deque<gb::KeyframeState>& states() const override { return in_->states(); }
  std::uint64_t first_id() const override { return in_->first_id(); }
  const gb::KeyframeReport& report() const override { return in_->report(); }
  std::vector<gb::MapPoint> take_finished_points() override { return in_->take_finished_points(); }
  std::vector<gb::MapPoint> active_points() const override { return in_->active_points(); }

 private:
  std::unique_ptr<gb::BackEnd> in_;
  std::vector<stages::BeCycles>* log_;
};

TEST(BeRtlE2e, StereoStatesBitExactWithCsim) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("navion_be_rtl_e2e_" + std::to_string(::getpid()));
  synth::GeneratorOptions o;
  o.preset = "easy";
  o.duration_s = 2.0;
  o.seed = 3;
  synth::Generator(o).write(dir);
  const dataset::Sequence seq =
      dataset::read_sequence(dir);  // frames are read from dir during the runs
  struct Cleanup {
    std::filesystem::path d;
    ~Cleanup() { std::filesystem::remove_all(d); }
  } cleanup{dir};

  golden::vio::VioConfig cfg;
  cfg.vfe.keyframe.stereo = true;
  cfg.be.horizon = kHorizon;  // marginalization from the fifth keyframe on
  golden::vio::VioConfig cc = cfg, rc = cfg;
  cc.stages.set_from_assignment("be=csim");
  rc.stages.set_from_assignment("be=rtl");
  ASSERT_TRUE(stages::available("be", "rtl"));
  const golden::vio::VioResult c =
      run::run_vio(seq, cc, {}, stages::make_pipeline_stages(cc.stages));
  std::vector<stages::BeCycles> cycles;
  golden::vio::PipelineStages rs = stages::make_pipeline_stages(rc.stages);
  const gb::BackEndFactory inner = rs.be;
  rs.be = [&](const gb::BeParams& p, const gb::VisionCamera& cam, bool stereo) {
    return std::make_unique<Recorder>(inner(p, cam, stereo), &cycles);
  };
  const golden::vio::VioResult r = run::run_vio(seq, rc, {}, rs);

  EXPECT_EQ(c.be_stage.implementation, "csim");
  ASSERT_GE(r.be_keyframes, 3u) << "the sequence must give a few keyframes";
  EXPECT_EQ(r.be_keyframes, c.be_keyframes);
  EXPECT_EQ(r.resets, c.resets);
  EXPECT_EQ(r.vision_factors, c.vision_factors);
  // Every word of every pose (position and quaternion) of the causal
  // keyframes, the smoothed keyframes (the window's states when they left
  // it) and the tracking-rate poses.
  int bad = 0;
  const auto compare = [&](const char* what, const Trajectory& rt, const Trajectory& ct) {
    ASSERT_EQ(rt.size(), ct.size()) << what;
    for (std::size_t i = 0; i < ct.size(); ++i) {
      ASSERT_EQ(rt[i].t_ns, ct[i].t_ns) << what << " " << i;
      const double wr[7] = {rt[i].p[0],  rt[i].p[1],  rt[i].p[2], rt[i].q.w(),
                            rt[i].q.x(), rt[i].q.y(), rt[i].q.z()};
      const double wc[7] = {ct[i].p[0],  ct[i].p[1],  ct[i].p[2], ct[i].q.w(),
                            ct[i].q.x(), ct[i].q.y(), ct[i].q.z()};
      int b = 0;
      for (int k = 0; k < 7; ++k) b += !same_bits(wr[k], wc[k]);
      if (b && bad < 4)
        std::printf("%s %zu: rtl p (%.17g %.17g %.17g) csim (%.17g %.17g %.17g)\n", what, i, wr[0],
                    wr[1], wr[2], wc[0], wc[1], wc[2]);
      bad += b;
    }
  };
  compare("keyframe", r.keyframes, c.keyframes);
  compare("smoothed keyframe", r.smoothed_keyframes, c.smoothed_keyframes);
  compare("tracking", r.tracking, c.tracking);
  std::printf("compared %zu keyframe, %zu smoothed keyframe and %zu tracking poses\n",
              c.keyframes.size(), c.smoothed_keyframes.size(), c.tracking.size());
  EXPECT_EQ(bad, 0) << bad << " pose words differ between be=rtl and be=csim";

  ASSERT_EQ(cycles.size(), r.be_keyframes);
  std::uint64_t sum = 0, most = 0, marginalized = 0;
  stages::BeCycles parts;
  std::printf(
      "be=rtl, %zu keyframes (stereo, easy, seed 3, %.1f s, horizon %d): RTL cycles per keyframe\n",
      cycles.size(), o.duration_s, kHorizon);
  std::printf("  kf  linearize       step    retract  marginalize  predict      total\n");
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const stages::BeCycles& k = cycles[i];
    std::printf(
        "  %2zu %10llu %10llu %10llu %12llu %8llu %10llu\n", i,
        static_cast<unsigned long long>(k.linearize), static_cast<unsigned long long>(k.step),
        static_cast<unsigned long long>(k.retract), static_cast<unsigned long long>(k.marginalize),
        static_cast<unsigned long long>(k.predict), static_cast<unsigned long long>(k.total()));
    EXPECT_GT(k.linearize, 0u);
    EXPECT_GT(k.step, 0u);
    marginalized += k.marginalize > 0;
    parts.linearize += k.linearize, parts.step += k.step, parts.retract += k.retract;
    parts.marginalize += k.marginalize, parts.predict += k.predict;
    sum += k.total();
    most = std::max(most, k.total());
  }
  EXPECT_GT(marginalized, 0u) << "the marginalization top must run";
  EXPECT_EQ(r.be_stage.implementation, "rtl");
  EXPECT_EQ(r.be_stage.cycles, sum);
  EXPECT_EQ(r.be_stage.max_cycles, most);
  // The run's cycles by top (metrics.json "cycles_by_part", navion run's summary line).
  const std::vector<std::pair<std::string, std::uint64_t>> want = {
      {"linearize", parts.linearize},
      {"step", parts.step},
      {"retract", parts.retract},
      {"marginalize", parts.marginalize},
      {"predict", parts.predict}};
  EXPECT_EQ(r.be_stage.part_cycles, want);
}

}  // namespace
