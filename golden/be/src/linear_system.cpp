#include "navion/golden/be/linear_system.h"

#include <cassert>

namespace navion::golden::be {

void BlockSystem::reset(int blocks) {
  n_ = blocks;
  const std::size_t count =
      static_cast<std::size_t>(blocks) * static_cast<std::size_t>(blocks + 1) / 2;
  blocks_.assign(count, Mat15::Zero());
  nz_.assign(count, 0);
  e_.setZero(dim());
}

Mat15& BlockSystem::block(int i, int j) {
  assert(i >= j && i < n_ && j >= 0);
  const std::size_t k = index(i, j);
  nz_[k] = 1;
  return blocks_[k];
}

void BlockSystem::add(int i, int ri, int j, int ci, const Eigen::Ref<const Eigen::MatrixXd>& m) {
  const auto r = static_cast<int>(m.rows());
  const auto c = static_cast<int>(m.cols());
  if (i > j) {
    block(i, j).block(ri, ci, r, c) += m;
  } else if (i < j) {
    block(j, i).block(ci, ri, c, r) += m.transpose();
  } else {
    Mat15& b = block(i, i);
    b.block(ri, ci, r, c) += m;
    if (ri != ci) b.block(ci, ri, c, r) += m.transpose();
  }
}

void BlockSystem::add_dense(const std::vector<int>& slots,
                            const Eigen::Ref<const Eigen::MatrixXd>& m) {
  for (std::size_t a = 0; a < slots.size(); ++a) {
    for (std::size_t b = 0; b <= a; ++b) {
      const auto ra = static_cast<Eigen::Index>(a) * kStateDim;
      const auto rb = static_cast<Eigen::Index>(b) * kStateDim;
      const Mat15 mab = m.block<kStateDim, kStateDim>(ra, rb);
      const int i = slots[a], j = slots[b];
      // Slots are distinct, so i == j only on the diagonal (a == b).
      if (i >= j) {
        block(i, j) += mab;
      } else {
        block(j, i) += mab.transpose();
      }
    }
  }
}

void BlockSystem::damp(double lambda_rel, double lambda_abs) {
  for (int i = 0; i < n_; ++i) {
    Mat15& b = block(i, i);
    for (int k = 0; k < kStateDim; ++k) b(k, k) += lambda_rel * b(k, k) + lambda_abs;
  }
}

int BlockSystem::nonzero_blocks() const {
  int c = 0;
  for (auto f : nz_) c += f;
  return c;
}

Eigen::MatrixXd BlockSystem::dense() const {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dim(), dim());
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j <= i; ++j) {
      if (!nz_[index(i, j)]) continue;
      const Mat15& b = blocks_[index(i, j)];
      H.block<kStateDim, kStateDim>(i * kStateDim, j * kStateDim) = b;
      if (i != j) H.block<kStateDim, kStateDim>(j * kStateDim, i * kStateDim) = b.transpose();
    }
  }
  return H;
}

BlockSystem BlockSystem::from_dense(const Eigen::MatrixXd& H, const Eigen::VectorXd& e) {
  const int n = static_cast<int>(H.rows()) / kStateDim;
  BlockSystem s(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      const Mat15 b = H.block<kStateDim, kStateDim>(i * kStateDim, j * kStateDim);
      if (b.cwiseAbs().maxCoeff() > 0) s.block(i, j) = b;
    }
  }
  s.e_ = e;
  return s;
}

}  // namespace navion::golden::be
