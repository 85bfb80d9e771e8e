// Cholesky factorization H = L L^T and the two triangular solves, in the
// two forms of golden/be/src/cholesky.cpp:
//  - band_cholesky works in place on the fixed-pattern storage (band.h):
//    left-looking by block columns, visiting only the blocks of the pattern
//    and, inside the far blocks, only their 6 pose rows (no fill leaves the
//    pattern: the far rows of L stay the pose rows);
//  - dense_cholesky is the column algorithm over all entries of an
//    (15 n)^2 array, the comparison.
// Both check each pivot as golden: it must exceed pivot_floor times the
// entry's original diagonal (else kNotPositive at that row), and
// max/min pivot above condition_limit is kIllConditioned.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/kernels/be/band.h"
#include "navion/kernels/ife/math.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

using kmath::ksqrt;

enum chol_status : int { kCholOk = 0, kCholNotPositive = 1, kCholIllConditioned = 2 };

template <class T>
struct chol_report {
  int status;
  int failed_row;
  T min_pivot, max_pivot;
};

template <class T>
NAVION_INLINE bool chol_accept(chol_report<T>& rep, T d, T original_diag, T floor, int row) {
  T scale = original_diag < T(0.0) ? -original_diag : original_diag;
  if (scale < T(2.2250738585072014e-308)) scale = T(2.2250738585072014e-308);
  if (!(d > floor * scale)) {
    rep.status = kCholNotPositive;
    rep.failed_row = row;
    return false;
  }
  if (rep.min_pivot == T(0.0) || d < rep.min_pivot) rep.min_pivot = d;
  if (d > rep.max_pivot) rep.max_pivot = d;
  return true;
}

template <class T>
NAVION_INLINE void chol_finish(chol_report<T>& rep, T condition_limit) {
  if (rep.status == kCholOk && rep.min_pivot > T(0.0) && rep.max_pivot / rep.min_pivot > condition_limit)
    rep.status = kCholIllConditioned;
}

// In place: the first n keyframes of s.h become L. On failure s.h is partly
// overwritten.
template <class T, class Sys>
chol_report<T> band_cholesky(Sys& s, int n, T pivot_floor, T condition_limit) {
  using L = typename Sys::layout;
  chol_report<T> rep{kCholOk, -1, T(0.0), T(0.0)};
  T D[kS * kS];
  T diag0[kS];
chol_columns:
  for (int j = 0; j < n; ++j) {
    const int jj = L::offset(j, j);
    for (int r = 0; r < kS; ++r) {
      diag0[r] = s.h[jj + r * kS + r];
      for (int c = 0; c <= r; ++c) D[r * kS + c] = s.h[jj + r * kS + c];
    }
    // D -= sum_k L_jk L_jk^T over the blocks left of the diagonal.
    const int k0 = j - L::kBand > 0 ? j - L::kBand : 0;
  chol_diag_update:
    for (int k = k0; k < j; ++k) {
      const int rk = L::rows(j, k), ok = L::offset(j, k);
      for (int r = 0; r < rk; ++r)
        for (int c = 0; c <= r; ++c) {
          T acc = D[r * kS + c];
          NAVION_PIPELINE(1)
          for (int t = 0; t < kS; ++t) acc = acc - s.h[ok + r * kS + t] * s.h[ok + c * kS + t];
          D[r * kS + c] = acc;
        }
    }
    // Dense Cholesky of the diagonal block, into L_jj.
  chol_diag_factor:
    for (int c = 0; c < kS; ++c) {
      T d = D[c * kS + c];
      NAVION_PIPELINE(1)
      for (int k = 0; k < c; ++k) d = d - s.h[jj + c * kS + k] * s.h[jj + c * kS + k];
      if (!chol_accept(rep, d, diag0[c], pivot_floor, j * kS + c)) return rep;
      const T l = ksqrt(d);
      s.h[jj + c * kS + c] = l;
      for (int r = c + 1; r < kS; ++r) {
        T acc = D[r * kS + c];
        NAVION_PIPELINE(1)
        for (int k = 0; k < c; ++k) acc = acc - s.h[jj + r * kS + k] * s.h[jj + c * kS + k];
        s.h[jj + r * kS + c] = acc / l;
      }
      for (int r = 0; r < c; ++r) s.h[jj + r * kS + c] = T(0.0);  // upper part of L_jj
    }
    // Off-diagonal blocks of column j: L_ij = (H_ij - sum_k L_ik L_jk^T) L_jj^-T.
    const int i1 = j + L::kBand < n - 1 ? j + L::kBand : n - 1;
  chol_offdiag:
    for (int i = j + 1; i <= i1; ++i) {
      const int ri = L::rows(i, j), oij = L::offset(i, j);
      const int kk0 = i - L::kBand > 0 ? i - L::kBand : 0;
    chol_offdiag_update:
      for (int k = kk0; k < j; ++k) {
        const int rik = L::rows(i, k), rjk = L::rows(j, k);
        const int oik = L::offset(i, k), ojk = L::offset(j, k);
        for (int r = 0; r < rik; ++r)
          for (int c = 0; c < rjk; ++c) {
            T acc = s.h[oij + r * kS + c];
            NAVION_PIPELINE(1)
            for (int t = 0; t < kS; ++t) acc = acc - s.h[oik + r * kS + t] * s.h[ojk + c * kS + t];
            s.h[oij + r * kS + c] = acc;
          }
      }
      // X L_jj^T = S, row by row (forward substitution).
    chol_offdiag_solve:
      for (int r = 0; r < ri; ++r)
        for (int c = 0; c < kS; ++c) {
          T acc = s.h[oij + r * kS + c];
          NAVION_PIPELINE(1)
          for (int t = 0; t < c; ++t) acc = acc - s.h[oij + r * kS + t] * s.h[jj + c * kS + t];
          s.h[oij + r * kS + c] = acc / s.h[jj + c * kS + c];
        }
    }
  }
  chol_finish(rep, condition_limit);
  return rep;
}

