// Stereo structureless vision factor: observation Jacobians, elimination of
// the landmark, triangulation accuracy, outlier rejection and degeneracy.
#include <gtest/gtest.h>

#include "navion/golden/be/stereo_factor.h"
#include "sim_world.h"
#include "vision_test_util.h"

namespace {

using namespace navion::golden::be;

struct StereoCase {
  test::SimWorld world{test::SimOptions{}};
  BeParams params;
  std::vector<KeyframeState> states;
  StereoCase() {
    params.huber_pixels = 0;
    for (int k = 0; k < 6; ++k) states.push_back(world.truth(k));
  }
  // Landmark j's measurements from every keyframe (noise-free unless offsets are given).
  std::vector<VisionMeasurement> measure(const Vec3& p, double noise_px = 0.0,
                                         std::uint32_t seed = 1) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    const SmartVisionFactor core(world.camera(), params);
    std::vector<VisionMeasurement> out;
    for (std::size_t k = 0; k < states.size(); ++k) {
      VisionMeasurement m;
      m.slot = static_cast<int>(k);
      m.has_right = true;
      m.z = Vec3::Zero();
      const Vec3 r = core.residual(states[k], p, m);  // predicted - 0
      m.z = r + noise_px * Vec3(n(rng), n(rng), n(rng));
      out.push_back(m);
    }
    return out;
  }
  std::vector<const KeyframeState*> ptrs() const {
    std::vector<const KeyframeState*> p;
    for (const auto& s : states) p.push_back(&s);
    return p;
  }
  // A point in front of every keyframe.
  Vec3 point() const {
    const SmartVisionFactor core(world.camera(), params);
    for (const Vec3& p : world.points()) {
      bool ok = true;
      for (const auto& s : states) ok = ok && core.to_camera(s, p).z() > 2.0;
      if (ok) return p;
    }
    return Vec3::Zero();
  }
};

TEST(StereoFactor, ObservationJacobiansMatchCentralDifferences) {
  StereoCase s;
  const Vec3 p = s.point();
  ASSERT_GT(p.norm(), 0);
  const auto obs = s.measure(p, 2.0);
  const SmartVisionFactor core(s.world.camera(), s.params);
  for (std::size_t k = 0; k < obs.size(); ++k) {
    SCOPED_TRACE(k);
    test::expect_observation_jacobians(core, s.states[k], p + Vec3(0.1, -0.05, 0.02), obs[k]);
  }
  // Left-only rows: the right row must vanish.
  VisionMeasurement left = obs[0];
  left.has_right = false;
  test::expect_observation_jacobians(core, s.states[0], p, left);
}

TEST(StereoFactor, EliminationEqualsNullSpaceProjection) {
  StereoCase s;
  const auto obs = s.measure(s.point(), 0.7);
  const StereoFactor f(s.world.camera(), s.params);
  const LandmarkLinearization lin = f.linearize(s.ptrs(), obs);
  test::expect_elimination_matches_nullspace(f.core(), s.ptrs(), obs, lin);
}

TEST(StereoFactor, TriangulatesTheTruePointAndRejectsOutliers) {
  StereoCase s;
  const Vec3 p = s.point();
  const StereoFactor f(s.world.camera(), s.params);
  LandmarkLinearization lin = f.linearize(s.ptrs(), s.measure(p));
  ASSERT_EQ(lin.status, LandmarkStatus::kValid);
  EXPECT_LT((lin.p_w - p).norm(), 1e-8)
      << "triangulated " << lin.p_w.transpose() << " true " << p.transpose();
  EXPECT_LT(lin.e.norm(), 1e-6) << "gradient at the truth";
  // One observation 20 px off: the landmark is rejected.
  auto bad = s.measure(p, 0.3);
  bad[3].z(0) += 20.0;
  lin = f.linearize(s.ptrs(), bad);
  EXPECT_EQ(lin.status, LandmarkStatus::kOutlier)
      << to_string(lin.status) << ", largest error " << lin.max_error_px;
  // Behind the camera.
  const Vec3 behind = 2 * s.states[0].p_w_b - p;
  auto obs = s.measure(p);
  for (auto& m : obs) m.has_right = false;
  const SmartVisionFactor core(s.world.camera(), s.params);
  lin = core.linearize(s.ptrs(), obs, behind);
  EXPECT_NE(lin.status, LandmarkStatus::kValid);
  // A single observation carries no pose information.
  obs.resize(1);
  std::vector<const KeyframeState*> one = {&s.states[0]};
  lin = f.linearize(one, obs);
  EXPECT_EQ(lin.status, LandmarkStatus::kTooFewObservations);
}

TEST(StereoFactor, DisparityPointMatchesProjection) {
  StereoCase s;
  const Vec3 p = s.point();
  const auto obs = s.measure(p);
  const auto q = stereo_point(s.world.camera(), s.states[2], obs[2]);
  ASSERT_TRUE(q.has_value());
  EXPECT_LT((*q - p).norm(), 1e-9) << q->transpose() << " vs " << p.transpose();
  VisionMeasurement zero = obs[2];
  zero.z(2) = zero.z(0);  // zero disparity
  EXPECT_FALSE(stereo_point(s.world.camera(), s.states[2], zero).has_value());
}

}  // namespace
