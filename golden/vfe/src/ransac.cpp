#include "navion/golden/vfe/ransac.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace navion::golden::vfe {

const char* to_string(RansacStatus s) {
  switch (s) {
    case RansacStatus::kOk:
      return "ok";
    case RansacStatus::kTooFewPoints:
      return "too few points";
    case RansacStatus::kTooFewInliers:
      return "too few inliers";
    case RansacStatus::kLowParallax:
      return "low parallax";
  }
  return "?";
}

int ransac_iterations(double inlier_fraction, int sample, double probability, int cap) {
  const double w = std::clamp(inlier_fraction, 0.0, 1.0);
  double good = 1.0;
  for (int s = 0; s < sample; ++s) good *= w;
  if (good >= 1.0) return 1;
  if (good <= 0.0) return cap;
  // The least k with (1 - good)^k <= 1 - probability, i.e. ceil(log(1 - p) /
  // log(1 - good)), by repeated products: the chip's controller has
  // multipliers, not logarithms, and computes the same bits.
  const double miss = 1.0 - good;
  const double target = 1.0 - probability;
  double all = 1.0;
  for (int k = 1; k < cap; ++k) {
    all *= miss;
    if (all <= target) return k;
  }
  return cap;
}

namespace {

// Mono residual of correspondence i for translation direction t: sine of the
// angle between f_curr and the epipolar plane spanned by t and R f_prev.
// Points along t (no plane) have residual 0.
double mono_residual(const Eigen::Vector3d& t, const Eigen::Vector3d& rf_prev,
                     const Eigen::Vector3d& f_curr) {
  const Eigen::Vector3d n = t.cross(rf_prev);
  const double nn = n.norm();
  if (nn < 1e-12) return 0.0;
  return std::abs(n.dot(f_curr)) / nn;
}

int count_mono(const Eigen::Vector3d& t, const std::vector<Eigen::Vector3d>& rf,
               std::span<const Eigen::Vector3d> fc, double thr, std::vector<std::uint8_t>* flags) {
  int c = 0;
  for (std::size_t i = 0; i < rf.size(); ++i) {
    const bool in = mono_residual(t, rf[i], fc[i]) < thr;
    c += in;
    if (flags) (*flags)[i] = in;
  }
  return c;
}

}  // namespace

RansacResult mono_ransac(std::span<const Eigen::Vector3d> f_prev,
                         std::span<const Eigen::Vector3d> f_curr,
                         const Eigen::Matrix3d& R_curr_prev, const GvParams& params) {
  assert(f_prev.size() == f_curr.size());
  const std::size_t n = f_prev.size();
  RansacResult res;
  res.inliers.assign(n, 0);
  if (static_cast<int>(n) < params.min_inliers_mono) return res;

  // Rotation-compensated bearings and the epipolar-plane normals; a feature
  // whose bearing does not move (parallax below the threshold) fits any t.
  std::vector<Eigen::Vector3d> rf(n), normals(n);
  std::vector<std::uint32_t> moving;
  for (std::size_t i = 0; i < n; ++i) {
    rf[i] = R_curr_prev * f_prev[i];
    normals[i] = rf[i].cross(f_curr[i]);
    if (normals[i].norm() > params.mono_threshold) moving.push_back(static_cast<std::uint32_t>(i));
  }
  if (static_cast<int>(moving.size()) < params.min_inliers_mono) {
    res.status = RansacStatus::kLowParallax;
    res.inliers.assign(n, 1);
    res.inlier_count = static_cast<int>(n);
    return res;
  }

  Rng rng(params.seed);
  const auto m = static_cast<std::uint32_t>(moving.size());
  int best = -1;
  Eigen::Vector3d best_t = Eigen::Vector3d::Zero();
  int needed = params.max_iterations;
  for (int it = 0; it < needed; ++it) {
    ++res.iterations;
    const std::uint32_t a = rng.below(m);
    std::uint32_t b = rng.below(m - 1);
    if (b >= a) ++b;
    Eigen::Vector3d t = normals[moving[a]].cross(normals[moving[b]]);
    const double tn = t.norm();
    if (tn < 1e-12) continue;  // parallel planes: degenerate sample
    t /= tn;
    const int c = count_mono(t, rf, f_curr, params.mono_threshold, nullptr);
    if (c > best) {
      best = c;
      best_t = t;
      needed = std::min(
          params.max_iterations,
          std::max(it + 1, ransac_iterations(static_cast<double>(c) / static_cast<double>(n), 2,
                                             params.probability, params.max_iterations)));
    }
  }
  if (best < 0) {
    res.status = RansacStatus::kTooFewInliers;
    return res;
  }
  count_mono(best_t, rf, f_curr, params.mono_threshold, &res.inliers);
  // Least squares over the inliers: t is the normal direction least seen,
  // the eigenvector of sum n n^T (unit normals) with the smallest eigenvalue.
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double nn = normals[i].norm();
    if (res.inliers[i] && nn > params.mono_threshold)
      A += normals[i] * normals[i].transpose() / (nn * nn);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
  Eigen::Vector3d t = es.eigenvectors().col(0);
  best = count_mono(t, rf, f_curr, params.mono_threshold, &res.inliers);
  // Sign: points in front of both cameras. lambda_c f_curr = lambda_p R f_prev + t.
  int front = 0, back = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!res.inliers[i] || normals[i].norm() <= params.mono_threshold) continue;
    Eigen::Matrix<double, 3, 2> M;
    M.col(0) = rf[i];
    M.col(1) = -f_curr[i];
    const Eigen::Vector2d lambda = (M.transpose() * M).ldlt().solve(M.transpose() * (-t));
    if (lambda[0] > 0 && lambda[1] > 0) ++front;
    if (lambda[0] < 0 && lambda[1] < 0) ++back;
  }
  if (back > front) t = -t;
  res.translation = t;
  res.inlier_count = best;
  res.status = best >= params.min_inliers_mono ? RansacStatus::kOk : RansacStatus::kTooFewInliers;
  return res;
}

