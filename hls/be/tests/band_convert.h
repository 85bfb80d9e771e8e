// Conversions between golden's BlockSystem / dense Eigen matrices and the
// kernels' fixed-pattern storage, for the tests.
#pragma once

#include <Eigen/Core>

#include "navion/golden/be/linear_system.h"
#include "navion/be/be_band.h"

namespace navion::test {

namespace bk = navion::kernels::be;

// Copies the first n keyframes of H into s; returns the number of nonzero
// entries of H that fall outside the pattern (they are not copied).
template <class Sys>
int band_from_dense(Sys& s, const Eigen::MatrixXd& H, const Eigen::VectorXd& e, int n) {
  using L = typename Sys::layout;
  bk::band_clear(s);
  int outside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j)
      for (int r = 0; r < bk::kS; ++r)
        for (int c = 0; c < bk::kS; ++c) {
          const double v = H(i * bk::kS + r, j * bk::kS + c);
          if (L::in_band(i, j) && r < L::rows(i, j)) {
            s.h[bk::band_word<Sys>(i, r, j, c)] = v;
          } else if (v != 0.0) {
            ++outside;
          }
        }
  for (int k = 0; k < n * bk::kS; ++k) s.e[k] = e(k);
  return outside;
}

// The symmetric matrix (or, after band_cholesky, L with lower = true).
template <class Sys>
Eigen::MatrixXd band_to_dense(const Sys& s, int n, bool lower = false) {
  using L = typename Sys::layout;
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n * bk::kS, n * bk::kS);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      if (!L::in_band(i, j)) continue;
      for (int r = 0; r < L::rows(i, j); ++r)
        for (int c = 0; c < bk::kS; ++c) {
          const double v = static_cast<double>(s.h[bk::band_word<Sys>(i, r, j, c)]);
          H(i * bk::kS + r, j * bk::kS + c) = v;
          if (!lower) H(j * bk::kS + c, i * bk::kS + r) = v;
        }
    }
  return H;
}

template <class Sys>
Eigen::VectorXd band_e(const Sys& s, int n) {
  Eigen::VectorXd e(n * bk::kS);
  for (int k = 0; k < n * bk::kS; ++k) e(k) = static_cast<double>(s.e[k]);
  return e;
}

inline double rel_fro(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double nb = b.norm();
  return nb > 0 ? (a - b).norm() / nb : (a - b).norm();
}

}  // namespace navion::test
