// IMU factor between consecutive keyframes (golden/be/imu_factor.h, Forster
// et al. 2015 eq. 45) from the IFE's preintegrated measurement:
//   r_R = Log(dR(b_g,i)^T R_i^T R_j),  r_v = R_i^T (v_j - v_i - g T) - dv(b_i),
//   r_p = R_i^T (p_j - p_i - v_i T - g T^2/2) - dp(b_i),  r_b = b_j - b_i,
// whitened by U (U^T U = information: inverse of the preintegration's 9x9
// covariance and 1 / (sigma_rw^2 T) per bias axis), added to H as
// Jw^T Jw on blocks (k, k), (k+1, k), (k+1, k+1) and -Jw^T rw to e.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/be/be_band.h"
#include "navion/be/be_dense_small.h"
#include "navion/be/be_state.h"
#include "navion/ife/ife_preintegrate.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

using so3k::m3;
using so3k::v3;

// U (15 x 15 upper triangular, row-major); false when the covariance is not
// positive definite (an empty interval).
template <class T>
bool imu_sqrt_information(const ife::preint<T>& pim, T gyro_rw, T accel_rw, T* U) {
  T Lc[81], Linfo[81];
  using At = cols_pow2<16>;
  T B[9 * 16];  // cov9^-1 by columns of 16 words, row i in bank i
  NAVION_ARRAY_PARTITION(B, cyclic, 16);
  if (!cholesky_small<T, 9>(pim.cov9, Lc)) return false;
  // inv = cov9^-1, symmetrized.
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) B[At::at(r, c)] = T(r == c ? 1.0 : 0.0);
  cholesky_solve_small<T, 9, At>(Lc, B, 9);
  T inv[81];
  for (int r = 0; r < 9; ++r)
    for (int c = 0; c < 9; ++c) {
      const int hi = r > c ? r : c, lo = r > c ? c : r;  // (lower + upper) / 2, for both
      inv[r * 9 + c] = r == c ? B[At::at(r, c)] : T(0.5) * (B[At::at(hi, lo)] + B[At::at(lo, hi)]);
    }
  if (!cholesky_small<T, 9>(inv, Linfo)) return false;
  for (int k = 0; k < 225; ++k) U[k] = T(0.0);
  for (int r = 0; r < 9; ++r)
    for (int c = r; c < 9; ++c) U[r * 15 + c] = Linfo[c * 9 + r];
  const T T_ = pim.dt_sum;
  const T ug = ksqrt(T(1.0) / (gyro_rw * gyro_rw * T_)),
          ua = ksqrt(T(1.0) / (accel_rw * accel_rw * T_));
  for (int k = 0; k < 3; ++k) {
    U[(9 + k) * 15 + 9 + k] = ug;
    U[(12 + k) * 15 + 12 + k] = ua;
  }
  return true;
}

// The unwhitened Jacobian's row stride: rows of 32 words in 15 blocks (one
// bank per row), so that a pipelined loop reads a column in one cycle.
inline constexpr int kImuJs = 32;

