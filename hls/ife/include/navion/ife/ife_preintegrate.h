// IFE preintegration kernel (paper 2.2, 3.1; Forster et al. 2015): IMU
// samples in single precision, arithmetic in double, the same recursions as
// golden/ife/src/preintegration.cpp (see docs/golden_ife.md):
//   dp += dv dt + 1/2 dR a dt^2,  dv += dR a dt,  dR = dR Exp(w dt)
// with the bias Jacobians updated first from step-k values, and the 9x9 and
// 15x15 covariances propagated by eta' = A eta + B n with the discrete noise
// diag(sg^2/dt, sa^2/dt, sbg^2 dt, sba^2 dt). B is block sparse, so B Q B^T
// is accumulated from its nonzero 3x3 blocks; A's identity blocks are kept
// implicit. preintegrate_interval is golden's integrate_interval: pieces
// between samples over [t_begin, t_end], each integrated with the mean of the
// rates at its ends, linear between the samples around them (midpoint
// rule), the nearest sample held where none follows; bad samples skipped
// with the same flags and counts.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/ife/ife_so3.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::ife {

using so3k::m3;
using so3k::v3;

struct imu_params {
  double gyro_noise_density;   // rad/s/sqrt(Hz)
  double gyro_random_walk;     // rad/s^2/sqrt(Hz)
  double accel_noise_density;  // m/s^2/sqrt(Hz)
  double accel_random_walk;    // m/s^3/sqrt(Hz)
  double gravity;              // m/s^2
  std::int64_t max_gap_ns;     // llround(max_gap * 1e9)
  int bias_random_walk;        // propagate the 15x15 covariance
};

// The preintegrated measurement between two keyframes: everything golden's
// Preintegration exposes, in flat row-major arrays.
template <class T>
struct preint {
  T bg[3], ba[3];  // bias linearization point
  T dR[9], dv[3], dp[3];
  T dt_sum;
  int steps;
  T dR_dbg[9], dv_dbg[9], dv_dba[9], dp_dbg[9], dp_dba[9];
  T cov9[81];
  T cov15[225];
};

template <class T>
void preint_reset(preint<T>& s, const T bg[3], const T ba[3]) {
  for (int k = 0; k < 3; ++k) {
    s.bg[k] = bg[k], s.ba[k] = ba[k];
    s.dv[k] = T(0.0), s.dp[k] = T(0.0);
  }
  for (int k = 0; k < 9; ++k) {
    s.dR[k] = T(k % 4 == 0 ? 1.0 : 0.0);
    s.dR_dbg[k] = s.dv_dbg[k] = s.dv_dba[k] = s.dp_dbg[k] = s.dp_dba[k] = T(0.0);
  }
  for (int k = 0; k < 81; ++k) s.cov9[k] = T(0.0);
  for (int k = 0; k < 225; ++k) s.cov15[k] = T(0.0);
  s.dt_sum = T(0.0);
  s.steps = 0;
}

