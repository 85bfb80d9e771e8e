// SO(3) maps against Eigen's AngleAxis and against numerical derivatives.
#include "navion/golden/ife/so3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using navion::golden::so3::Mat3;
using navion::golden::so3::Vec3;
namespace so3 = navion::golden::so3;

// Rotation vectors of every size that matters: zero, below and above the
// series switch, moderate, close to pi.
std::vector<Vec3> test_vectors() {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Vec3> out = {Vec3::Zero()};
  for (double len : {1e-12, 1e-7, 9.9e-6, 1.01e-5, 1e-3, 9.9e-3, 1.01e-2, 0.1, 0.7, 1.5, 2.5, 3.0,
                     M_PI - 1e-4}) {
    for (int k = 0; k < 8; ++k) out.push_back(len * Vec3(n(rng), n(rng), n(rng)).normalized());
  }
  return out;
}

TEST(So3, HatVee) {
  const Vec3 a(0.3, -1.2, 2.0), b(-0.7, 0.4, 1.1);
  EXPECT_LT((so3::hat(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_EQ(so3::vee(so3::hat(a)), a);
}

TEST(So3, ExpMatchesAngleAxis) {
  for (const Vec3& phi : test_vectors()) {
    const double t = phi.norm();
    const Mat3 ref = t > 0 ? Eigen::AngleAxisd(t, phi / t).toRotationMatrix() : Mat3::Identity();
    EXPECT_LT((so3::Exp(phi) - ref).norm(), 1e-14) << "phi " << phi.transpose();
  }
}

TEST(So3, LogInvertsExp) {
  for (const Vec3& phi : test_vectors()) {
    const Vec3 back = so3::Log(so3::Exp(phi));
    EXPECT_LT((back - phi).norm(), 1e-12 * std::max(1.0, phi.norm()) + 1e-15)
        << "phi " << phi.transpose();
  }
  // Exactly pi: the axis up to sign.
  const Vec3 axis = Vec3(1, 2, -2).normalized();
  const Vec3 back = so3::Log(so3::Exp(M_PI * axis));
  EXPECT_NEAR(back.norm(), M_PI, 1e-12);
  EXPECT_LT(std::min((back - M_PI * axis).norm(), (back + M_PI * axis).norm()), 1e-7);
}

// Central-difference Jacobian of f: R^3 -> R^3 at x.
template <class F>
Mat3 numeric_jacobian(F f, const Vec3& x, double h) {
  Mat3 J;
  for (int k = 0; k < 3; ++k) {
    Vec3 d = Vec3::Zero();
    d[k] = h;
    J.col(k) = (f(x + d) - f(x - d)) / (2 * h);
  }
  return J;
}

TEST(So3, RightJacobianIsTheDerivative) {
  // Jr(phi) = d/dd Log(Exp(phi)^T Exp(phi + d)) at d = 0.
  for (const Vec3& phi : test_vectors()) {
    if (phi.norm() > 3.0) continue;  // Log of the difference stays far from pi
    const Mat3 R = so3::Exp(phi);
    const Mat3 num =
        numeric_jacobian([&](const Vec3& d) { return so3::Log(R.transpose() * so3::Exp(phi + d)); },
                         Vec3::Zero(), 1e-6);
    EXPECT_LT((num - so3::right_jacobian(phi)).cwiseAbs().maxCoeff(), 1e-8)
        << "phi " << phi.transpose();
  }
}

TEST(So3, InverseRightJacobianIsTheLogDerivative) {
  // Jr(phi)^-1 = d/dd Log(Exp(phi) Exp(d)) at d = 0, and it inverts Jr.
  for (const Vec3& phi : test_vectors()) {
    if (phi.norm() > 3.0) continue;
    const Mat3 R = so3::Exp(phi);
    const Mat3 num = numeric_jacobian([&](const Vec3& d) { return so3::Log(R * so3::Exp(d)); },
                                      Vec3::Zero(), 1e-6);
    const Mat3 inv = so3::right_jacobian_inverse(phi);
    EXPECT_LT((num - inv).cwiseAbs().maxCoeff(), 1e-7) << "phi " << phi.transpose();
    EXPECT_LT((inv * so3::right_jacobian(phi) - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(So3, SeriesBranchesJoinTheClosedForms) {
  // The largest angle on the series side and the switch angle itself on the
  // closed-form side, along x so the angle is exact: the two formulas must
  // agree to rounding (a wrong series term shows at 1e-9 and above).
  const Vec3 lo(std::nextafter(so3::kSmallAngle, 0.0), 0, 0), hi(so3::kSmallAngle, 0, 0);
  EXPECT_LT((so3::Exp(lo) - so3::Exp(hi)).norm(), 1e-15);
  EXPECT_LT((so3::right_jacobian(lo) - so3::right_jacobian(hi)).norm(), 1e-15);
  EXPECT_LT((so3::right_jacobian_inverse(lo) - so3::right_jacobian_inverse(hi)).norm(), 1e-15);
  const Vec3 llo(std::nextafter(so3::kLogSeries, 0.0), 0, 0), lhi(so3::kLogSeries, 0, 0);
  const Mat3 Rlo = Eigen::AngleAxisd(2 * std::asin(llo.x()), Vec3::UnitX()).toRotationMatrix();
  const Mat3 Rhi = Eigen::AngleAxisd(2 * std::asin(lhi.x()), Vec3::UnitX()).toRotationMatrix();
  EXPECT_LT((so3::Log(Rlo) - so3::Log(Rhi)).norm(), 1e-15);
}

}  // namespace
