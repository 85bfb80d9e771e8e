#include "navion/golden/be/smart_factor.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "navion/golden/ife/so3.h"

namespace navion::golden::be {

const char* to_string(LandmarkStatus s) {
  switch (s) {
    case LandmarkStatus::kValid:
      return "valid";
    case LandmarkStatus::kTooFewObservations:
      return "too few observations";
    case LandmarkStatus::kDegenerate:
      return "degenerate";
    case LandmarkStatus::kBehindCamera:
      return "behind camera";
    case LandmarkStatus::kTooFar:
      return "too far";
    case LandmarkStatus::kOutlier:
      return "outlier";
  }
  return "?";
}

Vec3 SmartVisionFactor::to_camera(const KeyframeState& x, const Vec3& p_w) const {
  return cam_.R_c_b * (x.R_w_b.transpose() * (p_w - x.p_w_b)) + cam_.t_c_b;
}

Vec3 SmartVisionFactor::residual(const KeyframeState& x, const Vec3& p_w,
                                 const VisionMeasurement& m) const {
  const Vec3 c = to_camera(x, p_w);
  const double iz = 1.0 / c.z();
  Vec3 r;
  r(0) = cam_.f * c.x() * iz + cam_.cx - m.z(0);
  r(1) = cam_.f * c.y() * iz + cam_.cy - m.z(1);
  r(2) = m.has_right ? cam_.f * (c.x() - cam_.baseline) * iz + cam_.cx_right - m.z(2) : 0.0;
  return r;
}

Vec3 SmartVisionFactor::linearize_observation(const KeyframeState& x, const Vec3& p_w,
                                              const VisionMeasurement& m, Mat36& F, Mat3& E) const {
  const Vec3 p_b = x.R_w_b.transpose() * (p_w - x.p_w_b);
  const Vec3 c = cam_.R_c_b * p_b + cam_.t_c_b;
  const double iz = 1.0 / c.z();
  const double f = cam_.f;
  Mat3 P = Mat3::Zero();  // d(u_l, v, u_r) / d p_c
  P(0, 0) = f * iz;
  P(0, 2) = -f * c.x() * iz * iz;
  P(1, 1) = f * iz;
  P(1, 2) = -f * c.y() * iz * iz;
  if (m.has_right) {
    P(2, 0) = f * iz;
    P(2, 2) = -f * (c.x() - cam_.baseline) * iz * iz;
  }
  // p_b = R^T (p_w - p): d p_b / d theta = hat(p_b), d p_b / d p = -R^T, d p_b / d p_w = R^T.
  const Mat3 PR = P * cam_.R_c_b;
  F.block<3, 3>(0, 0) = PR * so3::hat(p_b);
  F.block<3, 3>(0, 3) = -PR * x.R_w_b.transpose();
  E = PR * x.R_w_b.transpose();
  return residual(x, p_w, m);
}

bool SmartVisionFactor::refine(const std::vector<const KeyframeState*>& states,
                               const std::vector<VisionMeasurement>& obs, Vec3& p_w) const {
  Mat36 F;
  Mat3 E;
  for (int it = 0; it < params_.triangulation_iterations; ++it) {
    Mat3 A = Mat3::Zero();
    Vec3 b = Vec3::Zero();
    for (std::size_t k = 0; k < obs.size(); ++k) {
      if (to_camera(*states[k], p_w).z() <= 1e-6) return false;
      const Vec3 r = linearize_observation(*states[k], p_w, obs[k], F, E);
      A.noalias() += E.transpose() * E;
      b.noalias() += E.transpose() * r;
    }
    const Eigen::LDLT<Mat3> ldlt(A);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return false;
    const Vec3 dl = -ldlt.solve(b);
    p_w += dl;
    if (!p_w.allFinite()) return false;
    if (dl.norm() < 1e-9 * (1.0 + p_w.norm())) break;
  }
  return true;
}

LandmarkLinearization SmartVisionFactor::linearize(const std::vector<const KeyframeState*>& states,
                                                   const std::vector<VisionMeasurement>& obs,
                                                   const Vec3& p_init) const {
  LandmarkLinearization out;
  const std::size_t n = obs.size();
  for (const auto& m : obs) out.slots.push_back(m.slot);
  if (n < 2) return out;
  out.p_w = p_init;
  if (!refine(states, obs, out.p_w)) {
    out.status = LandmarkStatus::kDegenerate;
    return out;
  }
  // Checks: depth range and observation errors.
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 c = to_camera(*states[k], out.p_w);
    if (!(c.z() >= params_.min_depth)) {
      out.status = LandmarkStatus::kBehindCamera;
      return out;
    }
    if (c.norm() > params_.max_depth) {
      out.status = LandmarkStatus::kTooFar;
      return out;
    }
    out.max_error_px = std::max(out.max_error_px, residual(*states[k], out.p_w, obs[k]).norm());
  }
  if (out.max_error_px > params_.outlier_pixels) {
    out.status = LandmarkStatus::kOutlier;
    return out;
  }