// P <- A P A^T + B Q B^T for the error state of size D (9 or 15), P row-major
// D x D. A = I except the blocks listed below (3x3 block indices):
//   (0,0) Ek^T, (1,0) -dR[a]x dt, (2,0) -1/2 dR[a]x dt^2, (2,1) I dt,
//   (0,3) -Jr dt, (1,4) -dR dt, (2,4) -1/2 dR dt^2   (bias blocks: D = 15)
// and B Q B^T has the blocks Jr Jr^T qg dt^2 (0,0), dR dR^T qa (dt^2, dt^3/2,
// dt^4/4) on (1,1), (1,2)/(2,1), (2,2), and qbg, qba on (3,3), (4,4).
//
// Every entry is golden's sum: 0 + the terms of the nonzero blocks in block
// order, then the noise on the lower triangle, mirrored. The loops run term
// by term over a whole block row (AP = A P) or block column (A P A^T) at a
// time, so that the pipelined inner loop updates a different entry in each
// iteration (no chain of dependent adds): the same operations in the same
// order as one sum per entry, hence the same bits.
template <class T, int D>
void propagate_covariance(T* P, const m3<T> Ablk[5][5], const bool Anz[5][5], const m3<T>& JrJrT,
                          const m3<T>& dRdRT, T qg, T qa, T qbg, T qba, T dt) {
  constexpr int NB = D / 3;
  T AP[D * D], Q[D * D];
  // AP's block row br: for each term (bk, kk), AP(3 br + rr, c) += A(rr, kk) P(3 bk + kk, c).
cov_ap:
  for (int br = 0; br < NB; ++br) {
    bool first = true;
    for (int bk = 0; bk < NB; ++bk) {
      if (!Anz[br][bk]) continue;
      for (int kk = 0; kk < 3; ++kk) {
        const T a0 = Ablk[br][bk](0, kk), a1 = Ablk[br][bk](1, kk), a2 = Ablk[br][bk](2, kk);
        const int row = (3 * bk + kk) * D;
        int rr = 0, c = 0;
      cov_ap_terms:
        NAVION_PIPELINE(1)
        NAVION_INDEPENDENT  // entry 3 br D + i of AP: one per iteration
            for (int i = 0; i < 3 * D; ++i) {
          const T a = rr == 0 ? a0 : rr == 1 ? a1 : a2;
          const int o = 3 * br * D + i;
          const T prev = first ? T(0.0) : AP[o];
          AP[o] = prev + a * P[row + c];
          if (++c == D) c = 0, ++rr;
        }
        first = false;
      }
    }
  }
  // Q's block column bc, lower triangle: for each term (bk, kk),
  // Q(r, 3 bc + cc) += AP(r, 3 bk + kk) A(cc, kk), r >= 3 bc + cc.
cov_apat:
  for (int bc = 0; bc < NB; ++bc) {
    bool first = true;
    for (int bk = 0; bk < NB; ++bk) {
      if (!Anz[bc][bk]) continue;
      for (int kk = 0; kk < 3; ++kk) {
        const T a0 = Ablk[bc][bk](0, kk), a1 = Ablk[bc][bk](1, kk), a2 = Ablk[bc][bk](2, kk);
        int r = 3 * bc, cc = 0;
      cov_apat_terms:
        NAVION_PIPELINE(1)
        NAVION_INDEPENDENT  // entry (r, 3 bc + cc) of Q: one per iteration
            for (int i = 0; i < 3 * (D - 3 * bc); ++i) {
          const T a = cc == 0 ? a0 : cc == 1 ? a1 : a2;
          const int c = 3 * bc + cc;
          if (c <= r) {
            const int o = r * D + c;
            const T prev = first ? T(0.0) : Q[o];
            Q[o] = prev + AP[r * D + 3 * bk + kk] * a;
          }
          if (++cc == 3) cc = 0, ++r;
        }
        first = false;
      }
    }
  }
  const T dt2 = dt * dt;
  const T gq = qg * dt2, a11 = qa * dt2, a12 = T(0.5) * qa * dt2 * dt,
          a22 = T(0.25) * qa * dt2 * dt2;
  // P = Q + B Q B^T on the lower triangle, each upper entry the lower one's.
  int r = 0, c = 0;
cov_noise_mirror:
  NAVION_PIPELINE(1)
  for (int i = 0; i < D * D; ++i) {
    const int hi = r >= c ? r : c, lo = r >= c ? c : r;
    const int bh = hi / 3, bl = lo / 3, ih = hi % 3, il = lo % 3;
    const T jj = JrJrT(ih, il), rr = dRdRT(ih, il);
    T w = T(0.0);
    bool noisy = true;
    if (bh == 0 && bl == 0) {
      w = gq * jj;
    } else if (bh == 1 && bl == 1) {
      w = a11 * rr;
    } else if (bh == 2 && bl == 2) {
      w = a22 * rr;
    } else if (bh == 2 && bl == 1) {
      w = a12 * rr;
    } else if (D == 15 && bh == 3 && bl == 3 && ih == il) {
      w = qbg;
    } else if (D == 15 && bh == 4 && bl == 4 && ih == il) {
      w = qba;
    } else {
      noisy = false;
    }
    const T q = Q[hi * D + lo];
    P[i] = noisy ? q + w : q;
    if (++c == D) c = 0, ++r;
  }
}