// Solves L L^T x = e in place on e (the first 15 n entries) with L from
// band_cholesky.
template <class T, class Sys>
void band_solve(const Sys& s, int n, T* x) {
  using L = typename Sys::layout;
solve_forward:
  for (int i = 0; i < n; ++i) {
    const int k0 = i - L::kBand > 0 ? i - L::kBand : 0;
    for (int k = k0; k < i; ++k) {
      const int rk = L::rows(i, k), ok = L::offset(i, k);
      for (int r = 0; r < rk; ++r) {
        T acc = x[i * kS + r];
        NAVION_PIPELINE(1)
        for (int t = 0; t < kS; ++t) acc = acc - s.h[ok + r * kS + t] * x[k * kS + t];
        x[i * kS + r] = acc;
      }
    }
    const int oi = L::offset(i, i);
    for (int r = 0; r < kS; ++r) {
      T acc = x[i * kS + r];
      NAVION_PIPELINE(1)
      for (int t = 0; t < r; ++t) acc = acc - s.h[oi + r * kS + t] * x[i * kS + t];
      x[i * kS + r] = acc / s.h[oi + r * kS + r];
    }
  }
solve_backward:
  for (int i = n - 1; i >= 0; --i) {
    const int k1 = i + L::kBand < n - 1 ? i + L::kBand : n - 1;
    for (int k = i + 1; k <= k1; ++k) {
      const int rk = L::rows(k, i), ok = L::offset(k, i);
      for (int c = 0; c < kS; ++c) {
        T acc = x[i * kS + c];
        for (int r = 0; r < rk; ++r) acc = acc - s.h[ok + r * kS + c] * x[k * kS + r];
        x[i * kS + c] = acc;
      }
    }
    const int oi = L::offset(i, i);
    for (int r = kS - 1; r >= 0; --r) {
      T acc = x[i * kS + r];
      NAVION_PIPELINE(1)
      for (int t = r + 1; t < kS; ++t) acc = acc - s.h[oi + t * kS + r] * x[i * kS + t];
      x[i * kS + r] = acc / s.h[oi + r * kS + r];
    }
  }
}

// Dense reference: H is m x m row-major (m = 15 n), overwritten by L in its
// lower triangle (the upper triangle is cleared).
template <class T>
chol_report<T> dense_cholesky(T* H, int m, T pivot_floor, T condition_limit) {
  chol_report<T> rep{kCholOk, -1, T(0.0), T(0.0)};
dense_columns:
  for (int c = 0; c < m; ++c) {
    T d = H[c * m + c];
    NAVION_PIPELINE(1)
    for (int k = 0; k < c; ++k) d = d - H[c * m + k] * H[c * m + k];
    if (!chol_accept(rep, d, H[c * m + c], pivot_floor, c)) return rep;
    const T l = ksqrt(d);
    H[c * m + c] = l;
    for (int r = c + 1; r < m; ++r) {
      T acc = H[r * m + c];
      NAVION_PIPELINE(1)
      for (int k = 0; k < c; ++k) acc = acc - H[r * m + k] * H[c * m + k];
      H[r * m + c] = acc / l;
    }
    for (int r = 0; r < c; ++r) H[r * m + c] = T(0.0);
  }
  chol_finish(rep, condition_limit);
  return rep;
}

template <class T>
void dense_solve(const T* L, int m, T* x) {
dense_forward:
  for (int i = 0; i < m; ++i) {
    T acc = x[i];
    NAVION_PIPELINE(1)
    for (int k = 0; k < i; ++k) acc = acc - L[i * m + k] * x[k];
    x[i] = acc / L[i * m + i];
  }
dense_backward:
  for (int i = m - 1; i >= 0; --i) {
    T acc = x[i];
    NAVION_PIPELINE(1)
    for (int k = i + 1; k < m; ++k) acc = acc - L[k * m + i] * x[k];
    x[i] = acc / L[i * m + i];
  }
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
