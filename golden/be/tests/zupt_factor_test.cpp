// Zero-velocity and zero-motion factors: zero residual at rest, the residual
// of a known motion, and their analytic Jacobians against central
// differences at random states.
#include <gtest/gtest.h>

#include <random>

#include "navion/golden/be/zero_motion_factor.h"
#include "navion/golden/be/zero_velocity_factor.h"
#include "navion/golden/ife/so3.h"
#include "numerical.h"

namespace {

using namespace navion::golden::be;
namespace so3 = navion::golden::so3;

KeyframeState random_state(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, 1.0);
  KeyframeState x;
  Vec15 d;
  for (int k = 0; k < 15; ++k) d(k) = scale * n(rng);
  return x.retract(d);
}

TEST(ZeroVelocityFactor, ResidualIsTheVelocity) {
  KeyframeState x;
  x.v_w_b = Vec3(0.1, -0.2, 0.3);
  const ZeroVelocityFactor f(0.01);
  EXPECT_EQ((f.residual(x) - x.v_w_b).norm(), 0.0);
  EXPECT_NEAR(f.cost(x), 0.5 * 0.14 / 1e-4, 1e-9) << "cost " << f.cost(x);
}

TEST(ZeroVelocityFactor, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(5);
  const ZeroVelocityFactor f(0.01);
  for (int trial = 0; trial < 5; ++trial) {
    const std::vector<KeyframeState> x = {random_state(rng, 0.5)};
    Mat3x15 J;
    f.linearize(x[0], J);
    const Eigen::MatrixXd num = test::numerical_jacobian(
        [&](const std::vector<KeyframeState>& s) -> Eigen::VectorXd { return f.residual(s[0]); },
        x);
    const double d = test::relative_difference(J, num);
    EXPECT_LT(d, 1e-7) << "trial " << trial << "\nanalytic\n" << J << "\nnumerical\n" << num;
  }
}

TEST(ZeroMotionFactor, ResidualOfAKnownMotion) {
  KeyframeState i, j;
  i.R_w_b = so3::Exp(Vec3(0.3, -0.1, 0.7));
  i.p_w_b = Vec3(1, 2, 3);
  const Vec3 w(0.01, 0.02, -0.03);
  j.R_w_b = i.R_w_b * so3::Exp(w);
  j.p_w_b = i.p_w_b + Vec3(0.001, 0, -0.002);
  const ZeroMotionFactor f(1e-3, 1e-3);
  const Vec6 r = f.residual(i, j);
  EXPECT_LT((r.head<3>() - w).norm(), 1e-12) << "rotation residual " << r.head<3>().transpose();
  EXPECT_LT((r.tail<3>() - Vec3(0.001, 0, -0.002)).norm(), 1e-12)
      << "position residual " << r.tail<3>().transpose();
  EXPECT_EQ(f.residual(i, i).norm(), 0.0);
}

TEST(ZeroMotionFactor, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(7);
  const ZeroMotionFactor f(1e-3, 1e-3);
  for (int trial = 0; trial < 5; ++trial) {
    // Far apart (0.5 rad scale) so that Jr^-1 differs from I.
    const std::vector<KeyframeState> x = {random_state(rng, 0.5), random_state(rng, 0.5)};
    Mat6x30 J;
    f.linearize(x[0], x[1], J);
    const Eigen::MatrixXd num = test::numerical_jacobian(
        [&](const std::vector<KeyframeState>& s) -> Eigen::VectorXd {
          return f.residual(s[0], s[1]);
        },
        x);
    const double d = test::relative_difference(J, num);
    EXPECT_LT(d, 1e-6) << "trial " << trial << "\nanalytic\n" << J << "\nnumerical\n" << num;
  }
}

}  // namespace
