// RTL stages inside the front end: three rendered stereo frames (easy
// preset, every frame a keyframe so GV runs on real tracks) through
// VisionFrontEnd with the whole VFE in C simulation, and again with stages
// swapped for their Verilated models. Every output of every frame (track
// ids and positions, stereo matches and 3D points, RANSAC statuses, flags,
// iterations and translations) must be bit-identical, and the RTL stages
// must report clock cycles. Skipped for a stage whose RTL is not built in.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdio>
#include <vector>

#include "navion/golden/vfe/frontend.h"
#include "navion/stages/registry.h"
#include "navion/test/vfe_frames.h"

namespace {

using namespace navion;
namespace gv = golden::vfe;

struct VfeRun {
  std::vector<gv::FrameOutput> out;
  std::vector<gv::StageStats> stats;
};

VfeRun run_vfe(const test::RenderedSequence& seq, const golden::vio::StageSelection& sel) {
  gv::VfeParams p;
  p.keyframe.interval = 0.01;  // every frame (20 Hz) is a keyframe
  gv::VisionFrontEnd fe(p, seq.cam0, seq.cam1, stages::make_vfe_stages(sel));
  VfeRun r;
  for (std::size_t k = 0; k < seq.left.size(); ++k) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    if (k > 0) {
      // Body rotation between the frames from the camera poses (T_w_b = T_w_c T_c_b).
      const Eigen::Matrix3d R_c_b = seq.cam0.T_b_c.rotation().transpose();
      const Eigen::Matrix3d a = seq.T_w_c0[k - 1].rotation() * R_c_b;
      const Eigen::Matrix3d b = seq.T_w_c0[k].rotation() * R_c_b;
      R = a.transpose() * b;
    }
    r.out.push_back(
        fe.process(static_cast<std::int64_t>(k) * 50'000'000, seq.left[k], seq.right[k], R));
  }
  r.stats = fe.stage_stats();
  return r;
}

void expect_same_ransac(const gv::RansacResult& a, const gv::RansacResult& b, const char* what,
                        std::size_t frame) {
  EXPECT_EQ(a.status, b.status) << what << " frame " << frame;
  EXPECT_EQ(a.iterations, b.iterations) << what << " frame " << frame;
  EXPECT_EQ(a.inlier_count, b.inlier_count) << what << " frame " << frame;
  EXPECT_EQ(a.inliers, b.inliers) << what << " frame " << frame;
  EXPECT_EQ(a.translation, b.translation) << what << " frame " << frame;
}

std::size_t expect_same(const VfeRun& a, const VfeRun& b) {
  std::size_t compared = 0;
  EXPECT_EQ(a.out.size(), b.out.size());
  for (std::size_t k = 0; k < a.out.size(); ++k) {
    const gv::FrameOutput &x = a.out[k], &y = b.out[k];
    EXPECT_EQ(x.keyframe, y.keyframe) << "frame " << k;
    EXPECT_EQ(x.tracked, y.tracked) << "frame " << k;
    EXPECT_EQ(x.detected, y.detected) << "frame " << k;
    expect_same_ransac(x.mono, y.mono, "mono", k);
    expect_same_ransac(x.stereo, y.stereo, "stereo", k);
    EXPECT_EQ(x.features.size(), y.features.size()) << "frame " << k;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < std::min(x.features.size(), y.features.size()); ++i) {
      const auto &f = x.features[i], &g = y.features[i];
      differ += f.id != g.id || f.px != g.px || f.stereo.status != g.stereo.status ||
                f.stereo.disparity != g.stereo.disparity || f.stereo.p_c0 != g.stereo.p_c0;
      ++compared;
    }
    EXPECT_EQ(differ, 0u) << "features that differ, frame " << k;
  }
  return compared;
}

class VfeRtlStages : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    seq_ = new test::RenderedSequence(test::render_sequence("easy", 20, 3));
    golden::vio::StageSelection s;
    s.set_vfe("csim");
    csim_ = new VfeRun(run_vfe(*seq_, s));
  }
  static void TearDownTestSuite() {
    delete seq_;
    delete csim_;
  }
  static test::RenderedSequence* seq_;
  static VfeRun* csim_;
};
test::RenderedSequence* VfeRtlStages::seq_ = nullptr;
VfeRun* VfeRtlStages::csim_ = nullptr;

TEST_F(VfeRtlStages, GvInRtlEqualsCsim) {
  if (!stages::available("gv", "rtl")) GTEST_SKIP() << "gv=rtl is not built into this program";
  golden::vio::StageSelection s;
  s.set_vfe("csim");
  s.gv = "rtl";
  const VfeRun r = run_vfe(*seq_, s);
  const std::size_t n = expect_same(*csim_, r);
  ASSERT_GE(csim_->out.back().mono.inliers.size(), 100u) << "GV ran on real tracks";
  for (const auto& st : r.stats)
    if (st.stage == "gv") {
      EXPECT_EQ(st.implementation, "rtl");
      EXPECT_GT(st.cycles, 0u);
      std::printf(
          "[ measured ] gv=rtl: %zu features compared over 3 frames, %llu RANSAC calls, "
          "%llu cycles (largest frame %llu)\n",
          n, static_cast<unsigned long long>(st.calls), static_cast<unsigned long long>(st.cycles),
          static_cast<unsigned long long>(st.max_cycles));
    }
}

TEST_F(VfeRtlStages, WholeVfeInRtlEqualsCsim) {
  if (!stages::available("ft", "rtl"))
    GTEST_SKIP() << "ft/fd/ur/sm/fc=rtl are not built in (-DNAVION_RTL_STAGES=ON)";
  golden::vio::StageSelection s;
  s.set_vfe("rtl");
  const VfeRun r = run_vfe(*seq_, s);
  expect_same(*csim_, r);
  std::uint64_t total = 0;
  for (const auto& st : r.stats) {
    EXPECT_EQ(st.implementation, "rtl") << st.stage;
    EXPECT_GT(st.cycles, 0u) << st.stage;
    total += st.cycles;
    std::printf("[ measured ] %s=rtl: %llu calls, %llu cycles\n", st.stage.c_str(),
                static_cast<unsigned long long>(st.calls),
                static_cast<unsigned long long>(st.cycles));
  }
  std::printf("[ measured ] whole VFE in RTL: %.0f cycles per keyframe\n", total / 3.0);
}

}  // namespace
