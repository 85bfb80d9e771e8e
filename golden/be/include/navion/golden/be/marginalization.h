// Marginalization by the Schur complement: eliminating the leading m
// variables of H dx = e leaves
//   H' = H_rr - H_rm H_mm^-1 H_mr,   e' = e_r - H_rm H_mm^-1 e_m
// on the rest (the information form of the marginal Gaussian).
#pragma once

#include <Eigen/Core>

namespace navion::golden::be {

struct SchurComplement {
  Eigen::MatrixXd H;
  Eigen::VectorXd e;
  bool regularized =
      false;  // H_mm was not positive definite: inverted on its positive eigenvalues only
};

SchurComplement schur_complement(const Eigen::MatrixXd& H, const Eigen::VectorXd& e, int m);

}  // namespace navion::golden::be
