// Cholesky factorization H = L L^T and the two triangular solves, in the
// two forms of golden/be/src/cholesky.cpp:
//  - band_cholesky works in place on the fixed-pattern storage (be_band.h):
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
#include "navion/be/be_band.h"
#include "navion/ife/ife_math.h"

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
  if (rep.status == kCholOk && rep.min_pivot > T(0.0) &&
      rep.max_pivot / rep.min_pivot > condition_limit)
    rep.status = kCholIllConditioned;
}

// In place: the first n keyframes of s.h become L. On failure s.h is partly
// overwritten.
//
// Every entry is the dot product of golden's column algorithm, its terms
// subtracted one by one in the same order (so the bits are those of the
// plain triple loop); for the hardware the dot products of 3 x 3 (or 3 x 1)
// neighbouring entries run side by side in one pipelined loop: the loop
// carries 9 (3) independent sums, each through its own FP64 subtract, at an
// II of 3 (the subtract's recurrence), so 3 terms start per cycle. One
// operand of each product comes from s.h (3 reads per iteration on its one
// port), the other from a local copy of the block row it is multiplied
// with (B: L_jk; Ljj: the diagonal block being factored).
template <class T, class Sys>
chol_report<T> band_cholesky(Sys& s, int n, T pivot_floor, T condition_limit) {
  using L = typename Sys::layout;
  chol_report<T> rep{kCholOk, -1, T(0.0), T(0.0)};
  T D[kS * kS];
  T diag0[kS];
  T B[kS * kS];
  T Ljj[kS * kS];
chol_columns:
  for (int j = 0; j < n; ++j) {
    const int jj = L::offset(j, j);
    for (int r = 0; r < kS; ++r) {
      diag0[r] = s.h[jj + r * kS + r];
      for (int c = 0; c <= r; ++c) D[r * kS + c] = s.h[jj + r * kS + c];
    }
    const int k0 = j - L::kBand > 0 ? j - L::kBand : 0;
    const int i1 = j + L::kBand < n - 1 ? j + L::kBand : n - 1;
    // For each block L_jk left of the diagonal: D -= L_jk L_jk^T and, for
    // every block row i below with L_ik in the pattern, H_ij -= L_ik L_jk^T.
    // (Per entry the k are visited in ascending order, as golden's.)
  chol_k:
    for (int k = k0; k < j; ++k) {
      const int rjk = L::rows(j, k), ojk = L::offset(j, k);
    chol_copy_b:
      NAVION_PIPELINE(1)
      for (int q = 0; q < rjk * kS; ++q) B[q] = s.h[ojk + q];
    chol_diag_update:
      for (int r0 = 0; r0 < rjk; r0 += 3) {
        const int a0 = ojk + r0 * kS, a1 = a0 + kS, a2 = a1 + kS;
        for (int c0 = 0; c0 < r0; c0 += 3) {
          const int d0 = r0 * kS + c0, d1 = d0 + kS, d2 = d1 + kS;
          T s00 = D[d0], s01 = D[d0 + 1], s02 = D[d0 + 2];
          T s10 = D[d1], s11 = D[d1 + 1], s12 = D[d1 + 2];
          T s20 = D[d2], s21 = D[d2 + 1], s22 = D[d2 + 2];
          const int b0 = c0 * kS, b1 = b0 + kS, b2 = b1 + kS;
        chol_diag_tile:
          NAVION_PIPELINE(3)
          for (int t = 0; t < kS; ++t) {
            const T x0 = s.h[a0 + t], x1 = s.h[a1 + t], x2 = s.h[a2 + t];
            const T y0 = B[b0 + t], y1 = B[b1 + t], y2 = B[b2 + t];
            s00 = s00 - x0 * y0, s01 = s01 - x0 * y1, s02 = s02 - x0 * y2;
            s10 = s10 - x1 * y0, s11 = s11 - x1 * y1, s12 = s12 - x1 * y2;
            s20 = s20 - x2 * y0, s21 = s21 - x2 * y1, s22 = s22 - x2 * y2;
          }
          D[d0] = s00, D[d0 + 1] = s01, D[d0 + 2] = s02;
          D[d1] = s10, D[d1 + 1] = s11, D[d1 + 2] = s12;
          D[d2] = s20, D[d2 + 1] = s21, D[d2 + 2] = s22;
        }
        // The tile on the diagonal: its 6 lower entries.
        const int d0 = r0 * kS + r0, d1 = d0 + kS, d2 = d1 + kS;
        T s00 = D[d0], s10 = D[d1], s11 = D[d1 + 1], s20 = D[d2], s21 = D[d2 + 1], s22 = D[d2 + 2];
        const int b0 = r0 * kS, b1 = b0 + kS, b2 = b1 + kS;
      chol_diag_tri:
        NAVION_PIPELINE(3)
        for (int t = 0; t < kS; ++t) {
          const T x0 = s.h[a0 + t], x1 = s.h[a1 + t], x2 = s.h[a2 + t];
          const T y0 = B[b0 + t], y1 = B[b1 + t], y2 = B[b2 + t];
          s00 = s00 - x0 * y0;
          s10 = s10 - x1 * y0, s11 = s11 - x1 * y1;
          s20 = s20 - x2 * y0, s21 = s21 - x2 * y1, s22 = s22 - x2 * y2;
        }
        D[d0] = s00, D[d1] = s10, D[d1 + 1] = s11, D[d2] = s20, D[d2 + 1] = s21, D[d2 + 2] = s22;
      }
      const int ik1 = k + L::kBand < i1 ? k + L::kBand : i1;
    chol_offdiag_update:
      for (int i = j + 1; i <= ik1; ++i) {
        const int rik = L::rows(i, k), oik = L::offset(i, k), oij = L::offset(i, j);
        for (int r0 = 0; r0 < rik; r0 += 3) {
          const int a0 = oik + r0 * kS, a1 = a0 + kS, a2 = a1 + kS;
          for (int c0 = 0; c0 < rjk; c0 += 3) {
            const int d0 = oij + r0 * kS + c0, d1 = d0 + kS, d2 = d1 + kS;
            T s00 = s.h[d0], s01 = s.h[d0 + 1], s02 = s.h[d0 + 2];
            T s10 = s.h[d1], s11 = s.h[d1 + 1], s12 = s.h[d1 + 2];
            T s20 = s.h[d2], s21 = s.h[d2 + 1], s22 = s.h[d2 + 2];
            const int b0 = c0 * kS, b1 = b0 + kS, b2 = b1 + kS;
          chol_offdiag_tile:
            NAVION_PIPELINE(3)
            for (int t = 0; t < kS; ++t) {
              const T x0 = s.h[a0 + t], x1 = s.h[a1 + t], x2 = s.h[a2 + t];
              const T y0 = B[b0 + t], y1 = B[b1 + t], y2 = B[b2 + t];
              s00 = s00 - x0 * y0, s01 = s01 - x0 * y1, s02 = s02 - x0 * y2;
              s10 = s10 - x1 * y0, s11 = s11 - x1 * y1, s12 = s12 - x1 * y2;
              s20 = s20 - x2 * y0, s21 = s21 - x2 * y1, s22 = s22 - x2 * y2;
            }
            s.h[d0] = s00, s.h[d0 + 1] = s01, s.h[d0 + 2] = s02;
            s.h[d1] = s10, s.h[d1 + 1] = s11, s.h[d1 + 2] = s12;
            s.h[d2] = s20, s.h[d2 + 1] = s21, s.h[d2 + 2] = s22;
          }
        }
      }
    }
    // Dense Cholesky of the diagonal block, into L_jj (and its copy Ljj).
  chol_diag_factor:
    for (int c = 0; c < kS; ++c) {
      T d = D[c * kS + c];
      NAVION_PIPELINE(1)
      for (int k = 0; k < c; ++k) d = d - Ljj[c * kS + k] * Ljj[c * kS + k];
      if (!chol_accept(rep, d, diag0[c], pivot_floor, j * kS + c)) return rep;
      const T l = ksqrt(d);
      s.h[jj + c * kS + c] = l;
      Ljj[c * kS + c] = l;
      const int lc = c * kS;
      int r = c + 1;
    chol_diag_rows3:
      for (; r + 2 < kS; r += 3) {
        const int a0 = jj + r * kS, a1 = a0 + kS, a2 = a1 + kS;
        T s0 = D[r * kS + c], s1 = D[(r + 1) * kS + c], s2 = D[(r + 2) * kS + c];
        NAVION_PIPELINE(3)
        for (int k = 0; k < c; ++k) {
          const T y = Ljj[lc + k];
          s0 = s0 - s.h[a0 + k] * y, s1 = s1 - s.h[a1 + k] * y, s2 = s2 - s.h[a2 + k] * y;
        }
        const T q0 = s0 / l, q1 = s1 / l, q2 = s2 / l;
        s.h[a0 + c] = q0, s.h[a1 + c] = q1, s.h[a2 + c] = q2;
        Ljj[r * kS + c] = q0, Ljj[(r + 1) * kS + c] = q1, Ljj[(r + 2) * kS + c] = q2;
      }
    chol_diag_rows1:
      for (; r < kS; ++r) {
        T acc = D[r * kS + c];
        NAVION_PIPELINE(1)
        for (int k = 0; k < c; ++k) acc = acc - s.h[jj + r * kS + k] * Ljj[lc + k];
        const T q = acc / l;
        s.h[jj + r * kS + c] = q;
        Ljj[r * kS + c] = q;
      }
      for (int u = 0; u < c; ++u) s.h[jj + u * kS + c] = T(0.0);  // upper part of L_jj
    }
    // Off-diagonal blocks of column j: L_ij = S L_jj^-T, row by row
    // (forward substitution), three rows side by side; each entry scaled by
    // the reciprocal of L_jj's pivot (computed once per column).
    T rp[kS];
  chol_recip:
    for (int c = 0; c < kS; ++c) rp[c] = T(1.0) / Ljj[c * kS + c];
  chol_offdiag:
    for (int i = j + 1; i <= i1; ++i) {
      const int ri = L::rows(i, j), oij = L::offset(i, j);
      // Six rows side by side (one pipeline fill for both triples), then
      // the last three of a 15-row block.
      int r0 = 0;
    chol_offdiag_solve6:
      for (; r0 + 5 < ri; r0 += 6) {
        const int a0 = oij + r0 * kS;
        for (int c = 0; c < kS; ++c) {
          T sv[6];
          NAVION_UNROLL_FULL
          for (int u = 0; u < 6; ++u) sv[u] = s.h[a0 + u * kS + c];
          const int lc = c * kS;
        chol_offdiag_solve_dot6:
          NAVION_PIPELINE(6)
          for (int t = 0; t < c; ++t) {
            const T y = Ljj[lc + t];
            NAVION_UNROLL_FULL
            for (int u = 0; u < 6; ++u) sv[u] = sv[u] - s.h[a0 + u * kS + t] * y;
          }
          const T p = rp[c];
          NAVION_UNROLL_FULL
          for (int u = 0; u < 6; ++u) s.h[a0 + u * kS + c] = sv[u] * p;
        }
      }
    chol_offdiag_solve:
      for (; r0 < ri; r0 += 3) {
        const int a0 = oij + r0 * kS, a1 = a0 + kS, a2 = a1 + kS;
        for (int c = 0; c < kS; ++c) {
          T s0 = s.h[a0 + c], s1 = s.h[a1 + c], s2 = s.h[a2 + c];
          const int lc = c * kS;
        chol_offdiag_solve_dot:
          NAVION_PIPELINE(3)
          for (int t = 0; t < c; ++t) {
            const T y = Ljj[lc + t];
            s0 = s0 - s.h[a0 + t] * y, s1 = s1 - s.h[a1 + t] * y, s2 = s2 - s.h[a2 + t] * y;
          }
          const T p = rp[c];
          const T q0 = s0 * p, q1 = s1 * p, q2 = s2 * p;
          s.h[a0 + c] = q0, s.h[a1 + c] = q1, s.h[a2 + c] = q2;
        }
      }
    }
  }
  chol_finish(rep, condition_limit);
  return rep;
}

