// Marginalization of the oldest keyframe (golden Smoother::marginalize_oldest
// and schur_complement): the factors touching keyframe 0 (the prior, the IMU
// factor to keyframe 1, the landmarks first seen at 0), linearized into a
// pattern system hm, are reduced by the Schur complement of keyframe 0
//   H' = H_rr - H_r0 H_00^-1 H_0r,   e' = e_r - H_r0 H_00^-1 e_0
// onto the keyframes they touch (1 .. AGE-1), which becomes the new prior on
// window slots 0 .. AGE-2 after the window shifts. H_00^-1 is applied by
// Cholesky, or, when H_00 is not positive definite, by its eigen-
// decomposition on the eigenvalues above 1e-12 max(1, |lambda|max)
// (golden's regularization, reported). Products skip the zero rows of the
// far blocks, so the prior keeps the pattern.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/be/be_band.h"
#include "navion/be/be_dense_small.h"
#include "navion/be/be_prior.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

struct marg_report {
  int kept;         // keyframes in the new prior
  int regularized;  // H_00 was not positive definite
};

template <class T, int AGE, class Sys>
marg_report marginalize_oldest(const Sys& hm, int n, const kf_state<T>* x,
                               prior_store<T, AGE>& out) {
  using L = typename Sys::layout;
  using PL = typename band_system<T, AGE - 1, AGE>::layout;
  constexpr int P = AGE - 1;
  constexpr int kCols = kS + (P - 1) * kPose + 1;  // H_0r^T of slot 1, pose rows of 2..P, e_0
  marg_report rep{0, 0};
  bool keep[P + 1];
  int col0[P + 1];
  int cols = 0;
  keep[0] = false;
  for (int s = 1; s <= P; ++s) {
    keep[s] = s < n && hm.touched[s];
    col0[s] = cols;
    if (keep[s]) cols += L::rows(s, 0);
    if (keep[s]) ++rep.kept;
  }
  const int ecol = cols;
  ++cols;
  // H_00 (symmetrized) and the right-hand sides X = [H_0r, e_0].
  static_assert((kCols & (kCols - 1)) == 0, "X's rows are its banks: a power-of-two row length");
  T H00[kS * kS], L00[kS * kS], X[kS * kCols];
  NAVION_ARRAY_PARTITION(X, block, kS);  // row v of X in bank v
  const int o00 = L::offset(0, 0);
  for (int r = 0; r < kS; ++r)
    for (int c = 0; c < kS; ++c)
      H00[r * kS + c] = T(0.5) * (hm.h[o00 + r * kS + c] + hm.h[o00 + c * kS + r]);
  for (int k = 0; k < kS * kCols; ++k) X[k] = T(0.0);
marg_rhs:
  for (int s = 1; s <= P; ++s) {
    if (!keep[s]) continue;
    const int o = L::offset(s, 0), rr = L::rows(s, 0);
    for (int r = 0; r < rr; ++r)
      for (int v = 0; v < kS; ++v) X[v * kCols + col0[s] + r] = hm.h[o + r * kS + v];
  }
  for (int v = 0; v < kS; ++v) X[v * kCols + ecol] = hm.e[v];
  if (cholesky_small<T, kS>(H00, L00)) {
    cholesky_solve_small<T, kS, rows_pow2<kCols>>(L00, X, cols);
  } else {
    rep.regularized = 1;
    T A[kS * kS], V[kS * kS], lam[kS], Y[kS * kCols];
    for (int k = 0; k < kS * kS; ++k) A[k] = H00[k];
    jacobi_eigen<T, kS, 30>(A, V, lam);
    T amax = T(1.0);
    for (int k = 0; k < kS; ++k) {
      const T a = lam[k] < T(0.0) ? -lam[k] : lam[k];
      if (a > amax) amax = a;
    }
    const T tol = T(1e-12) * amax;
    for (int k = 0; k < kS; ++k) lam[k] = lam[k] > tol ? T(1.0) / lam[k] : T(0.0);
    // X = V diag(lam) V^T X
    for (int k = 0; k < kS; ++k)
      for (int c = 0; c < cols; ++c) {
        T acc = T(0.0);
        NAVION_PIPELINE(1)
        for (int v = 0; v < kS; ++v) acc = acc + V[v * kS + k] * X[v * kCols + c];
        Y[k * kCols + c] = acc * lam[k];
      }
    for (int v = 0; v < kS; ++v)
      for (int c = 0; c < cols; ++c) {
        T acc = T(0.0);
        NAVION_PIPELINE(1)
        for (int k = 0; k < kS; ++k) acc = acc + V[v * kS + k] * Y[k * kCols + c];
        X[v * kCols + c] = acc;
      }
  }
  // The new prior on slots s - 1.
  band_clear(out.sys);
marg_blocks:
  for (int t = 1; t <= P; ++t) {
    if (!keep[t]) continue;
    for (int s = t; s <= P && s - t <= L::kBand; ++s) {
      if (!keep[s]) continue;
      const int o = L::offset(s, t), rr = L::rows(s, t);
      const int os0 = L::offset(s, 0), rs0 = L::rows(s, 0), rt0 = L::rows(t, 0);
      const int po = PL::offset(s - 1, t - 1);
      const int xc = col0[t];
      for (int r = 0; r < rr; ++r) {
        // Row r of H_s0 in registers; one entry per pipelined iteration, its
        // 15 terms in v order over the 15 banks of X.
        T hr[kS];
        NAVION_UNROLL_FULL
        for (int v = 0; v < kS; ++v) hr[v] = r < rs0 ? hm.h[os0 + r * kS + v] : T(0.0);
      // (The mask keeps the index provably inside row v: xc + cc < cols <= kCols.)
      marg_entries:
        NAVION_PIPELINE(1)
        for (int c = 0; c < kS; ++c) {
          T acc = hm.h[o + r * kS + c];
          T sub = acc;
          const int cc = c < rt0 ? c : 0;  // inside the block's columns
          NAVION_UNROLL_FULL
          for (int v = 0; v < kS; ++v) sub = sub - hr[v] * X[v * kCols + ((xc + cc) & (kCols - 1))];
          if (r < rs0 && c < rt0) acc = kmath::kcanon(sub);
          out.sys.h[po + r * kS + c] = acc;
        }
      }
      if (s == t)
        for (int r = 0; r < kS; ++r)
          for (int c = 0; c < r; ++c) {
            const T m = T(0.5) * (out.sys.h[po + r * kS + c] + out.sys.h[po + c * kS + r]);
            out.sys.h[po + r * kS + c] = m;
            out.sys.h[po + c * kS + r] = m;
          }
    }
    // e'_t = e_t - H_t0 X_e.
    const int ot0 = L::offset(t, 0), rt0 = L::rows(t, 0);
    for (int r = 0; r < kS; ++r) {
      T acc = hm.e[t * kS + r];
      if (r < rt0) {
        NAVION_PIPELINE(1)
        for (int v = 0; v < kS; ++v) acc = acc - hm.h[ot0 + r * kS + v] * X[v * kCols + ecol];
      }
      out.sys.e[(t - 1) * kS + r] = acc;
    }
    out.sys.touched[t - 1] = true;
    out.lin[t - 1] = x[t];
  }
  return rep;
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
