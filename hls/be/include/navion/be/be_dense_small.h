// Small dense helpers of the BE kernels: Cholesky and inverse of a
// symmetric positive definite M x M block, LDL^T solve of a 3x3 system,
// and cyclic Jacobi for the eigen-decomposition of a small symmetric matrix
// (the landmark's 3x3 information, and the marginalized block when it is
// not positive definite). Row-major arrays.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/ife/ife_math.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

using kmath::ksqrt;

// A = L L^T (lower L into L, upper cleared); false when a pivot is not
// positive (Eigen's LLT rule).
template <class T, int M>
bool cholesky_small(const T* A, T* L) {
  for (int k = 0; k < M * M; ++k) L[k] = T(0.0);
  for (int c = 0; c < M; ++c) {
    T d = A[c * M + c];
    NAVION_PIPELINE(1)
    for (int k = 0; k < c; ++k) d = d - L[c * M + k] * L[c * M + k];
    if (!(d > T(0.0))) return false;
    const T l = ksqrt(d);
    L[c * M + c] = l;
    for (int r = c + 1; r < M; ++r) {
      T s = A[r * M + c];
      NAVION_PIPELINE(1)
      for (int k = 0; k < c; ++k) s = s - L[r * M + k] * L[c * M + k];
      L[r * M + c] = s / l;
    }
  }
  return true;
}

// Solves L L^T X = B in place for the first `cols` columns of B (M rows),
// row by row: one column per pipelined iteration, the row's M terms written
// out; the terms outside the triangle have a zero factor. Each row is scaled
// by the reciprocal of its pivot. Entry (i, j) of B is B[At::at(i, j)]: the
// caller lays B out and partitions it so that the M entries of a column are
// in M banks (rows of a power-of-two length, block-partitioned by rows:
// rows_pow2<K>; or columns of a power-of-two length, cyclic: cols_pow2<K>).
template <int K>
struct rows_pow2 {
  static_assert((K & (K - 1)) == 0, "a power-of-two row length");
  // The mask keeps the index provably inside row i (j < cols <= K).
  static NAVION_INLINE int at(int i, int j) { return i * K + (j & (K - 1)); }
};
template <int K>
struct cols_pow2 {
  static_assert((K & (K - 1)) == 0, "a power-of-two column length");
  static NAVION_INLINE int at(int i, int j) { return j * K + i; }  // bank i of a cyclic-K partition
};

template <class T, int M, class At>
void cholesky_solve_small(const T* L, T* B, int cols) {
chol_forward:
  for (int i = 0; i < M; ++i) {
    T li[M];
    NAVION_UNROLL_FULL
    for (int k = 0; k < M; ++k) li[k] = k < i ? L[i * M + k] : T(0.0);
    const T rd = T(1.0) / L[i * M + i];
  chol_forward_cols:
    NAVION_PIPELINE(1)
    NAVION_INDEPENDENT  // B[i][j]: one word per iteration, rows k != i only read
        for (int j = 0; j < cols; ++j) {
      T s = B[At::at(i, j)];
      NAVION_UNROLL_FULL
      for (int k = 0; k < M; ++k) s = s - li[k] * B[At::at(k, j)];
      B[At::at(i, j)] = kmath::kcanon(s * rd);
    }
  }
chol_backward:
  for (int i = M - 1; i >= 0; --i) {
    T li[M];
    NAVION_UNROLL_FULL
    for (int k = 0; k < M; ++k) li[k] = k > i ? L[k * M + i] : T(0.0);
    const T rd = T(1.0) / L[i * M + i];
  chol_backward_cols:
    NAVION_PIPELINE(1)
    NAVION_INDEPENDENT
    for (int j = 0; j < cols; ++j) {
      T s = B[At::at(i, j)];
      NAVION_UNROLL_FULL
      for (int k = 0; k < M; ++k) s = s - li[k] * B[At::at(k, j)];
      B[At::at(i, j)] = kmath::kcanon(s * rd);
    }
  }
}

