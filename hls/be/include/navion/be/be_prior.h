// The linear prior of the window (golden/be/prior_factor.h): the
// marginalization prior, or the first keyframe's, kept as the system
// (H_p, e_p) at its linearization point on window slots 0 .. P-1
// (P = AGE - 1: a marginalized keyframe's factors reach at most AGE - 1
// keyframes ahead). It is stored in the same fixed pattern as H. At the
// states x it adds J^T H_p J to H and -J^T (H_p d - e_p) to e, with
// d = lin.local(x) and J = diag(Jr^-1(d_theta), I) per keyframe; its cost is
// 0.5 d^T H_p d - e_p^T d.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/be/be_band.h"
#include "navion/be/be_state.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

template <class T, int AGE>
struct prior_store {
  static constexpr int kSlots = AGE - 1;
  band_system<T, AGE - 1, AGE> sys;  // touched[k]: slot k is in the prior
  kf_state<T> lin[AGE - 1];
};

// y = H x on the first n slots of a pattern system (symmetric).
template <class T, class Sys>
void band_matvec(const Sys& s, int n, const T* x, T* y) {
  using L = typename Sys::layout;
  for (int k = 0; k < n * kS; ++k) y[k] = T(0.0);
band_matvec_cols:
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n && i - j <= L::kBand; ++i) {
      const int o = L::offset(i, j), rr = L::rows(i, j);
      for (int r = 0; r < rr; ++r) {
        // y_ir in a register; the transposed terms go to other words of y.
        T acc = y[i * kS + r];
        const T xir = x[i * kS + r];
      band_matvec_row:
        NAVION_PIPELINE(1)
        NAVION_INDEPENDENT  // y[j kS + c], c = 0..14: one word per iteration (i != j)
            for (int c = 0; c < kS; ++c) {
          const T h = s.h[o + r * kS + c];
          acc = acc + h * x[j * kS + c];
          if (i != j) y[j * kS + c] = y[j * kS + c] + h * xir;
        }
        y[i * kS + r] = acc;
      }
    }
}

// Adds the prior at the window states x into the window system w; returns
// its cost.
template <class T, int AGE, class Sys>
T prior_linearize(const prior_store<T, AGE>& pr, const kf_state<T>* x, Sys& w) {
  constexpr int P = AGE - 1;
  using PL = typename band_system<T, P, AGE>::layout;
  using WL = typename Sys::layout;
  T d[P * kS], Hd[P * kS];
  T Ji[P][9];
prior_delta:
  for (int a = 0; a < P; ++a) {
    if (pr.sys.touched[a]) {
      local_coordinates(pr.lin[a], x[a], d + a * kS);
      const so3k::m3<T> J = so3k::right_jacobian_inverse(vec3<T>(d + a * kS));
      for (int k = 0; k < 9; ++k) Ji[a][k] = J.a[k];
    } else {
      for (int k = 0; k < kS; ++k) d[a * kS + k] = T(0.0);
      for (int k = 0; k < 9; ++k) Ji[a][k] = T(k % 4 == 0 ? 1.0 : 0.0);
    }
  }
  band_matvec(pr.sys, P, d, Hd);
  T cost = T(0.0);
  for (int k = 0; k < P * kS; ++k) cost = cost + (T(0.5) * d[k] * Hd[k] - pr.sys.e[k] * d[k]);
  // e -= J^T (H_p d - e_p).
prior_gradient:
  for (int a = 0; a < P; ++a) {
    if (!pr.sys.touched[a]) continue;
    T g[kS];
    for (int k = 0; k < kS; ++k) g[k] = Hd[a * kS + k] - pr.sys.e[a * kS + k];
    for (int r = 0; r < 3; ++r) {
      const T jg = Ji[a][r] * g[0] + Ji[a][3 + r] * g[1] + Ji[a][6 + r] * g[2];
      w.e[a * kS + r] = w.e[a * kS + r] - jg;
    }
    for (int k = 3; k < kS; ++k) w.e[a * kS + k] = w.e[a * kS + k] - g[k];
    w.touched[a] = true;
  }
  // H += J_a^T H_p,ab J_b on every block of the pattern.
prior_blocks:
  for (int b = 0; b < P; ++b)
    for (int a = b; a < P && a - b <= PL::kBand; ++a) {
      if (!pr.sys.touched[a] || !pr.sys.touched[b]) continue;
      const int po = PL::offset(a, b), wo = WL::offset(a, b), rr = PL::rows(a, b);
      T M[kS * kS];
      T jb[9], ja[9];  // the two Jacobians in registers
      NAVION_UNROLL_FULL
      for (int k = 0; k < 9; ++k) jb[k] = Ji[b][k], ja[k] = Ji[a][k];
    prior_block_rows:
      for (int r = 0; r < rr; ++r) {
        const T h0 = pr.sys.h[po + r * kS], h1 = pr.sys.h[po + r * kS + 1],
                h2 = pr.sys.h[po + r * kS + 2];
        // (M J_b) columns of the rotation: M[:, 0:3] Jinv_b.
        T rot[3];
        NAVION_UNROLL_FULL
        for (int c = 0; c < 3; ++c) rot[c] = h0 * jb[c] + h1 * jb[3 + c] + h2 * jb[6 + c];
      prior_block_copy:
        NAVION_PIPELINE(1)
        for (int c = 0; c < kS; ++c)
          M[r * kS + c] = c == 0   ? rot[0]
                          : c == 1 ? rot[1]
                          : c == 2 ? rot[2]
                                   : T(pr.sys.h[po + r * kS + c]);
      }
      // J_a^T on the rotation rows: M's first three rows, column by column.
    prior_block_top:
      NAVION_PIPELINE(1)
      NAVION_INDEPENDENT  // column c only
          for (int c = 0; c < kS; ++c) {
        const T m0 = M[c], m1 = M[kS + c], m2 = M[2 * kS + c];
        NAVION_UNROLL_FULL
        for (int r = 0; r < 3; ++r) M[r * kS + c] = ja[r] * m0 + ja[3 + r] * m1 + ja[6 + r] * m2;
      }
      int r = 0, c = 0;
    prior_block_add:
      NAVION_PIPELINE(1)
      NAVION_INDEPENDENT  // one word of the block per iteration
          for (int q = 0; q < rr * kS; ++q) {
        w.h[wo + r * kS + c] = w.h[wo + r * kS + c] + M[r * kS + c];
        if (c == kS - 1) {
          c = 0;
          ++r;
        } else {
          ++c;
        }
      }
    }
  return cost;
}

// The first keyframe's prior: information I at x0, e_p = 0.
template <class T, int AGE>
void prior_on_state(prior_store<T, AGE>& pr, const kf_state<T>& x0, const T* information) {
  band_clear(pr.sys);
  const int o = band_system<T, AGE - 1, AGE>::layout::offset(0, 0);
  for (int k = 0; k < kS * kS; ++k) pr.sys.h[o + k] = information[k];
  pr.sys.touched[0] = true;
  pr.lin[0] = x0;
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