// Whitened Jacobian Jw (15 x 30: [dx_i, dx_j], row r at Jw[r * JS]) and
// residual rw; returns the cost 0.5 |rw|^2.
template <class T, int JS = 30>
T imu_linearize(const ife::preint<T>& pim, const T* U, T gravity, const kf_state<T>& xi,
                const kf_state<T>& xj, T* Jw, T* rw) {
  const T Tt = pim.dt_sum;
  const T g[3] = {T(0.0), T(0.0), -gravity};
  T dbg[3], dba[3];
  for (int k = 0; k < 3; ++k) dbg[k] = xi.bg[k] - pim.bg[k], dba[k] = xi.ba[k] - pim.ba[k];
  // First-order bias correction.
  m3<T> dRdbg, dR0;
  for (int k = 0; k < 9; ++k) dRdbg.a[k] = pim.dR_dbg[k], dR0.a[k] = pim.dR[k];
  const v3<T> dphi_b = so3k::mulv(dRdbg, vec3<T>(dbg));
  const m3<T> dRc = so3k::mul(dR0, so3k::Exp(dphi_b));
  T dvc[3], dpc[3];
  for (int r = 0; r < 3; ++r) {
    T sv = pim.dv[r], sp = pim.dp[r];
    for (int c = 0; c < 3; ++c) {
      sv = sv + pim.dv_dbg[3 * r + c] * dbg[c] + pim.dv_dba[3 * r + c] * dba[c];
      sp = sp + pim.dp_dbg[3 * r + c] * dbg[c] + pim.dp_dba[3 * r + c] * dba[c];
    }
    dvc[r] = sv, dpc[r] = sp;
  }
  const m3<T> Ri = rot(xi), Rj = rot(xj);
  const m3<T> E = so3k::mul(so3k::mul_tn(dRc, so3k::transpose(Ri)), Rj);
  const v3<T> phi = so3k::Log(E);
  v3<T> dvw, dpw;
  for (int k = 0; k < 3; ++k) {
    dvw.a[k] = xj.v[k] - xi.v[k] - g[k] * Tt;
    dpw.a[k] = xj.p[k] - xi.p[k] - xi.v[k] * Tt - T(0.5) * g[k] * Tt * Tt;
  }
  const v3<T> RdV = so3k::mulv_t(Ri, dvw), RdP = so3k::mulv_t(Ri, dpw);
  T r[15];
  for (int k = 0; k < 3; ++k) {
    r[k] = phi.a[k];
    r[3 + k] = RdV.a[k] - dvc[k];
    r[6 + k] = RdP.a[k] - dpc[k];
    r[9 + k] = xj.bg[k] - xi.bg[k];
    r[12 + k] = xj.ba[k] - xi.ba[k];
  }
  // Jacobian (15 x 30), golden's blocks; row r at J[r * kImuJs], bank r.
  T J[15 * kImuJs];
  NAVION_ARRAY_PARTITION(J, block, 15);
imu_jacobian_clear:
  for (int c = 0; c < kImuJs; ++c) {
    NAVION_UNROLL_FULL
    for (int r = 0; r < 15; ++r) J[r * kImuJs + c] = T(0.0);
  }
  const auto put = [&](int r0, int c0, const m3<T>& M) {
    NAVION_UNROLL_FULL
    for (int a = 0; a < 3; ++a) {
      NAVION_UNROLL_FULL
      for (int b = 0; b < 3; ++b) J[(r0 + a) * kImuJs + c0 + b] = M(a, b);
    }
  };
  const m3<T> Jri = so3k::right_jacobian_inverse(phi);
  const m3<T> RiT = so3k::transpose(Ri);
  m3<T> negRiT, negRiT_T;
  for (int k = 0; k < 9; ++k) negRiT.a[k] = -RiT.a[k], negRiT_T.a[k] = -RiT.a[k] * Tt;
  m3<T> A = so3k::mul(so3k::mul(Jri, so3k::transpose(Rj)), Ri);
  for (int k = 0; k < 9; ++k) A.a[k] = -A.a[k];
  put(0, kRot, A);
  put(0, 15 + kRot, Jri);
  m3<T> Bg = so3k::mul(
      so3k::mul(so3k::mul(Jri, so3k::transpose(so3k::Exp(phi))), so3k::right_jacobian(dphi_b)),
      dRdbg);
  for (int k = 0; k < 9; ++k) Bg.a[k] = -Bg.a[k];
  put(0, kBg, Bg);
  m3<T> negdvdbg, negdvdba, negdpdbg, negdpdba;
  for (int k = 0; k < 9; ++k) {
    negdvdbg.a[k] = -pim.dv_dbg[k], negdvdba.a[k] = -pim.dv_dba[k];
    negdpdbg.a[k] = -pim.dp_dbg[k], negdpdba.a[k] = -pim.dp_dba[k];
  }
  put(3, kRot, so3k::hat(RdV));
  put(3, kVel, negRiT);
  put(3, 15 + kVel, RiT);
  put(3, kBg, negdvdbg);
  put(3, kBa, negdvdba);
  put(6, kRot, so3k::hat(RdP));
  put(6, kPos, negRiT);
  put(6, kVel, negRiT_T);
  put(6, 15 + kPos, RiT);
  put(6, kBg, negdpdbg);
  put(6, kBa, negdpdba);
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) {
    J[(9 + k) * kImuJs + kBg + k] = T(-1.0);
    J[(9 + k) * kImuJs + 15 + kBg + k] = T(1.0);
    J[(12 + k) * kImuJs + kBa + k] = T(-1.0);
    J[(12 + k) * kImuJs + 15 + kBa + k] = T(1.0);
  }
  // Whitening by the upper-triangular U: row a of U in registers, one
  // column of Jw per pipelined iteration. The sums run over all 15 terms in
  // order; U's zeros below the diagonal add +0 to the +0 start (the same
  // bits as the sum from b = a, for finite J). A NaN entry leaves as the
  // default NaN (kcanon).
  T cost = T(0.0);