// x = A^-1 b for symmetric 3x3 A by LDL^T; false unless every D > 0.
template <class T>
bool ldlt_solve3(const T A[9], const T b[3], T x[3]) {
  const T d0 = A[0];
  if (!(d0 > T(0.0))) return false;
  const T l10 = A[3] / d0, l20 = A[6] / d0;
  const T d1 = A[4] - l10 * l10 * d0;
  if (!(d1 > T(0.0))) return false;
  const T l21 = (A[7] - l20 * l10 * d0) / d1;
  const T d2 = A[8] - l20 * l20 * d0 - l21 * l21 * d1;
  if (!(d2 > T(0.0))) return false;
  const T y0 = b[0], y1 = b[1] - l10 * y0, y2 = b[2] - l20 * y0 - l21 * y1;
  x[2] = y2 / d2;
  x[1] = y1 / d1 - l21 * x[2];
  x[0] = y0 / d0 - l10 * x[1] - l20 * x[2];
  return true;
}

// One Jacobi rotation of A (symmetric, M x M) zeroing A(p, q), applied to V.
template <class T, int M>
NAVION_INLINE void jacobi_rotate(T* A, T* V, int p, int q) {
  const T apq = A[p * M + q];
  if (apq == T(0.0)) return;
  const T tau = (A[q * M + q] - A[p * M + p]) / (T(2.0) * apq);
  const T at = tau < T(0.0) ? -tau : tau;
  T t = T(1.0) / (at + ksqrt(T(1.0) + tau * tau));
  if (tau < T(0.0)) t = -t;
  const T c = T(1.0) / ksqrt(T(1.0) + t * t), s = t * c;
  NAVION_UNROLL_FULL
  for (int k = 0; k < M; ++k) {
    const T akp = A[k * M + p], akq = A[k * M + q];
    A[k * M + p] = c * akp - s * akq;
    A[k * M + q] = s * akp + c * akq;
  }
  NAVION_UNROLL_FULL
  for (int k = 0; k < M; ++k) {
    const T apk = A[p * M + k], aqk = A[q * M + k];
    A[p * M + k] = c * apk - s * aqk;
    A[q * M + k] = s * apk + c * aqk;
  }
  NAVION_UNROLL_FULL
  for (int k = 0; k < M; ++k) {
    const T vkp = V[k * M + p], vkq = V[k * M + q];
    V[k * M + p] = c * vkp - s * vkq;
    V[k * M + q] = s * vkp + c * vkq;
  }
}

// Cyclic Jacobi: A (symmetric, overwritten) -> diag(w) = V^T A V. For
// M = 3 (the landmark's information) the sweep's three rotations are
// written out, so that A and V stay in registers.
template <class T, int M, int SWEEPS>
NAVION_INLINE void jacobi_eigen(T* A, T* V, T* w) {
  NAVION_UNROLL_FULL
  for (int k = 0; k < M * M; ++k) V[k] = T((k % (M + 1) == 0) ? 1.0 : 0.0);
jacobi_sweeps:
  for (int sweep = 0; sweep < SWEEPS; ++sweep) {
    // Converged when the off-diagonal mass is below (1e-18)^2 of the
    // diagonal's: further rotations change nothing at double precision.
    T off = T(0.0), diag = T(0.0);
    NAVION_UNROLL_FULL
    for (int p = 0; p < M; ++p) {
      diag = diag + A[p * M + p] * A[p * M + p];
      NAVION_UNROLL_FULL
      for (int q = 0; q < M; ++q)  // constant bounds: unrolled with p's loop
        if (q > p) off = off + A[p * M + q] * A[p * M + q];
    }
    if (!(off > T(1e-36) * diag)) break;
    if constexpr (M == 3) {
      jacobi_rotate<T, M>(A, V, 0, 1);
      jacobi_rotate<T, M>(A, V, 0, 2);
      jacobi_rotate<T, M>(A, V, 1, 2);
    } else {
      for (int p = 0; p < M; ++p)
        for (int q = p + 1; q < M; ++q) jacobi_rotate<T, M>(A, V, p, q);
    }
  }
  NAVION_UNROLL_FULL
  for (int k = 0; k < M; ++k) w[k] = A[k * M + k];
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
