#include "navion/golden/be/cholesky.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navion::golden::be {

const char* to_string(CholeskyStatus s) {
  switch (s) {
    case CholeskyStatus::kOk:
      return "ok";
    case CholeskyStatus::kNotPositive:
      return "not positive definite";
    case CholeskyStatus::kIllConditioned:
      return "ill-conditioned";
  }
  return "?";
}

namespace {

// Tracks pivots; returns false on a non-positive one.
struct PivotCheck {
  double floor;
  CholeskyReport& rep;
  bool accept(double d, double original_diag, int row) {
    const double scale = std::max(std::abs(original_diag), std::numeric_limits<double>::min());
    if (!(d > floor * scale)) {  // also catches NaN
      rep.status = CholeskyStatus::kNotPositive;
      rep.failed_row = row;
      return false;
    }
    rep.min_pivot = rep.min_pivot == 0 ? d : std::min(rep.min_pivot, d);
    rep.max_pivot = std::max(rep.max_pivot, d);
    return true;
  }
};

void finish(CholeskyReport& rep, double condition_limit) {
  if (rep.status == CholeskyStatus::kOk && rep.condition() > condition_limit)
    rep.status = CholeskyStatus::kIllConditioned;
}

}  // namespace

CholeskyReport BlockCholesky::factor(const BlockSystem& H, double pivot_floor,
                                     double condition_limit) {
  CholeskyReport rep;
  PivotCheck check{pivot_floor, rep};
  n_ = H.blocks();
  const std::size_t count = static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_ + 1) / 2;
  L_.assign(count, Mat15::Zero());
  nz_.assign(count, 0);

  // Symbolic: L_ij (i > j) is nonzero if H_ij is, or if L_ik and L_jk are
  // for some k < j. Columns left to right, so L's column k is final.
  for (int j = 0; j < n_; ++j) {
    nz_[idx(j, j)] = 1;
    for (int i = j + 1; i < n_; ++i) {
      bool f = H.nonzero(i, j);
      for (int k = 0; k < j && !f; ++k) f = nz_[idx(i, k)] && nz_[idx(j, k)];
      nz_[idx(i, j)] = f;
    }
  }
  for (auto f : nz_) rep.nonzero_blocks_L += f;

  // Numeric, left-looking by block columns.
  for (int j = 0; j < n_; ++j) {
    Mat15 D = H.block(j, j);
    for (int k = 0; k < j; ++k) {
      if (!nz_[idx(j, k)]) {
        ++rep.skipped_products;
        continue;
      }
      D.noalias() -= L_[idx(j, k)] * L_[idx(j, k)].transpose();
      ++rep.block_products;
    }
    // Dense Cholesky of the diagonal block.
    Mat15& Ljj = L_[idx(j, j)];
    Ljj.setZero();
    const Mat15& Hjj = H.block(j, j);
    for (int c = 0; c < kStateDim; ++c) {
      double d = D(c, c);
      for (int k = 0; k < c; ++k) d -= Ljj(c, k) * Ljj(c, k);
      if (!check.accept(d, Hjj(c, c), j * kStateDim + c)) return rep;
      const double l = std::sqrt(d);
      Ljj(c, c) = l;
      for (int r = c + 1; r < kStateDim; ++r) {
        double s = D(r, c);
        for (int k = 0; k < c; ++k) s -= Ljj(r, k) * Ljj(c, k);
        Ljj(r, c) = s / l;
      }
    }
    // Off-diagonal blocks of column j: L_ij = (H_ij - sum_k L_ik L_jk^T) L_jj^-T.
    for (int i = j + 1; i < n_; ++i) {
      if (!nz_[idx(i, j)]) {
        rep.skipped_products += j + 1;
        continue;
      }
      Mat15 S = H.nonzero(i, j) ? H.block(i, j) : Mat15::Zero();
      for (int k = 0; k < j; ++k) {
        if (!nz_[idx(i, k)] || !nz_[idx(j, k)]) {
          ++rep.skipped_products;
          continue;
        }
        S.noalias() -= L_[idx(i, k)] * L_[idx(j, k)].transpose();
        ++rep.block_products;
      }
      // X Ljj^T = S  <=>  Ljj X^T = S^T.
      Mat15 Xt = S.transpose();
      Ljj.triangularView<Eigen::Lower>().solveInPlace(Xt);
      L_[idx(i, j)] = Xt.transpose();
      ++rep.block_products;
    }
  }
  finish(rep, condition_limit);
  return rep;
}

Eigen::VectorXd BlockCholesky::solve(const Eigen::VectorXd& e) const {
  Eigen::VectorXd y = e;
  // Forward: L y = e, block rows top to bottom.
  for (int i = 0; i < n_; ++i) {
    Vec15 yi = y.segment<kStateDim>(i * kStateDim);
    for (int k = 0; k < i; ++k)
      if (nz_[idx(i, k)]) yi.noalias() -= L_[idx(i, k)] * y.segment<kStateDim>(k * kStateDim);
    L_[idx(i, i)].triangularView<Eigen::Lower>().solveInPlace(yi);
    y.segment<kStateDim>(i * kStateDim) = yi;
  }
  // Back: L^T x = y, block rows bottom to top.
  for (int i = n_ - 1; i >= 0; --i) {
    Vec15 xi = y.segment<kStateDim>(i * kStateDim);
    for (int k = i + 1; k < n_; ++k)
      if (nz_[idx(k, i)])
        xi.noalias() -= L_[idx(k, i)].transpose() * y.segment<kStateDim>(k * kStateDim);
    L_[idx(i, i)].transpose().triangularView<Eigen::Upper>().solveInPlace(xi);
    y.segment<kStateDim>(i * kStateDim) = xi;
  }
  return y;
}

Eigen::MatrixXd BlockCholesky::L_dense() const {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n_ * kStateDim, n_ * kStateDim);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j <= i; ++j)
      if (nz_[idx(i, j)])
        L.block<kStateDim, kStateDim>(i * kStateDim, j * kStateDim) = L_[idx(i, j)];
  return L;
}

CholeskyReport DenseCholesky::factor(const Eigen::MatrixXd& H, double pivot_floor,
                                     double condition_limit) {
  CholeskyReport rep;
  PivotCheck check{pivot_floor, rep};
  const Eigen::Index n = H.rows();
  L_ = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index c = 0; c < n; ++c) {
    double d = H(c, c);
    for (Eigen::Index k = 0; k < c; ++k) d -= L_(c, k) * L_(c, k);
    if (!check.accept(d, H(c, c), static_cast<int>(c))) return rep;
    const double l = std::sqrt(d);
    L_(c, c) = l;
    for (Eigen::Index r = c + 1; r < n; ++r) {
      double s = H(r, c);
      for (Eigen::Index k = 0; k < c; ++k) s -= L_(r, k) * L_(c, k);
      L_(r, c) = s / l;
    }
  }
  finish(rep, condition_limit);
  return rep;
}

Eigen::VectorXd DenseCholesky::solve(const Eigen::VectorXd& e) const {
  const Eigen::Index n = L_.rows();
  Eigen::VectorXd y = e;
  for (Eigen::Index i = 0; i < n; ++i) {
    double s = y(i);
    for (Eigen::Index k = 0; k < i; ++k) s -= L_(i, k) * y(k);
    y(i) = s / L_(i, i);
  }
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    double s = y(i);
    for (Eigen::Index k = i + 1; k < n; ++k) s -= L_(k, i) * y(k);
    y(i) = s / L_(i, i);
  }
  return y;
}

}  // namespace navion::golden::be
