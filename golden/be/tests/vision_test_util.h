// Shared checks of the structureless vision factors: observation Jacobians
// against central differences, and the eliminated system against the
// null-space projection computed densely.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include <Eigen/Dense>

#include "navion/golden/be/smart_factor.h"
#include "numerical.h"

namespace navion::golden::be::test {

// F (3x6 in [dtheta, dp]) and E (3x3 in p_w) against central differences.
inline void expect_observation_jacobians(const SmartVisionFactor& f, const KeyframeState& x,
                                         const Vec3& p_w, const VisionMeasurement& m) {
  Mat36 F;
  Mat3 E;
  f.linearize_observation(x, p_w, m, F, E);
  const Eigen::MatrixXd num = numerical_jacobian(
      [&](const std::vector<KeyframeState>& s) -> Eigen::VectorXd {
        return f.residual(s[0], p_w, m);
      },
      {x});
  EXPECT_LT(relative_difference(F, num.leftCols(6)), 1e-6) << "analytic F\n"
                                                           << F << "\nnumerical\n"
                                                           << num.leftCols(6);
  EXPECT_LT(num.rightCols(9).cwiseAbs().maxCoeff(), 1e-6) << "depends on velocity or bias:\n"
                                                          << num;
  Mat3 numE;
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Vec3 d = Vec3::Zero();
    d(k) = h;
    numE.col(k) = (f.residual(x, p_w + d, m) - f.residual(x, p_w - d, m)) / (2 * h);
  }
  EXPECT_LT(relative_difference(E, numE), 1e-6) << "analytic E\n" << E << "\nnumerical\n" << numE;
}

// The factor's H and e equal F^T Q F and -F^T Q r with Q the projection on
// the left null space of E (no robust weights: huber off).
inline void expect_elimination_matches_nullspace(const SmartVisionFactor& f,
                                                 const std::vector<const KeyframeState*>& xs,
                                                 const std::vector<VisionMeasurement>& obs,
                                                 const LandmarkLinearization& lin) {
  ASSERT_EQ(lin.status, LandmarkStatus::kValid) << to_string(lin.status);
  const auto n = static_cast<Eigen::Index>(obs.size());
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(3 * n, 6 * n), E(3 * n, 3);
  Eigen::VectorXd r(3 * n);
  const double s = 1.0 / f.params().pixel_sigma;
  for (Eigen::Index k = 0; k < n; ++k) {
    Mat36 Fk;
    Mat3 Ek;
    r.segment<3>(3 * k) = s * f.linearize_observation(*xs[static_cast<std::size_t>(k)], lin.p_w,
                                                      obs[static_cast<std::size_t>(k)], Fk, Ek);
    F.block<3, 6>(3 * k, 6 * k) = s * Fk;
    E.block<3, 3>(3 * k, 0) = s * Ek;
  }
  const Eigen::MatrixXd Q =
      Eigen::MatrixXd::Identity(3 * n, 3 * n) - E * (E.transpose() * E).inverse() * E.transpose();
  const Eigen::MatrixXd H = F.transpose() * Q * F;
  const Eigen::VectorXd e = -F.transpose() * Q * r;
  EXPECT_LT(relative_difference(lin.H, H), 1e-9) << "H\n" << lin.H << "\nreference\n" << H;
  EXPECT_LT(relative_difference(lin.e, e), 1e-9)
      << "e " << lin.e.transpose() << "\nreference " << e.transpose();
  // The eliminated cost is half the squared projected residual.
  EXPECT_NEAR(lin.cost, 0.5 * r.dot(Q * r), 1e-9 * (1.0 + lin.cost));
}

}  // namespace navion::golden::be::test