RansacResult stereo_ransac(std::span<const Eigen::Vector3d> p_prev,
                           std::span<const Eigen::Vector3d> p_curr,
                           const Eigen::Matrix3d& R_curr_prev, const GvParams& params) {
  assert(p_prev.size() == p_curr.size());
  const std::size_t n = p_prev.size();
  RansacResult res;
  res.inliers.assign(n, 0);
  if (static_cast<int>(n) < params.min_inliers_stereo || n == 0) return res;
  // Each match alone proposes t_i = p_curr - R p_prev.
  std::vector<Eigen::Vector3d> ti(n);
  for (std::size_t i = 0; i < n; ++i) ti[i] = p_curr[i] - R_curr_prev * p_prev[i];
  const double thr2 = params.stereo_threshold * params.stereo_threshold;
  const auto count = [&](const Eigen::Vector3d& t, std::vector<std::uint8_t>* flags) {
    int c = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const bool in = (ti[i] - t).squaredNorm() < thr2;
      c += in;
      if (flags) (*flags)[i] = in;
    }
    return c;
  };
  Rng rng(params.seed);
  int best = -1;
  Eigen::Vector3d best_t = Eigen::Vector3d::Zero();
  int needed = params.max_iterations;
  for (int it = 0; it < needed; ++it) {
    ++res.iterations;
    const Eigen::Vector3d& t = ti[rng.below(static_cast<std::uint32_t>(n))];
    const int c = count(t, nullptr);
    if (c > best) {
      best = c;
      best_t = t;
      needed = std::min(
          params.max_iterations,
          std::max(it + 1, ransac_iterations(static_cast<double>(c) / static_cast<double>(n), 1,
                                             params.probability, params.max_iterations)));
    }
  }
  count(best_t, &res.inliers);
  // Least squares over the inliers of the best sample (the mean of their
  // t_i); its own inliers are the reported set. Repeated while the set grows.
  std::vector<std::uint8_t> refined(n, 0);
  for (int round = 0; round < 3; ++round) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i)
      if (res.inliers[i]) mean += ti[i];
    mean /= std::max(best, 1);
    const int c = count(mean, &refined);
    if (round > 0 && c < best) break;
    best = c;
    best_t = mean;
    res.inliers = refined;
  }
  res.translation = best_t;
  res.inlier_count = best;
  res.status = best >= params.min_inliers_stereo ? RansacStatus::kOk : RansacStatus::kTooFewInliers;
  return res;
}

}  // namespace navion::golden::vfe
