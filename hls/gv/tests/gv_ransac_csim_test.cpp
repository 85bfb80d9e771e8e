// GV in C simulation against golden's mono_ransac / stereo_ransac
// (golden/vfe/src/ransac.cpp) on synthetic correspondences: points in front
// of both cameras, a known rotation and translation, pixel-level noise and
// 30 % outliers. Both draw from the same xorshift32 sequence (lfsr.h is
// golden's Rng), so the iteration counts must be equal. Stereo: the same
// inliers as golden (every flag), translation within 1e-3 m. Mono: the same
// status and inlier count, at most 1 % of the inlier flags different (the
// fixed-point residual test rounds the threshold to about 1 %), direction
// and sign within 0.1 degree of golden's.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "navion/golden/vfe/ransac.h"
#include "navion/common/lfsr.h"
#include "navion/gv/gv_tops.h"

namespace gv = navion::golden::vfe;
using namespace navion::tops;

namespace {

constexpr int kN = kGvMaxMatches;

struct Scene {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  std::vector<Eigen::Vector3d> p_prev, p_curr, f_prev, f_curr;
  std::vector<bool> outlier;
};

Scene make_scene(int n, std::uint32_t seed, double noise_m, double noise_rad) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> g(0, 1);
  Scene s;
  s.R = Eigen::AngleAxisd(0.05 * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized())
            .toRotationMatrix();
  s.t = Eigen::Vector3d(0.3 * u(rng), 0.1 * u(rng), 0.2 + 0.1 * u(rng));
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(4 * u(rng), 3 * u(rng), 3 + 5 * (u(rng) + 1));
    Eigen::Vector3d q = s.R * p + s.t;
    const bool bad = std::uniform_real_distribution<double>(0, 1)(rng) < 0.3;
    if (bad) q = Eigen::Vector3d(4 * u(rng), 3 * u(rng), 3 + 5 * (u(rng) + 1));
    s.p_prev.push_back(p + noise_m * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    s.p_curr.push_back(q + noise_m * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    s.f_prev.push_back(
        (p.normalized() + noise_rad * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized());
    s.f_curr.push_back(
        (q.normalized() + noise_rad * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized());
    s.outlier.push_back(bad);
  }
  return s;
}

std::vector<std::uint8_t> budget(int n, int sample, const gv::GvParams& p) {
  std::vector<std::uint8_t> t(kN + 1);
  for (int c = 0; c <= kN; ++c)
    t[c] = static_cast<std::uint8_t>(
        gv::ransac_iterations(static_cast<double>(c) / n, sample, p.probability, p.max_iterations));
  return t;
}

std::vector<gv_rot> rot_of(const Eigen::Matrix3d& R) {
  std::vector<gv_rot> r(9);
  for (int k = 0; k < 9; ++k) r[k] = gv_rot(R(k / 3, k % 3));
  return r;
}

}  // namespace

TEST(Lfsr, SameSequenceAsGolden) {
  for (std::uint32_t seed : {0u, 1u, 12345u, 0xdeadbeefu}) {
    gv::Rng a(seed);
    navion::kernels::lfsr32 b = navion::kernels::lfsr32::seeded(seed);
    for (int i = 0; i < 10000; ++i) {
      const std::uint32_t n = 1 + (i % 200);
      ASSERT_EQ(a.below(n), static_cast<std::uint32_t>(b.below(static_cast<int>(n))))
          << "seed " << seed << " draw " << i;
    }
  }
}

TEST(RansacStereo, SameInliersAsGolden) {
  gv::GvParams p{};
  int runs = 0, flags = 0, same = 0;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    const int n = 40 + 20 * static_cast<int>(seed);
    const Scene s = make_scene(std::min(n, kN), seed, 0.05, 0.0);
    const int m = static_cast<int>(s.p_prev.size());
    p.seed = 1000 + seed;
    const gv::RansacResult g = gv::stereo_ransac(s.p_prev, s.p_curr, s.R, p);
    std::vector<gv_point> a(3 * kN), b(3 * kN);
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < 3; ++k) {
        a[3 * i + k] = gv_point(s.p_prev[i][k]);
        b[3 * i + k] = gv_point(s.p_curr[i][k]);
      }
    const auto R = rot_of(s.R);
    const auto table = budget(m, 1, p);
    std::vector<std::uint8_t> in(kN, 9);
    std::int32_t t[3], res[3];
    navion_gv_stereo_top(a.data(), b.data(), R.data(), m, p.max_iterations, p.min_inliers_stereo,
                         static_cast<int>(std::lround(p.stereo_threshold * 65536)), p.seed,
                         table.data(), in.data(), t, res);
    EXPECT_EQ(res[0], static_cast<int>(g.status)) << "seed " << seed;
    EXPECT_EQ(res[2], g.iterations) << "seed " << seed << ": iterations";
    EXPECT_EQ(res[1], g.inlier_count) << "seed " << seed << ": inlier count";
    int diff = 0;
    for (int i = 0; i < m; ++i) diff += in[i] != g.inliers[i];
    EXPECT_EQ(diff, 0) << "seed " << seed << ": inlier flags that differ from golden";
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(t[k] / 65536.0, g.translation[k], 1e-3) << "seed " << seed << " t[" << k << "]";
    ++runs;
    flags += m;
    same += m - diff;
  }
  std::printf("[ measured ] stereo RANSAC: %d runs, %d of %d inlier flags equal to golden\n", runs,
              same, flags);
}