// Integrates one sample (gyro, accel: bias-uncorrected measurements) held
// for dt > 0 seconds. With full false only the rotation dR, dt_sum and steps
// advance (the same bits as a full step's); dv, dp, the bias Jacobians and
// the covariances keep their values.
template <class T>
void preint_step(preint<T>& s, const imu_params& prm, const T gyro[3], const T accel[3], T dt,
                 bool full = true) {
  v3<T> w, a, phi;
  for (int k = 0; k < 3; ++k) {
    w.a[k] = gyro[k] - s.bg[k];
    a.a[k] = accel[k] - s.ba[k];
    phi.a[k] = w.a[k] * dt;
  }
  m3<T> Ek, Jr;
  so3k::exp_and_right_jacobian(phi, Ek, Jr);
  m3<T> dR;
  for (int k = 0; k < 9; ++k) dR.a[k] = s.dR[k];
  if (!full) {
    const m3<T> dR_next = so3k::mul(dR, Ek);
    for (int k = 0; k < 9; ++k) s.dR[k] = dR_next.a[k];
    s.dt_sum = s.dt_sum + dt;
    ++s.steps;
    return;
  }
  const m3<T> dR_ahat = so3k::mul(dR, so3k::hat(a));
  const T dt2 = dt * dt;

  // Step matrices.
  m3<T> Ablk[5][5];
  bool Anz[5][5];
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      Anz[i][j] = i == j;
      Ablk[i][j] = so3k::identity<T>();
    }
  Ablk[0][0] = so3k::transpose(Ek);
  for (int k = 0; k < 9; ++k) {
    Ablk[1][0].a[k] = -dR_ahat.a[k] * dt;
    Ablk[2][0].a[k] = -(T(0.5) * dR_ahat.a[k]) * dt2;
    Ablk[2][1].a[k] = T(k % 4 == 0 ? 1.0 : 0.0) * dt;
    Ablk[0][3].a[k] = -Jr.a[k] * dt;
    Ablk[1][4].a[k] = -dR.a[k] * dt;
    Ablk[2][4].a[k] = -(T(0.5) * dR.a[k]) * dt2;
  }
  Anz[1][0] = Anz[2][0] = Anz[2][1] = Anz[0][3] = Anz[1][4] = Anz[2][4] = true;
  const m3<T> JrJrT = so3k::mul_nt(Jr, Jr);
  const m3<T> dRdRT = so3k::mul_nt(dR, dR);
  const T qg = T(prm.gyro_noise_density) * T(prm.gyro_noise_density) / dt;
  const T qa = T(prm.accel_noise_density) * T(prm.accel_noise_density) / dt;
  const T qbg = T(prm.gyro_random_walk) * T(prm.gyro_random_walk) * dt;
  const T qba = T(prm.accel_random_walk) * T(prm.accel_random_walk) * dt;
  propagate_covariance<T, 9>(s.cov9, Ablk, Anz, JrJrT, dRdRT, qg, qa, qbg, qba, dt);
  if (prm.bias_random_walk)
    propagate_covariance<T, 15>(s.cov15, Ablk, Anz, JrJrT, dRdRT, qg, qa, qbg, qba, dt);

  // Bias Jacobians, p before v before R (step-k values on the right).
  m3<T> dRdbg, dvdbg;
  for (int k = 0; k < 9; ++k) dRdbg.a[k] = s.dR_dbg[k], dvdbg.a[k] = s.dv_dbg[k];
  const m3<T> M = so3k::mul(dR_ahat, dRdbg);
  for (int k = 0; k < 9; ++k) {
    s.dp_dba[k] = s.dp_dba[k] + (s.dv_dba[k] * dt - (T(0.5) * dR.a[k]) * dt2);
    s.dp_dbg[k] = s.dp_dbg[k] + (dvdbg.a[k] * dt - (T(0.5) * M.a[k]) * dt2);
    s.dv_dba[k] = s.dv_dba[k] - dR.a[k] * dt;
    s.dv_dbg[k] = s.dv_dbg[k] - M.a[k] * dt;
  }
  const m3<T> R_new = so3k::mul(Ablk[0][0], dRdbg);
  for (int k = 0; k < 9; ++k) s.dR_dbg[k] = R_new.a[k] + Ablk[0][3].a[k];

  // Deltas.
  const v3<T> dRa = so3k::mulv(dR, a);
  for (int k = 0; k < 3; ++k) {
    s.dp[k] = s.dp[k] + (s.dv[k] * dt + (T(0.5) * dRa.a[k]) * dt2);
    s.dv[k] = s.dv[k] + dRa.a[k] * dt;
  }
  const m3<T> dR_next = so3k::mul(dR, Ek);
  for (int k = 0; k < 9; ++k) s.dR[k] = dR_next.a[k];
  s.dt_sum = s.dt_sum + dt;
  ++s.steps;
}