// Solves L L^T x = e in place on e (the first 15 n entries) with L from
// band_cholesky. The off-diagonal blocks' dot products run three rows
// (forward) or three columns (backward) side by side, each in its own
// order of terms as the plain loops.
template <class T, class Sys>
void band_solve(const Sys& s, int n, T* x) {
  using L = typename Sys::layout;
solve_forward:
  for (int i = 0; i < n; ++i) {
    const int k0 = i - L::kBand > 0 ? i - L::kBand : 0;
    for (int k = k0; k < i; ++k) {
      const int rk = L::rows(i, k), ok = L::offset(i, k);
    solve_forward_rows:
      for (int r = 0; r < rk; r += 3) {
        const int a0 = ok + r * kS, a1 = a0 + kS, a2 = a1 + kS;
        T s0 = x[i * kS + r], s1 = x[i * kS + r + 1], s2 = x[i * kS + r + 2];
        NAVION_PIPELINE(3)
        for (int t = 0; t < kS; ++t) {
          const T y = x[k * kS + t];
          s0 = s0 - s.h[a0 + t] * y, s1 = s1 - s.h[a1 + t] * y, s2 = s2 - s.h[a2 + t] * y;
        }
        x[i * kS + r] = s0, x[i * kS + r + 1] = s1, x[i * kS + r + 2] = s2;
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
    solve_backward_cols:
      for (int c = 0; c < kS; c += 3) {
        T s0 = x[i * kS + c], s1 = x[i * kS + c + 1], s2 = x[i * kS + c + 2];
        NAVION_PIPELINE(3)
        for (int r = 0; r < rk; ++r) {
          const T y = x[k * kS + r];
          const int a = ok + r * kS + c;
          s0 = s0 - s.h[a] * y, s1 = s1 - s.h[a + 1] * y, s2 = s2 - s.h[a + 2] * y;
        }
        x[i * kS + c] = s0, x[i * kS + c + 1] = s1, x[i * kS + c + 2] = s2;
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