  // Whitened, robustly weighted rows.
  const double inv_sigma = 1.0 / params_.pixel_sigma;
  const double k_huber = params_.huber_pixels * inv_sigma;
  std::vector<Mat36, Eigen::aligned_allocator<Mat36>> Fs(n);
  std::vector<Mat3, Eigen::aligned_allocator<Mat3>> Es(n);
  std::vector<Vec3, Eigen::aligned_allocator<Vec3>> rs(n);
  Mat3 A = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  double chi2 = 0;
  for (std::size_t k = 0; k < n; ++k) {
    Vec3 r = linearize_observation(*states[k], out.p_w, obs[k], Fs[k], Es[k]);
    r *= inv_sigma;
    const double s = r.norm();
    double w = 1.0;  // Huber weight (as iteratively reweighted least squares)
    if (k_huber > 0 && s > k_huber) {
      w = k_huber / s;
      chi2 += 2.0 * k_huber * s - k_huber * k_huber;
    } else {
      chi2 += s * s;
    }
    const double sw = std::sqrt(w) * inv_sigma;
    Fs[k] *= sw;
    Es[k] *= sw;
    rs[k] = std::sqrt(w) * r;
    A.noalias() += Es[k].transpose() * Es[k];
    b.noalias() += Es[k].transpose() * rs[k];
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(A);
  const double lmin = eig.eigenvalues()(0), lmax = eig.eigenvalues()(2);
  if (!(lmin > params_.landmark_condition * lmax) || !(lmax > 0)) {
    out.status = LandmarkStatus::kDegenerate;
    return out;
  }
  const Mat3 Ainv = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
                    eig.eigenvectors().transpose();
  const Vec3 Ainv_b = Ainv * b;

  const auto dim = static_cast<Eigen::Index>(kPoseDim * n);
  out.H.setZero(dim, dim);
  out.e.setZero(dim);
  std::vector<Eigen::Matrix<double, 6, 3>, Eigen::aligned_allocator<Eigen::Matrix<double, 6, 3>>> C(
      n),
      CA(n);
  for (std::size_t a = 0; a < n; ++a) {
    C[a] = Fs[a].transpose() * Es[a];
    CA[a] = C[a] * Ainv;
  }
  for (std::size_t a = 0; a < n; ++a) {
    const auto ra = static_cast<Eigen::Index>(kPoseDim * a);
    out.H.block<6, 6>(ra, ra).noalias() = Fs[a].transpose() * Fs[a];
    for (std::size_t c = 0; c <= a; ++c) {
      const auto rc = static_cast<Eigen::Index>(kPoseDim * c);
      const Eigen::Matrix<double, 6, 6> S = CA[a] * C[c].transpose();
      out.H.block<6, 6>(ra, rc) -= S;
      if (c != a) out.H.block<6, 6>(rc, ra) = out.H.block<6, 6>(ra, rc).transpose();
    }
    out.e.segment<6>(ra) = -(Fs[a].transpose() * rs[a] - C[a] * Ainv_b);
  }
  out.cost = 0.5 * (chi2 - b.dot(Ainv_b));
  out.status = LandmarkStatus::kValid;
  return out;
}

}  // namespace navion::golden::be
