#include "navion/golden/be/zero_velocity_factor.h"

namespace navion::golden::be {

Vec3 ZeroVelocityFactor::linearize(const KeyframeState& x, Mat3x15& J) const {
  J.setZero();
  J.block<3, 3>(0, kVel).setIdentity();
  return residual(x);
}

double ZeroVelocityFactor::cost(const KeyframeState& x) const {
  return 0.5 * residual(x).squaredNorm() / (sigma_v_ * sigma_v_);
}

}  // namespace navion::golden::be
