// No motion between two consecutive keyframes i, j that the pipeline found
// both at rest:
//   r = [Log(R_i^T R_j), p_j - p_i],
// information diag(I / sigma_R^2, I / sigma_p^2) with sigma_R =
// zupt.rotation_sigma and sigma_p = zupt.position_sigma.
// Jacobian with respect to [dx_i, dx_j] (retraction R Exp(dtheta), p + dp):
//   d r_R / d theta_i = -Jr^-1(r_R) R_j^T R_i,   d r_R / d theta_j = Jr^-1(r_R),
//   d r_p / d p_i = -I,                         d r_p / d p_j = I.
#pragma once

#include <Eigen/Core>

#include "navion/golden/be/state.h"

namespace navion::golden::be {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6x30 = Eigen::Matrix<double, 6, 30>;

class ZeroMotionFactor {
 public:
  ZeroMotionFactor(double sigma_rotation, double sigma_position)
      : sigma_R_(sigma_rotation), sigma_p_(sigma_position) {}

  // Unwhitened residual [r_R, r_p].
  Vec6 residual(const KeyframeState& i, const KeyframeState& j) const;
  Vec6 linearize(const KeyframeState& i, const KeyframeState& j, Mat6x30& J) const;
  // Diagonal of the square-root information (1 / sigma per row).
  Vec6 sqrt_information() const;
  double cost(const KeyframeState& i, const KeyframeState& j) const;

 private:
  double sigma_R_, sigma_p_;
};

}  // namespace navion::golden::be
