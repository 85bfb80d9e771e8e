// End to end with the back end's tops as RTL (--stage be=rtl: the Verilated
// models of the linearization, step, retraction, marginalization and
// prediction tops) against the same back end in C simulation (be=csim): a
// short synthetic sequence (easy preset, seed 3, the first seconds: a few
// keyframes, since a keyframe of the Verilated linearization at a full
// window costs minutes) through the VIO, stereo. Every keyframe pose and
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
#include "navion/stages/registry.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;
namespace gb = golden::be;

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
    if (c) log_->push_back(*c);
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
  const auto dir = std::filesystem::temp_directory_path() / ("navion_be_rtl_e2e_" + std::to_string(::getpid()));
  synth::GeneratorOptions o;
  o.preset = "easy";
  o.duration_s = 2.0;
  o.seed = 3;
  synth::Generator(o).write(dir);
  const dataset::Sequence seq = dataset::read_sequence(dir);  // frames are read from dir during the runs
  struct Cleanup {
    std::filesystem::path d;
    ~Cleanup() { std::filesystem::remove_all(d); }
  } cleanup{dir};

  golden::vio::VioConfig cfg;
  cfg.vfe.keyframe.stereo = true;
  golden::vio::VioConfig cc = cfg, rc = cfg;
  cc.stages.set_from_assignment("be=csim");
  rc.stages.set_from_assignment("be=rtl");
  ASSERT_TRUE(stages::available("be", "rtl"));
  const golden::vio::VioResult c = golden::vio::run_vio(seq, cc, {}, stages::make_pipeline_stages(cc.stages));
  std::vector<stages::BeCycles> cycles;
  golden::vio::PipelineStages rs = stages::make_pipeline_stages(rc.stages);
  const gb::BackEndFactory inner = rs.be;
  rs.be = [&](const gb::BeParams& p, const gb::VisionCamera& cam, bool stereo) {
    return std::make_unique<Recorder>(inner(p, cam, stereo), &cycles);
  };
  const golden::vio::VioResult r = golden::vio::run_vio(seq, rc, {}, rs);

  EXPECT_EQ(c.be_stage.implementation, "csim");
  ASSERT_GE(r.be_keyframes, 3u) << "the sequence must give a few keyframes";
  EXPECT_EQ(r.be_keyframes, c.be_keyframes);
  EXPECT_EQ(r.resets, c.resets);
  EXPECT_EQ(r.vision_factors, c.vision_factors);
  ASSERT_EQ(r.keyframes.size(), c.keyframes.size());
  int bad = 0;
  for (std::size_t i = 0; i < c.keyframes.size(); ++i) {
    ASSERT_EQ(r.keyframes[i].t_ns, c.keyframes[i].t_ns) << "keyframe " << i;
    for (int k = 0; k < 3; ++k) bad += !same_bits(r.keyframes[i].p[k], c.keyframes[i].p[k]);
    bad += !same_bits(r.keyframes[i].q.w(), c.keyframes[i].q.w()) + !same_bits(r.keyframes[i].q.x(), c.keyframes[i].q.x()) +
           !same_bits(r.keyframes[i].q.y(), c.keyframes[i].q.y()) + !same_bits(r.keyframes[i].q.z(), c.keyframes[i].q.z());
    if (bad)
      std::printf("keyframe %zu: rtl p (%.17g %.17g %.17g) csim (%.17g %.17g %.17g)\n", i, r.keyframes[i].p[0],
                  r.keyframes[i].p[1], r.keyframes[i].p[2], c.keyframes[i].p[0], c.keyframes[i].p[1],
                  c.keyframes[i].p[2]);
  }
  ASSERT_EQ(r.tracking.size(), c.tracking.size());
  for (std::size_t i = 0; i < c.tracking.size(); ++i)
    for (int k = 0; k < 3; ++k) bad += !same_bits(r.tracking[i].p[k], c.tracking[i].p[k]);
  EXPECT_EQ(bad, 0) << bad << " pose words differ between be=rtl and be=csim";

  ASSERT_EQ(cycles.size(), r.be_keyframes);
  std::uint64_t sum = 0, most = 0;
  std::printf("be=rtl, %zu keyframes (stereo, easy, seed 3, %.1f s): RTL cycles per keyframe\n", cycles.size(),
              o.duration_s);
  std::printf("  kf  linearize       step    retract  marginalize  predict      total\n");
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const stages::BeCycles& k = cycles[i];
    std::printf("  %2zu %10llu %10llu %10llu %12llu %8llu %10llu\n", i, static_cast<unsigned long long>(k.linearize),
                static_cast<unsigned long long>(k.step), static_cast<unsigned long long>(k.retract),
                static_cast<unsigned long long>(k.marginalize), static_cast<unsigned long long>(k.predict),
                static_cast<unsigned long long>(k.total()));
    EXPECT_GT(k.linearize, 0u);
    EXPECT_GT(k.step, 0u);
    sum += k.total();
    most = std::max(most, k.total());
  }
  EXPECT_EQ(r.be_stage.implementation, "rtl");
  EXPECT_EQ(r.be_stage.cycles, sum);
  EXPECT_EQ(r.be_stage.max_cycles, most);
}

}  // namespace
