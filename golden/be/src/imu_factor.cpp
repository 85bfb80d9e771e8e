#include "navion/golden/be/imu_factor.h"

#include <Eigen/Cholesky>

#include "navion/golden/ife/so3.h"

namespace navion::golden::be {

namespace {
// Residual row offsets (the preintegration's covariance order is R, v, p).
constexpr int rR = 0, rV = 3, rP = 6, rBg = 9, rBa = 12;
}  // namespace

ImuFactor::ImuFactor(const ife::Preintegration& pim) : pim_(pim) {
  Mat15 cov = Mat15::Zero();
  cov.block<9, 9>(0, 0) = pim.covariance();
  const double T = pim.delta_t();
  const auto& p = pim.params();
  cov.block<3, 3>(rBg, rBg).diagonal().setConstant(p.gyro_random_walk * p.gyro_random_walk * T);
  cov.block<3, 3>(rBa, rBa).diagonal().setConstant(p.accel_random_walk * p.accel_random_walk * T);
  // Information = cov^-1 = U^T U with U = L^-1 where cov = L L^T... use the
  // Cholesky of the information directly for symmetry.
  const Mat15 info = cov.ldlt().solve(Mat15::Identity());
  const Mat15 sym = 0.5 * (info + info.transpose());
  sqrt_info_ = sym.llt().matrixU();
}

Vec15 ImuFactor::residual(const KeyframeState& i, const KeyframeState& j) const {
  Mat15x30 J;
  return linearize(i, j, J);
}

Vec15 ImuFactor::linearize(const KeyframeState& i, const KeyframeState& j, Mat15x30& J) const {
  const double T = pim_.delta_t();
  const Vec3 g(0.0, 0.0, -pim_.params().gravity);
  const Vec3 dbg = i.bg - pim_.bias_gyro();
  const ife::Deltas d = pim_.corrected(i.bg, i.ba);
  const Mat3 RiT = i.R_w_b.transpose();

  const Mat3 E = d.R.transpose() * RiT * j.R_w_b;
  const Vec3 phi = so3::Log(E);
  const Vec3 dv_w = j.v_w_b - i.v_w_b - g * T;
  const Vec3 dp_w = j.p_w_b - i.p_w_b - i.v_w_b * T - 0.5 * g * T * T;
  Vec15 r;
  r.segment<3>(rR) = phi;
  r.segment<3>(rV) = RiT * dv_w - d.v;
  r.segment<3>(rP) = RiT * dp_w - d.p;
  r.segment<3>(rBg) = j.bg - i.bg;
  r.segment<3>(rBa) = j.ba - i.ba;

  const Mat3 Jri = so3::right_jacobian_inverse(phi);
  const Mat3 I = Mat3::Identity();
  constexpr int j0 = kStateDim;  // columns of state j
  J.setZero();
  // Rotation residual.
  J.block<3, 3>(rR, kRot) = -Jri * j.R_w_b.transpose() * i.R_w_b;
  J.block<3, 3>(rR, j0 + kRot) = Jri;
  // dR(bg) = dR0 Exp(Jg dbg): d rR / d bg_i = -Jri Exp(rR)^T Jr(Jg dbg) Jg.
  J.block<3, 3>(rR, kBg) =
      -Jri * so3::Exp(phi).transpose() * so3::right_jacobian(pim_.dR_dbg() * dbg) * pim_.dR_dbg();
  // Velocity residual.
  J.block<3, 3>(rV, kRot) = so3::hat(RiT * dv_w);
  J.block<3, 3>(rV, kVel) = -RiT;
  J.block<3, 3>(rV, j0 + kVel) = RiT;
  J.block<3, 3>(rV, kBg) = -pim_.dv_dbg();
  J.block<3, 3>(rV, kBa) = -pim_.dv_dba();
  // Position residual.
  J.block<3, 3>(rP, kRot) = so3::hat(RiT * dp_w);
  J.block<3, 3>(rP, kPos) = -RiT;
  J.block<3, 3>(rP, kVel) = -RiT * T;
  J.block<3, 3>(rP, j0 + kPos) = RiT;
  J.block<3, 3>(rP, kBg) = -pim_.dp_dbg();
  J.block<3, 3>(rP, kBa) = -pim_.dp_dba();
  // Bias random walk.
  J.block<3, 3>(rBg, kBg) = -I;
  J.block<3, 3>(rBg, j0 + kBg) = I;
  J.block<3, 3>(rBa, kBa) = -I;
  J.block<3, 3>(rBa, j0 + kBa) = I;
  return r;
}

double ImuFactor::cost(const KeyframeState& i, const KeyframeState& j) const {
  return 0.5 * (sqrt_info_ * residual(i, j)).squaredNorm();
}

}  // namespace navion::golden::be