imu_whiten:
  for (int a = 0; a < 15; ++a) {
    T u[15];
    NAVION_UNROLL_FULL
    for (int b = 0; b < 15; ++b) u[b] = U[a * 15 + b];
    T s = T(0.0);
    NAVION_UNROLL_FULL
    for (int b = 0; b < 15; ++b) s = s + u[b] * r[b];
    s = kmath::kcanon(s);
    rw[a] = s;
    cost = cost + s * s;
  imu_whiten_cols:
    NAVION_PIPELINE(1)
    for (int c = 0; c < 30; ++c) {
      T t = T(0.0);
      NAVION_UNROLL_FULL
      for (int b = 0; b < 15; ++b) t = t + u[b] * J[b * kImuJs + c];
      Jw[a * JS + c] = kmath::kcanon(t);
    }
  }
  return T(0.5) * cost;
}

// H(k..k+1) += Jw^T Jw (lower blocks), e += -Jw^T rw. Jw's rows at stride
// JS (in 15 banks when the caller partitions it by rows).
template <int JS = 30, class T, class Sys>
void imu_accumulate(Sys& s, int k, const T* Jw, const T* rw) {
  const int oii = Sys::layout::offset(k, k), oji = Sys::layout::offset(k + 1, k),
            ojj = Sys::layout::offset(k + 1, k + 1);
imu_gram:
  for (int a = 0; a < 30; ++a) {
    T ja[15];  // column a of Jw, in registers
    NAVION_UNROLL_FULL
    for (int t = 0; t < 15; ++t) ja[t] = Jw[t * JS + a];
    // One entry per pipelined iteration, its 15 terms written out in t
    // order; rows a < 15 stop at the diagonal block (the upper block is the
    // transpose of (k+1, k)).
  imu_gram_row:
    NAVION_PIPELINE(1)
    NAVION_INDEPENDENT  // one H entry per iteration
        for (int b = 0; b < (a < 15 ? 15 : 30); ++b) {
      T acc = T(0.0);
      NAVION_UNROLL_FULL
      for (int t = 0; t < 15; ++t) acc = acc + ja[t] * Jw[t * JS + b];
      const int o = a < 15 ? oii + a * 15 + b
                           : (b < 15 ? oji + (a - 15) * 15 + b : ojj + (a - 15) * 15 + b - 15);
      s.h[o] = s.h[o] + acc;
    }
    T g = T(0.0);
    NAVION_UNROLL_FULL
    for (int t = 0; t < 15; ++t) g = g + ja[t] * rw[t];
    s.e[15 * k + a] = s.e[15 * k + a] - g;
  }
  s.touched[k] = true;
  s.touched[k + 1] = true;
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
