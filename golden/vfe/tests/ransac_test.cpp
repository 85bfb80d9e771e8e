// GV: mono 2-point and stereo 1-point RANSAC against the true motion of a
// synthetic scene with injected outliers; repeatability from the seed;
// degenerate inputs.
#include "navion/golden/vfe/ransac.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

using namespace navion::golden::vfe;

namespace {

struct Scene {
  Eigen::Matrix3d R;  // R_curr_prev
  Eigen::Vector3d t;  // t_curr_prev
  std::vector<Eigen::Vector3d> f_prev, f_curr, p_prev, p_curr;
  std::vector<bool> outlier;
};

// n points 2..10 m in front of the previous camera within a 90 deg cone;
// bearing noise sigma_rad, stereo depth noise grows with depth squared; a
// fraction of the matches replaced by unrelated ones.
Scene make_scene(int n, double outlier_fraction, double sigma_rad, const Eigen::Vector3d& t,
                 std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.7, 0.7), z(2.0, 10.0), unit(0, 1);
  std::normal_distribution<double> g;
  Scene s;
  s.R = Eigen::AngleAxisd(0.08, Eigen::Vector3d(0.3, 1.0, -0.2).normalized()).toRotationMatrix();
  s.t = t;
  for (int i = 0; i < n; ++i) {
    const double d = z(rng);
    const Eigen::Vector3d p(u(rng) * d, u(rng) * d, d);
    Eigen::Vector3d q = s.R * p + s.t;
    const bool out = unit(rng) < outlier_fraction;
    if (out) q = Eigen::Vector3d(u(rng) * d, u(rng) * d, d);  // an unrelated point
    const auto noisy = [&](const Eigen::Vector3d& v) {
      return (v.normalized() + sigma_rad * Eigen::Vector3d(g(rng), g(rng), g(rng))).normalized();
    };
    s.f_prev.push_back(noisy(p));
    s.f_curr.push_back(noisy(q));
    // Stereo noise: 0.1 px disparity at f b = 48 px m gives sigma_z = z^2 / 480.
    s.p_prev.push_back(p + (p.z() * p.z() / 480.0) * g(rng) * p.normalized());
    s.p_curr.push_back(q + (q.z() * q.z() / 480.0) * g(rng) * q.normalized());
    s.outlier.push_back(out);
  }
  return s;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

struct Confusion {
  int true_in = 0, true_out = 0, in_kept = 0, out_removed = 0;
};
Confusion confusion(const Scene& s, const RansacResult& r) {
  Confusion c;
  for (std::size_t i = 0; i < s.outlier.size(); ++i) {
    if (s.outlier[i]) {
      ++c.true_out;
      c.out_removed += !r.inliers[i];
    } else {
      ++c.true_in;
      c.in_kept += r.inliers[i];
    }
  }
  return c;
}

}  // namespace

TEST(Ransac, IterationCountFormula) {
  // log(1 - 0.995) / log(1 - 0.5^2) = 18.4
  EXPECT_EQ(ransac_iterations(0.5, 2, 0.995, 100), 19);
  EXPECT_EQ(ransac_iterations(0.7, 1, 0.995, 100), 5);  // log(0.005)/log(0.3) = 4.4
  EXPECT_EQ(ransac_iterations(0.01, 2, 0.995, 100), 100);
  EXPECT_EQ(ransac_iterations(1.0, 2, 0.995, 100), 1);
}

