// Mono structureless vision factor: Jacobians, elimination, midpoint
// triangulation, and the parallax degeneracy.
#include <gtest/gtest.h>

#include "navion/golden/be/mono_factor.h"
#include "sim_world.h"
#include "vision_test_util.h"

namespace {

using namespace navion::golden::be;

struct MonoCase {
  test::SimWorld world;
  BeParams params;
  std::vector<KeyframeState> states;
  explicit MonoCase(int keyframes = 6) : world(options()) {
    params.huber_pixels = 0;
    for (int k = 0; k < keyframes; ++k) states.push_back(world.truth(2 * k));
  }
  static test::SimOptions options() {
    test::SimOptions o;
    o.stereo = false;
    return o;
  }
  MonoFactor factor() const { return MonoFactor(world.camera(), params); }
  std::vector<VisionMeasurement> measure(const Vec3& p, double noise_px,
                                         std::uint32_t seed = 1) const {
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, 1.0);
    const MonoFactor f = factor();
    std::vector<VisionMeasurement> out;
    for (std::size_t k = 0; k < states.size(); ++k) {
      const Vec3 c = f.core().to_camera(states[k], p);
      VisionMeasurement m = f.measurement(static_cast<int>(k), Vec2(c.x() / c.z(), c.y() / c.z()));
      m.z.head<2>() += noise_px * Vec2(n(rng), n(rng));
      out.push_back(m);
    }
    return out;
  }
  std::vector<const KeyframeState*> ptrs() const {
    std::vector<const KeyframeState*> p;
    for (const auto& s : states) p.push_back(&s);
    return p;
  }
  Vec3 point() const {
    const MonoFactor f = factor();
    for (const Vec3& p : world.points()) {
      bool ok = true;
      for (const auto& s : states) ok = ok && f.core().to_camera(s, p).z() > 2.0;
      if (ok) return p;
    }
    return Vec3::Zero();
  }
};

TEST(MonoFactor, ObservationJacobiansMatchCentralDifferences) {
  MonoCase s;
  const Vec3 p = s.point();
  ASSERT_GT(p.norm(), 0);
  const auto obs = s.measure(p, 1.0);
  const MonoFactor f = s.factor();
  for (std::size_t k = 0; k < obs.size(); ++k) {
    SCOPED_TRACE(k);
    test::expect_observation_jacobians(f.core(), s.states[k], p + Vec3(-0.2, 0.1, 0.05), obs[k]);
  }
}

TEST(MonoFactor, EliminationEqualsNullSpaceProjection) {
  MonoCase s;
  const auto obs = s.measure(s.point(), 0.7);
  const MonoFactor f = s.factor();
  const LandmarkLinearization lin = f.linearize(s.ptrs(), obs);
  test::expect_elimination_matches_nullspace(f.core(), s.ptrs(), obs, lin);
}

TEST(MonoFactor, MidpointTriangulationRecoversThePoint) {
  MonoCase s;
  const Vec3 p = s.point();
  const auto obs = s.measure(p, 0.0);
  std::vector<Ray> rays;
  for (std::size_t k = 0; k < obs.size(); ++k)
    rays.push_back(observation_ray(s.factor().core().camera(), s.states[k], obs[k]));
  double parallax = 0;
  const auto q = triangulate_midpoint(rays, &parallax);
  ASSERT_TRUE(q.has_value());
  EXPECT_LT((*q - p).norm(), 1e-8) << q->transpose() << " vs " << p.transpose();
  EXPECT_GT(parallax, 1.0);
  const LandmarkLinearization lin = s.factor().linearize(s.ptrs(), obs);
  ASSERT_EQ(lin.status, LandmarkStatus::kValid);
  EXPECT_LT((lin.p_w - p).norm(), 1e-8);
}

TEST(MonoFactor, NoParallaxIsDegenerate) {
  MonoCase s;
  // Every keyframe at the same position: rotation only, no parallax.
  for (auto& x : s.states) x.p_w_b = s.states[0].p_w_b;
  const Vec3 p = s.point();
  const LandmarkLinearization lin = s.factor().linearize(s.ptrs(), s.measure(p, 0.0));
  EXPECT_EQ(lin.status, LandmarkStatus::kDegenerate) << to_string(lin.status);
}

TEST(MonoFactor, OutlierIsRejected) {
  MonoCase s;
  auto obs = s.measure(s.point(), 0.3);
  obs[2].z(1) += 25.0;
  const LandmarkLinearization lin = s.factor().linearize(s.ptrs(), obs);
  EXPECT_EQ(lin.status, LandmarkStatus::kOutlier)
      << to_string(lin.status) << " error " << lin.max_error_px;
}

}  // namespace
