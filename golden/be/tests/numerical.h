// Central differences through the state's retraction, for the Jacobian tests.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "navion/golden/be/state.h"

namespace navion::golden::be::test {

// d f(x_0 (+) d0, x_1 (+) d1, ...) / d [d0, d1, ...] at 0.
inline Eigen::MatrixXd numerical_jacobian(
    const std::function<Eigen::VectorXd(const std::vector<KeyframeState>&)>& f,
    const std::vector<KeyframeState>& x, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(x);
  Eigen::MatrixXd J(f0.size(), static_cast<Eigen::Index>(kStateDim * x.size()));
  for (std::size_t s = 0; s < x.size(); ++s) {
    for (int k = 0; k < kStateDim; ++k) {
      Vec15 d = Vec15::Zero();
      d(k) = h;
      std::vector<KeyframeState> xp = x, xm = x;
      xp[s] = x[s].retract(d);
      xm[s] = x[s].retract(-d);
      J.col(static_cast<Eigen::Index>(kStateDim * s) + k) = (f(xp) - f(xm)) / (2 * h);
    }
  }
  return J;
}

// Largest entry difference relative to the largest entry of the reference (at least 1).
inline double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).cwiseAbs().maxCoeff() / std::max(1.0, ref.cwiseAbs().maxCoeff());
}

}  // namespace navion::golden::be::test