// First-order bias correction (Forster eq. 44) to biases (bg, ba), and the
// state j predicted from state i (world frame, gravity along -z):
//   R_j = R_i dR(b),  v_j = v_i + g T + R_i dv(b),  p_j = p_i + v_i T + 1/2 g T^2 + R_i dp(b).
template <class T>
void preint_predict(const preint<T>& s, T gravity, const T Ri[9], const T vi[3], const T pi[3],
                    const T bg[3], const T ba[3], T Rj[9], T vj[3], T pj[3]) {
  T dbg[3], dba[3];
  for (int k = 0; k < 3; ++k) dbg[k] = bg[k] - s.bg[k], dba[k] = ba[k] - s.ba[k];
  m3<T> J, dR, R;
  for (int k = 0; k < 9; ++k) J.a[k] = s.dR_dbg[k], dR.a[k] = s.dR[k], R.a[k] = Ri[k];
  const m3<T> dRc = so3k::mul(dR, so3k::Exp(so3k::mulv(J, v3<T>{{dbg[0], dbg[1], dbg[2]}})));
  v3<T> dv, dp;
  for (int r = 0; r < 3; ++r) {
    T sv = s.dv[r], sp = s.dp[r];
    for (int c = 0; c < 3; ++c) {
      sv = sv + s.dv_dbg[3 * r + c] * dbg[c] + s.dv_dba[3 * r + c] * dba[c];
      sp = sp + s.dp_dbg[3 * r + c] * dbg[c] + s.dp_dba[3 * r + c] * dba[c];
    }
    dv.a[r] = sv, dp.a[r] = sp;
  }
  const m3<T> Rn = so3k::mul(R, dRc);
  const v3<T> Rdv = so3k::mulv(R, dv), Rdp = so3k::mulv(R, dp);
  const T Tt = s.dt_sum;
  const T g[3] = {T(0.0), T(0.0), -gravity};
  for (int k = 0; k < 9; ++k) Rj[k] = Rn.a[k];
  for (int k = 0; k < 3; ++k) {
    vj[k] = vi[k] + g[k] * Tt + Rdv.a[k];
    pj[k] = pi[k] + vi[k] * Tt + T(0.5) * g[k] * Tt * Tt + Rdp.a[k];
  }
}

// Flags of preintegrate_interval, golden's ImuIssue values.
enum imu_issue : unsigned {
  kImuOk = 0,
  kImuNoSamples = 1u << 0,
  kImuGap = 1u << 1,
  kImuOutOfOrder = 1u << 2,
  kImuDuplicate = 1u << 3,
  kImuNonFinite = 1u << 4,
  kImuBadInterval = 1u << 5,
};

struct interval_report {
  unsigned issues;
  int used, out_of_order, duplicates, non_finite;
  std::int64_t largest_hold_ns;
  int end_holds;  // golden's IntegrationReport::end_holds
};

// Widened to double first (exact; inf and NaN stay so): the hardware has no
// binary32 arithmetic.
NAVION_INLINE bool finite_f(float x) {
  const double d = static_cast<double>(x);
  return d - d == 0.0;
}

// The rate at t of the samples (ta, a) and (tb, b), ta <= t <= tb < ta +
// 2^53 ns: linear between them, a at ta and b at tb exactly (golden's lerp).
template <class T>
NAVION_INLINE T lerp_rate(T a, std::int64_t ta, T b, std::int64_t tb, std::int64_t t) {
  const T span = T(static_cast<double>(tb - ta));
  const T wb = T(static_cast<double>(t - ta)) / span;
  const T wa = T(static_cast<double>(tb - t)) / span;
  return wa * a + wb * b;
}

