#include "navion/golden/be/zero_motion_factor.h"

#include "navion/golden/ife/so3.h"

namespace navion::golden::be {

Vec6 ZeroMotionFactor::residual(const KeyframeState& i, const KeyframeState& j) const {
  Vec6 r;
  r.head<3>() = so3::Log(i.R_w_b.transpose() * j.R_w_b);
  r.tail<3>() = j.p_w_b - i.p_w_b;
  return r;
}

Vec6 ZeroMotionFactor::linearize(const KeyframeState& i, const KeyframeState& j, Mat6x30& J) const {
  const Vec6 r = residual(i, j);
  const Mat3 Jr_inv = so3::right_jacobian_inverse(r.head<3>());
  J.setZero();
  J.block<3, 3>(0, kRot) = -Jr_inv * j.R_w_b.transpose() * i.R_w_b;
  J.block<3, 3>(0, kStateDim + kRot) = Jr_inv;
  J.block<3, 3>(3, kPos) = -Mat3::Identity();
  J.block<3, 3>(3, kStateDim + kPos) = Mat3::Identity();
  return r;
}

Vec6 ZeroMotionFactor::sqrt_information() const {
  Vec6 s;
  s.head<3>().setConstant(1.0 / sigma_R_);
  s.tail<3>().setConstant(1.0 / sigma_p_);
  return s;
}

double ZeroMotionFactor::cost(const KeyframeState& i, const KeyframeState& j) const {
  return 0.5 * sqrt_information().cwiseProduct(residual(i, j)).squaredNorm();
}

}  // namespace navion::golden::be
