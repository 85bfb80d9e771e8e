// parallax_px against geometry computed here: a pure camera rotation gives
// no parallax, a translation the displacement of each point's projection
// (exact for points at known depth), tracks without a previous observation
// are not counted.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "navion/golden/vio/keyframe_diagnostics.h"

namespace {

using navion::golden::vfe::Observation;

Observation obs(std::uint64_t id, const Eigen::Vector3d& p_c) {
  Observation o;
  o.id = id;
  o.xn = p_c.hnormalized();
  return o;
}

TEST(Parallax, ZeroUnderPureRotationAndTheDisplacementUnderTranslation) {
  const double f = 450.0;
  const Eigen::Matrix3d R_ckf_c =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.3, -1.0, 0.2).normalized()).toRotationMatrix();
  const Eigen::Vector3d t_ckf_c(0.05, -0.02, 0.01);  // current camera in the previous one
  std::vector<Observation> prev, rotated, moved;
  double expected = 0;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d p_kf(0.1 * (k % 5) - 0.2, 0.07 * static_cast<double>(k / 5) - 0.1,
                               2.0 + 0.3 * k);
    prev.push_back(obs(k, p_kf));
    // Seen from the rotated camera, and from the rotated and moved one.
    const Eigen::Vector3d p_r = R_ckf_c.transpose() * p_kf;
    const Eigen::Vector3d p_m = R_ckf_c.transpose() * (p_kf - t_ckf_c);
    rotated.push_back(obs(k, p_r));
    moved.push_back(obs(k, p_m));
    expected += f * (p_m.hnormalized() - p_r.hnormalized()).norm();
  }
  expected /= 20;
  moved.push_back(obs(100, Eigen::Vector3d(0, 0, 3)));  // new: not in prev
  int n = 0;
  const double rot = navion::golden::vio::parallax_px(prev, rotated, R_ckf_c, f, n);
  EXPECT_EQ(n, 20);
  EXPECT_LT(rot, 1e-9);
  const double par = navion::golden::vio::parallax_px(prev, moved, R_ckf_c, f, n);
  std::printf("[ measured ] rotation only %.3g px, with translation %.6f px (expected %.6f)\n", rot,
              par, expected);
  EXPECT_EQ(n, 20) << "the new track is not counted";
  EXPECT_NEAR(par, expected, 1e-9);
  EXPECT_TRUE(std::isnan(navion::golden::vio::parallax_px({}, moved, R_ckf_c, f, n)));
  EXPECT_EQ(n, 0);
}

}  // namespace