// Samples k = 0 .. n-1 in arrival order: t_ns[k], gyro[3k..], accel[3k..]
// (float, rad/s and m/s^2). s must be reset by the caller (bias point).
// full false integrates the rotation only (preint_step), with the same
// report.
template <class T, int MAX_SAMPLES>
interval_report preintegrate_interval(preint<T>& s, const imu_params& prm,
                                      const std::int64_t t_ns[MAX_SAMPLES],
                                      const float gyro[3 * MAX_SAMPLES],
                                      const float accel[3 * MAX_SAMPLES], int n,
                                      std::int64_t t_begin, std::int64_t t_end, bool full = true) {
  interval_report rep{kImuOk, 0, 0, 0, 0, 0, 0};
  if (t_end <= t_begin) {
    rep.issues |= kImuBadInterval;
    return rep;
  }
  bool have = false;       // a sample is in force
  bool held_used = false;  // it has contributed a piece
  bool have_last = false;  // an accepted sample exists (for ordering)
  std::int64_t last_t = 0, cursor = t_begin;
  std::int64_t h_t = 0;
  T hg[3], ha[3];
  for (int c = 0; c < 3; ++c) hg[c] = T(0.0), ha[c] = T(0.0);

  const auto hold = [&](int k) {
    h_t = t_ns[k];
    for (int c = 0; c < 3; ++c) {
      hg[c] = T(static_cast<double>(gyro[3 * k + c]));
      ha[c] = T(static_cast<double>(accel[3 * k + c]));
    }
    held_used = false;
  };

  // One pass per sample, then a closing pass integrating up to t_end; each
  // pass integrates at most one piece [cursor, to), held (the sample in
  // force) or interpolated between the sample in force and sample k, through
  // the one preint_step call below, so the step datapath is built once.
  int k = 0;
  bool closing = false;  // no further sample is read
interval_samples:
  for (;;) {
    const bool sample = !closing && k < n;
    std::int64_t to = t_end, ts = 0;
    bool interp = false;  // between the sample in force and sample k
    if (sample) {
      bool fin = true;
      for (int c = 0; c < 3; ++c)
        fin = fin && finite_f(gyro[3 * k + c]) && finite_f(accel[3 * k + c]);
      ts = t_ns[k];
      if (!fin) {
        ++rep.non_finite;
        rep.issues |= kImuNonFinite;
        ++k;
        continue;
      }
      if (have_last && ts == last_t) {
        ++rep.duplicates;
        rep.issues |= kImuDuplicate;
        ++k;
        continue;
      }
      if (have_last && ts < last_t) {
        ++rep.out_of_order;
        rep.issues |= kImuOutOfOrder;
        ++k;
        continue;
      }
      have_last = true;
      last_t = ts;
      if (!have) {
        if (ts > t_end) {  // the first sample is after the interval
          closing = true;
          continue;
        }
        hold(k);
        have = true;
        ++k;
        if (ts >= t_end) closing = true;
        if (ts <= t_begin) continue;
        to = ts;                   // after the start: held back to it
      } else if (ts <= t_begin) {  // a later sample still at or before the start
        hold(k);
        ++k;
        continue;
      } else {
        to = ts < t_end ? ts : t_end;
        interp = true;
      }
    } else if (!have) {
      rep.issues |= kImuNoSamples;
      return rep;
    } else if (cursor < t_end) {  // no sample after the end: the last one held to it
      ++rep.end_holds;
    }
    if (to > cursor) {
      // The rates at the piece's ends, their staleness.
      T g0[3], a0[3], g1[3], a1[3];
      std::int64_t stale;
      if (interp) {
        stale = ts - h_t;
        for (int c = 0; c < 3; ++c) {
          const T gk = T(static_cast<double>(gyro[3 * k + c]));
          const T ak = T(static_cast<double>(accel[3 * k + c]));
          g0[c] = lerp_rate(hg[c], h_t, gk, ts, cursor);
          a0[c] = lerp_rate(ha[c], h_t, ak, ts, cursor);
          g1[c] = lerp_rate(hg[c], h_t, gk, ts, to);
          a1[c] = lerp_rate(ha[c], h_t, ak, ts, to);
        }
      } else {
        if (h_t <= cursor) {
          stale = to - h_t;
        } else {
          stale = h_t - cursor > to - h_t ? h_t - cursor : to - h_t;
        }
        for (int c = 0; c < 3; ++c) g0[c] = g1[c] = hg[c], a0[c] = a1[c] = ha[c];
      }
      if (stale > rep.largest_hold_ns) rep.largest_hold_ns = stale;
      if (stale > prm.max_gap_ns) rep.issues |= kImuGap;
      T gm[3], am[3];
      for (int c = 0; c < 3; ++c) {
        gm[c] = T(0.5) * (g0[c] + g1[c]);
        am[c] = T(0.5) * (a0[c] + a1[c]);
      }
      preint_step(s, prm, gm, am, T(static_cast<double>(to - cursor)) * T(1e-9), full);
      if (!held_used) ++rep.used;
      held_used = true;
      cursor = to;
    }
    if (!sample) return rep;
    if (interp) {
      hold(k);
      ++rep.used;
      held_used = true;
      if (ts >= t_end) closing = true;
      ++k;
    }
  }
}

}  // namespace navion::kernels::ife

NAVION_KERNEL_END
