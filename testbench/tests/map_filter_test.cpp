// The map a run writes (map_filter.h): golden's smoother on simulated stereo
// keyframes (golden/be/tests/sim_world.h, 0.2 px pixel noise) with planted
// outliers — landmarks whose observations jump +-2.5 px between keyframes and
// landmarks 38 m away seen from two keyframes — exported with their quality,
// checked against an independent computation (central differences of the
// projection at the true states) and filtered by the stated rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "navion/run/map_filter.h"
#include "sim_world.h"

namespace {

using namespace navion::golden::be;
using navion::run::filter_map;
using navion::run::MapFilter;
using navion::run::MapFilterStats;

constexpr int kKeyframes = 6;
constexpr std::uint64_t kJumpId = 1'000'000'000, kFarId = 2'000'000'000;

Vec3 project(const VisionCamera& cam, const KeyframeState& x, const Vec3& p_w) {
  const Vec3 c = cam.R_c_b * (x.R_w_b.transpose() * (p_w - x.p_w_b)) + cam.t_c_b;
  return Vec3(cam.f * c.x() / c.z() + cam.cx, cam.f * c.y() / c.z() + cam.cy,
              cam.f * (c.x() - cam.baseline) / c.z() + cam.cx_right);
}

bool visible(const VisionCamera& cam, const KeyframeState& x, const Vec3& p_w) {
  const Vec3 c = cam.R_c_b * (x.R_w_b.transpose() * (p_w - x.p_w_b)) + cam.t_c_b;
  const Vec3 z = project(cam, x, p_w);
  return c.z() > 0.5 && z.x() >= 0 && z.x() < 752 && z.y() >= 0 && z.y() < 480 && z.z() >= 0 &&
         z.z() < 752;
}

// Depth standard deviation along the last camera's ray, by central differences.
double reference_depth_sigma(const VisionCamera& cam, const std::vector<KeyframeState>& xs,
                             const Vec3& p_w, double pixel_sigma) {
  Mat3 info = Mat3::Zero();
  for (const KeyframeState& x : xs) {
    Mat3 J;
    for (int k = 0; k < 3; ++k) {
      Vec3 d = Vec3::Zero();
      d[k] = 1e-6;
      J.col(k) = (project(cam, x, p_w + d) - project(cam, x, p_w - d)) / 2e-6;
    }
    info += J.transpose() * J / (pixel_sigma * pixel_sigma);
  }
  const KeyframeState& last = xs.back();
  const Vec3 centre = last.p_w_b - last.R_w_b * cam.R_c_b.transpose() * cam.t_c_b;
  const Vec3 ray = (p_w - centre).normalized();
  return std::sqrt(ray.dot(info.inverse() * ray));
}

TEST(MapFilter, PlantedOutliersAreRemovedAndTheQualityIsRight) {
  test::SimOptions o;
  o.pixel_noise = 0.2;
  o.max_features = 100;
  BeParams p;
  p.pixel_sigma = o.pixel_noise;
  test::SimWorld w(o);
  const VisionCamera& cam = w.camera();
  navion::golden::ife::ImuParams imu;
  Smoother s(p, cam, true);

  // Planted points: "jump" landmarks are real points whose measurements move
  // by +-2.5 px (both images, alternating by keyframe); "far" ones lie 38 m
  // along rays of the first keyframe's camera and are seen from the last two.
  std::vector<Vec3> jump, far;
  for (std::size_t j = 0; j < w.points().size() && jump.size() < 12; j += 7) {
    bool seen = true;
    for (int kf = 0; kf < kKeyframes; ++kf) seen = seen && visible(cam, w.truth(kf), w.points()[j]);
    if (seen) jump.push_back(w.points()[j]);
  }
  const KeyframeState x0 = w.truth(0);
  const Mat3 R_w_c = x0.R_w_b * cam.R_c_b.transpose();
  const Vec3 c0 = x0.p_w_b - R_w_c * cam.t_c_b;
  for (int a = -2; a <= 2; ++a)
    for (int b = -1; b <= 1; ++b)
      far.push_back(c0 + R_w_c * (38.0 * Vec3(0.12 * a, 0.1 * b, 1.0).normalized()));
  ASSERT_GE(jump.size(), 8u);

  auto features = [&](int kf) {
    std::vector<FeatureObservation> f = w.features(kf);
    const KeyframeState x = w.truth(kf);
    for (std::size_t k = 0; k < jump.size(); ++k) {
      const double e = (kf % 2 == 0 ? 2.5 : -2.5);
      f.push_back({kJumpId + k, project(cam, x, jump[k]) + Vec3(e, 0, e), true});
    }
    if (kf >= kKeyframes - 2)
      for (std::size_t k = 0; k < far.size(); ++k)
        if (visible(cam, x, far[k])) f.push_back({kFarId + k, project(cam, x, far[k]), true});
    return f;
  };
  s.initialize(x0.t_ns, x0, Smoother::prior_information(p, x0.R_w_b), features(0));
  for (int kf = 1; kf < kKeyframes; ++kf) {
    const KeyframeState& last = s.latest();
    s.add_keyframe(w.truth(kf).t_ns, w.preintegrate(kf, imu, last.bg, last.ba), features(kf));
  }
  const std::vector<MapPoint> points = s.active_points();
  MapFilterStats st;
  const MapFilter rule;
  const std::vector<MapPoint> kept = filter_map(points, rule, st);
  std::printf("%zu points: %zu kept, %zu rejected by reprojection, %zu by depth, %zu unchecked\n",
              st.total, st.kept, st.rejected_reprojection, st.rejected_depth, st.unchecked);
  EXPECT_EQ(st.unchecked, 0u) << "golden's points all carry quality figures";
  EXPECT_EQ(st.kept + st.rejected_reprojection + st.rejected_depth, st.total);

  std::set<std::uint64_t> kept_ids;
  for (const MapPoint& m : kept) kept_ids.insert(m.id);
  std::vector<KeyframeState> truth_last2{w.truth(kKeyframes - 2), w.truth(kKeyframes - 1)};
  int jumps = 0, fars = 0, real = 0, real_kept = 0;
  std::vector<double> real_rms;
  for (const MapPoint& m : points) {
    if (m.id >= kFarId) {
      ++fars;
      const double ref = reference_depth_sigma(cam, truth_last2, far[m.id - kFarId], p.pixel_sigma);
      std::printf("far point %llu: depth %.2f m, sigma %.3f m (reference %.3f m), %.1f %%\n",
                  static_cast<unsigned long long>(m.id - kFarId), m.depth_m, m.depth_sigma_m, ref,
                  100 * m.depth_sigma_m / m.depth_m);
      EXPECT_NEAR(m.depth_m, 38.0, 1.5);
      EXPECT_NEAR(m.depth_sigma_m, ref, 0.1 * ref) << "depth sigma against central differences";
      EXPECT_GT(m.depth_sigma_m, rule.max_depth_sigma_ratio * m.depth_m);
      EXPECT_FALSE(kept_ids.count(m.id)) << "far point kept";
    } else if (m.id >= kJumpId) {
      ++jumps;
      EXPECT_GT(m.reprojection_rms_px, 1.5) << "jumping point " << m.id - kJumpId;
      EXPECT_FALSE(kept_ids.count(m.id)) << "jumping point kept";
    } else {
      ++real;
      real_kept += kept_ids.count(m.id) ? 1 : 0;
      real_rms.push_back(m.reprojection_rms_px);
    }
  }
  EXPECT_EQ(jumps, static_cast<int>(jump.size())) << "every jumping landmark is exported";
  EXPECT_GE(fars, 8);
  ASSERT_GT(real, 100);
  std::sort(real_rms.begin(), real_rms.end());
  const double median = real_rms[real_rms.size() / 2];
  std::printf("real landmarks: %d, %d kept; median reprojection RMS %.3f px\n", real, real_kept,
              median);
  EXPECT_GE(real_kept, real * 98 / 100) << "the rule keeps the consistent landmarks";
  // Residual rows of 0.2 px noise less the 3 of the fitted point: RMS below 0.2 px.
  EXPECT_GT(median, 0.08);
  EXPECT_LT(median, 0.2);
}

TEST(MapFilter, PointsWithoutQualityAreKeptAndCounted) {
  std::vector<MapPoint> pts(3);
  pts[1].reprojection_rms_px = 0.1;
  pts[1].depth_m = 5;
  pts[1].depth_sigma_m = 0.1;
  pts[2].reprojection_rms_px = 0.1;
  pts[2].depth_m = 5;
  pts[2].depth_sigma_m = std::numeric_limits<double>::infinity();
  MapFilterStats st;
  const auto kept = filter_map(pts, MapFilter{}, st);
  EXPECT_EQ(kept.size(), 2u);
  EXPECT_EQ(st.unchecked, 1u);
  EXPECT_EQ(st.rejected_depth, 1u) << "a singular landmark (infinite sigma) is rejected";
}

}  // namespace