TEST(RansacMono, AgreesWithGolden) {
  gv::GvParams p{};
  int flags = 0, same = 0;
  double worst_deg = 0;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    const int m = std::min(40 + 20 * static_cast<int>(seed), kN);
    const Scene s = make_scene(m, 100 + seed, 0.0, 2e-4);
    p.seed = 2000 + seed;
    const gv::RansacResult g = gv::mono_ransac(s.f_prev, s.f_curr, s.R, p);
    ASSERT_EQ(g.status, gv::RansacStatus::kOk) << "seed " << seed;
    std::vector<gv_bearing> a(3 * kN), b(3 * kN);
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < 3; ++k) {
        a[3 * i + k] = gv_bearing(s.f_prev[i][k]);
        b[3 * i + k] = gv_bearing(s.f_curr[i][k]);
      }
    const auto R = rot_of(s.R);
    const auto table = budget(m, 2, p);
    std::vector<std::uint8_t> in(kN, 9);
    std::int32_t t[3], res[3];
    const int thr2 =
        static_cast<int>(std::lround(p.mono_threshold * p.mono_threshold * 4294967296.0));
    navion_gv_mono_top(a.data(), b.data(), R.data(), m, p.max_iterations, p.min_inliers_mono, thr2,
                       p.seed, table.data(), in.data(), t, res);
    EXPECT_EQ(res[0], static_cast<int>(g.status)) << "seed " << seed;
    EXPECT_EQ(res[2], g.iterations) << "seed " << seed << ": iterations";
    const int count_tolerance = m / 100;  // whole inliers
    EXPECT_NEAR(res[1], g.inlier_count, count_tolerance) << "seed " << seed << ": inlier count";
    int diff = 0;
    for (int i = 0; i < m; ++i) diff += in[i] != g.inliers[i];
    const Eigen::Vector3d tk = Eigen::Vector3d(t[0], t[1], t[2]).normalized();
    const double deg = std::acos(std::clamp(tk.dot(g.translation), -1.0, 1.0)) * 180 / M_PI;
    worst_deg = std::max(worst_deg, deg);
    EXPECT_LE(diff, m / 100) << "seed " << seed << ": inlier flags that differ from golden";
    EXPECT_LE(deg, 0.1) << "seed " << seed << ": direction against golden, degrees";
    flags += m;
    same += m - diff;
  }
  std::printf(
      "[ measured ] mono RANSAC: %d of %d inlier flags equal to golden (%.2f %%), "
      "direction within %.4f deg of golden\n",
      same, flags, 100.0 * same / flags, worst_deg);
}

TEST(RansacMono, StaticSceneIsLowParallax) {
  gv::GvParams p{};
  const int m = 30;
  std::vector<gv_bearing> a(3 * kN), b(3 * kN);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector3d f = Eigen::Vector3d(u(rng), u(rng), 1).normalized();
    for (int k = 0; k < 3; ++k) a[3 * i + k] = b[3 * i + k] = gv_bearing(f[k]);
  }
  const auto R = rot_of(Eigen::Matrix3d::Identity());
  const auto table = budget(m, 2, p);
  std::vector<std::uint8_t> in(kN, 0);
  std::int32_t t[3], res[3];
  navion_gv_mono_top(a.data(), b.data(), R.data(), m, p.max_iterations, p.min_inliers_mono, 8418,
                     p.seed, table.data(), in.data(), t, res);
  EXPECT_EQ(res[0], navion::kernels::gvk::kLowParallax);
  EXPECT_EQ(res[1], m);
  for (int i = 0; i < m; ++i) EXPECT_EQ(in[i], 1);
}
