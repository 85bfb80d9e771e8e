#include "navion/eval/align.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/SVD>

namespace navion::eval {

Alignment parse_alignment(const std::string& name) {
  if (name == "none") return Alignment::kNone;
  if (name == "se3") return Alignment::kSE3;
  if (name == "sim3") return Alignment::kSim3;
  if (name == "posyaw") return Alignment::kPosYaw;
  throw std::invalid_argument("unknown alignment '" + name +
                              "' (choose none, se3, sim3 or posyaw)");
}

std::string to_string(Alignment a) {
  switch (a) {
    case Alignment::kNone:
      return "none";
    case Alignment::kSE3:
      return "se3";
    case Alignment::kSim3:
      return "sim3";
    case Alignment::kPosYaw:
      return "posyaw";
  }
  return "?";
}

Similarity umeyama(const Eigen::Matrix3Xd& est, const Eigen::Matrix3Xd& gt, bool with_scale) {
  const Eigen::Index n = est.cols();
  if (n != gt.cols()) throw std::invalid_argument("umeyama: point sets differ in size");
  if (n < 3) throw std::invalid_argument("umeyama: need at least 3 matched poses");
  const Eigen::Vector3d me = est.rowwise().mean(), mg = gt.rowwise().mean();
  const Eigen::Matrix3Xd ec = est.colwise() - me, gc = gt.colwise() - mg;
  const Eigen::Matrix3d cov = gc * ec.transpose() / static_cast<double>(n);
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;
  Similarity T;
  T.R = svd.matrixU() * S * svd.matrixV().transpose();
  if (with_scale) {
    const double var_e = ec.squaredNorm() / static_cast<double>(n);
    if (var_e <= 0) throw std::invalid_argument("umeyama: estimate positions do not move");
    T.s = (svd.singularValues().asDiagonal() * S).trace() / var_e;
  }
  T.t = mg - T.s * T.R * me;
  return T;
}

Similarity align_position_yaw(const Eigen::Matrix3Xd& est, const Eigen::Matrix3Xd& gt) {
  const Eigen::Index n = est.cols();
  if (n != gt.cols()) throw std::invalid_argument("align_position_yaw: point sets differ in size");
  if (n < 2) throw std::invalid_argument("align_position_yaw: need at least 2 matched poses");
  const Eigen::Vector3d me = est.rowwise().mean(), mg = gt.rowwise().mean();
  double a = 0, b = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d e = est.col(i) - me, g = gt.col(i) - mg;
    a += g.x() * e.x() + g.y() * e.y();
    b += g.y() * e.x() - g.x() * e.y();
  }
  Similarity T;
  T.R = Eigen::AngleAxisd(std::atan2(b, a), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.t = mg - T.R * me;
  return T;
}

Similarity align(const Eigen::Matrix3Xd& est, const Eigen::Matrix3Xd& gt, Alignment how) {
  switch (how) {
    case Alignment::kNone:
      return {};
    case Alignment::kSE3:
      return umeyama(est, gt, false);
    case Alignment::kSim3:
      return umeyama(est, gt, true);
    case Alignment::kPosYaw:
      return align_position_yaw(est, gt);
  }
  return {};
}

}  // namespace navion::eval