// The repeated-product rule against ceil(log(1 - p) / log(1 - w^s)) in long
// double for every inlier count of 1..200 correspondences: equal wherever the
// ratio is not within 1e-9 of an integer (there the two roundings may part).
TEST(Ransac, IterationCountMatchesTheLogarithmRule) {
  int compared = 0, ties = 0;
  for (const double p : {0.9, 0.99, 0.995, 0.999}) {
    for (int sample = 1; sample <= 2; ++sample) {
      for (int n = 1; n <= 200; ++n) {
        for (int c = 1; c < n; ++c) {
          const long double w = static_cast<long double>(c) / n;
          const long double ratio =
              std::log(1.0L - static_cast<long double>(p)) / std::log(1.0L - std::pow(w, sample));
          if (std::abs(ratio - std::round(ratio)) < 1e-9L) {
            ++ties;
            continue;
          }
          const int expected = static_cast<int>(std::min(100.0L, std::ceil(ratio)));
          ASSERT_EQ(ransac_iterations(static_cast<double>(c) / n, sample, p, 100), expected)
              << "p " << p << ", sample " << sample << ", " << c << " of " << n
              << " inliers, log ratio " << static_cast<double>(ratio);
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 150000);
  EXPECT_LT(ties, compared / 1000);  // exact ratios such as log(0.01) / log(0.1)
}

TEST(Ransac, MonoRecoversTranslationDirectionWithOutliers) {
  const GvParams p;
  for (const Eigen::Vector3d& t :
       {Eigen::Vector3d(0.3, 0.05, 0.1), Eigen::Vector3d(-0.05, 0.02, 0.4),
        Eigen::Vector3d(0.1, -0.25, -0.1)}) {
    // Bearing noise 0.15 px per view: the residual sigma is ~0.5 mrad, the
    // threshold 1.4 mrad keeps ~99 % of the inliers.
    const Scene s = make_scene(150, 0.3, 0.15 / 458.0, t, 11);
    const RansacResult r = mono_ransac(s.f_prev, s.f_curr, s.R, p);
    ASSERT_EQ(r.status, RansacStatus::kOk) << to_string(r.status);
    EXPECT_LT(angle_deg(r.translation, t), 1.0)
        << "t = " << t.transpose() << ", got " << r.translation.transpose();
    const Confusion c = confusion(s, r);
    EXPECT_GE(c.in_kept, c.true_in * 95 / 100)
        << c.in_kept << " of " << c.true_in << " inliers kept";
    EXPECT_GE(c.out_removed, c.true_out * 95 / 100)
        << c.out_removed << " of " << c.true_out << " outliers removed";
    EXPECT_LE(r.iterations, p.max_iterations);
  }
}

TEST(Ransac, SeededRunsRepeat) {
  const Scene s = make_scene(120, 0.4, 0.3 / 458.0, Eigen::Vector3d(0.2, 0.1, 0.2), 12);
  GvParams p;
  const RansacResult a = mono_ransac(s.f_prev, s.f_curr, s.R, p);
  const RansacResult b = mono_ransac(s.f_prev, s.f_curr, s.R, p);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(a.translation, b.translation);
  EXPECT_EQ(a.iterations, b.iterations);
  p.seed = 777;
  const RansacResult c = mono_ransac(s.f_prev, s.f_curr, s.R, p);
  EXPECT_LT(angle_deg(c.translation, a.translation), 1.0) << "another seed, the same answer";
  // The generator itself: xorshift32 from seed 1 (Marsaglia's sequence).
  Rng rng(1);
  EXPECT_EQ(rng.next(), 270369u);
  EXPECT_EQ(rng.next(), 67634689u);
}

TEST(Ransac, StereoRecoversTranslationWithOutliers) {
  GvParams p;
  p.stereo_threshold = 0.3;
  const Eigen::Vector3d t(0.12, -0.03, 0.25);
  const Scene s = make_scene(150, 0.3, 0.0, t, 13);
  const RansacResult r = stereo_ransac(s.p_prev, s.p_curr, s.R, p);
  ASSERT_EQ(r.status, RansacStatus::kOk) << to_string(r.status);
  // Depth noise up to 0.2 m at 10 m, averaged over ~100 inliers: < 3 cm.
  EXPECT_LT((r.translation - t).norm(), 0.03)
      << "got " << r.translation.transpose() << " true " << t.transpose() << " (" << r.inlier_count
      << " inliers, " << r.iterations << " iterations)";
  const Confusion c = confusion(s, r);
  EXPECT_GE(c.out_removed, c.true_out * 95 / 100)
      << c.out_removed << " of " << c.true_out << " outliers removed";
  EXPECT_GE(c.in_kept, c.true_in * 85 / 100) << c.in_kept << " of " << c.true_in << " inliers kept";
}

TEST(Ransac, PureRotationIsLowParallax) {
  const Scene s = make_scene(100, 0.0, 0.1 / 458.0, Eigen::Vector3d::Zero(), 14);
  const RansacResult r = mono_ransac(s.f_prev, s.f_curr, s.R, GvParams{});
  EXPECT_EQ(r.status, RansacStatus::kLowParallax) << to_string(r.status);
  EXPECT_EQ(r.inlier_count, 100) << "nothing can be rejected without parallax";
}

TEST(Ransac, DegenerateInputsHaveAStatus) {
  const GvParams p;
  const Scene few = make_scene(5, 0.0, 0.0, Eigen::Vector3d(0.3, 0, 0), 15);
  EXPECT_EQ(mono_ransac(few.f_prev, few.f_curr, few.R, p).status, RansacStatus::kTooFewPoints);
  EXPECT_EQ(stereo_ransac({}, {}, few.R, p).status, RansacStatus::kTooFewPoints);
  EXPECT_EQ(mono_ransac({}, {}, few.R, p).status, RansacStatus::kTooFewPoints);
  // All matches wrong: no model gathers the minimum.
  const Scene junk = make_scene(100, 1.0, 0.0, Eigen::Vector3d(0.3, 0, 0), 16);
  const RansacResult m = mono_ransac(junk.f_prev, junk.f_curr, junk.R, p);
  EXPECT_EQ(m.status, RansacStatus::kTooFewInliers)
      << to_string(m.status) << " with " << m.inlier_count;
  GvParams sp = p;
  sp.stereo_threshold = 0.05;
  const RansacResult st = stereo_ransac(junk.p_prev, junk.p_curr, junk.R, sp);
  EXPECT_EQ(st.status, RansacStatus::kTooFewInliers)
      << to_string(st.status) << " with " << st.inlier_count;
}
