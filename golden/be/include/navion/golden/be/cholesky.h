// Cholesky factorization H = L L^T with forward and back substitution, in two
// forms that must agree:
//  - BlockCholesky works on the 15x15 blocks of a BlockSystem. A symbolic pass
//    finds the blocks of L that can be nonzero (those of H plus fill-in), and
//    the numeric pass and both substitutions visit only those, skipping every
//    structural zero (paper 4.3: the fixed sparsity pattern of H).
//  - DenseCholesky is the textbook column algorithm over every entry, the
//    reference the block form is checked against.
// Both detect a non-positive pivot (below pivot_floor times the entry's
// original diagonal) and an ill-conditioned H ((max pivot / min pivot) above
// condition_limit, pivots being the squared diagonal of L).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "navion/golden/be/linear_system.h"

namespace navion::golden::be {

enum class CholeskyStatus { kOk, kNotPositive, kIllConditioned };
const char* to_string(CholeskyStatus s);

struct CholeskyReport {
  CholeskyStatus status = CholeskyStatus::kOk;
  int failed_row = -1;  // row of the first bad pivot (kNotPositive)
  double min_pivot = 0, max_pivot = 0;
  double condition() const { return min_pivot > 0 ? max_pivot / min_pivot : 0.0; }
  // Work of the block form, in 15x15 block operations.
  long block_products = 0;    // L_ik L_jk^T products performed
  long skipped_products = 0;  // products a dense block algorithm would do on structural zeros
  int nonzero_blocks_L = 0;   // in L's lower triangle, diagonal included
};

class BlockCholesky {
 public:
  CholeskyReport factor(const BlockSystem& H, double pivot_floor = 1e-12,
                        double condition_limit = 1e14);
  // Solves H dx = e with the last successful factor.
  Eigen::VectorXd solve(const Eigen::VectorXd& e) const;
  Eigen::MatrixXd L_dense() const;
  // Symbolic pattern of L (lower blocks, row-major i*(i+1)/2 + j).
  bool nonzero(int i, int j) const { return nz_[idx(i, j)] != 0; }

 private:
  static std::size_t idx(int i, int j) {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(i + 1) / 2 +
           static_cast<std::size_t>(j);
  }
  int n_ = 0;
  std::vector<Mat15, Eigen::aligned_allocator<Mat15>> L_;
  std::vector<std::uint8_t> nz_;
};

class DenseCholesky {
 public:
  CholeskyReport factor(const Eigen::MatrixXd& H, double pivot_floor = 1e-12,
                        double condition_limit = 1e14);
  Eigen::VectorXd solve(const Eigen::VectorXd& e) const;
  const Eigen::MatrixXd& L() const { return L_; }

 private:
  Eigen::MatrixXd L_;
};

}  // namespace navion::golden::be
