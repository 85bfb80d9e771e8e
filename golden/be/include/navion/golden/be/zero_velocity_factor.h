// Zero-velocity update on one keyframe the pipeline found at rest:
//   r = v_w_b,   information I / sigma_v^2,
// sigma_v = zupt.velocity_sigma. Its Jacobian is I on the velocity
// variables of the keyframe (state.h's order), zero elsewhere.
#pragma once

#include <Eigen/Core>

#include "navion/golden/be/state.h"

namespace navion::golden::be {

using Mat3x15 = Eigen::Matrix<double, 3, 15>;

class ZeroVelocityFactor {
 public:
  explicit ZeroVelocityFactor(double sigma_v) : sigma_v_(sigma_v) {}

  // Unwhitened residual.
  Vec3 residual(const KeyframeState& x) const { return x.v_w_b; }
  // Residual and its Jacobian with respect to dx.
  Vec3 linearize(const KeyframeState& x, Mat3x15& J) const;
  double sigma() const { return sigma_v_; }
  double cost(const KeyframeState& x) const;

 private:
  double sigma_v_;
};

}  // namespace navion::golden::be
