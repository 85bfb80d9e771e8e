// The linear system H dx = e of one Gauss-Newton step, stored as 15x15 blocks
// (one block row and column per keyframe of the window, the layout of the
// chip's linear solver memory). Only the lower triangle (i >= j) is kept, and
// every block carries a structural flag: a block no factor touched is a
// structural zero that the factorization skips.
//
// Sign convention: each factor with whitened residual r(x) and Jacobian J
// adds J^T J to H and -J^T r to e, so dx solves the normal equations of
// min |r + J dx|^2.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "navion/golden/be/state.h"

namespace navion::golden::be {

class BlockSystem {
 public:
  explicit BlockSystem(int blocks = 0) { reset(blocks); }

  // n blocks of 15, all structurally zero.
  void reset(int blocks);

  int blocks() const { return n_; }
  int dim() const { return n_ * kStateDim; }

  bool nonzero(int i, int j) const {
    return i >= j ? nz_[index(i, j)] != 0 : nz_[index(j, i)] != 0;
  }
  // Lower-triangle block, i >= j.
  const Mat15& block(int i, int j) const { return blocks_[index(i, j)]; }
  Mat15& block(int i, int j);  // marks it nonzero

  // Adds the (rows x cols) matrix m at element offsets (ri, ci) of block
  // (i, j), and its transpose at the mirrored place (H stays symmetric; for
  // i == j, m must be a symmetric sub-block on the diagonal or an
  // off-diagonal sub-block that is added together with its transpose).
  void add(int i, int ri, int j, int ci, const Eigen::Ref<const Eigen::MatrixXd>& m);
  // Adds a dense symmetric matrix over the 15-blocks listed in `slots`
  // (distinct; m is 15 * slots.size() square).
  void add_dense(const std::vector<int>& slots, const Eigen::Ref<const Eigen::MatrixXd>& m);

  Eigen::VectorXd& e() { return e_; }
  const Eigen::VectorXd& e() const { return e_; }

  // Adds lambda_rel * diag(H) + lambda_abs to the diagonal.
  void damp(double lambda_rel, double lambda_abs);

  int nonzero_blocks() const;     // in the lower triangle, diagonal included
  Eigen::MatrixXd dense() const;  // full symmetric H
  // A system from a dense symmetric matrix; blocks whose entries are all zero
  // stay structural zeros.
  static BlockSystem from_dense(const Eigen::MatrixXd& H, const Eigen::VectorXd& e);

 private:
  static std::size_t index(int i, int j) {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(i + 1) / 2 +
           static_cast<std::size_t>(j);
  }
  int n_ = 0;
  std::vector<Mat15, Eigen::aligned_allocator<Mat15>> blocks_;
  std::vector<std::uint8_t> nz_;
  Eigen::VectorXd e_;
};

}  // namespace navion::golden::be
