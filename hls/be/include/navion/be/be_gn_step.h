// One damped Gauss-Newton step of the back end on the fixed-pattern system
// (band.h), the keyframe control of golden Smoother::solve_step
// (golden/be/src/smoother.cpp) as the chip's BE FSM runs it:
//   for attempt 0 .. damping_retries:
//     copy H and e into the work system; attempt > 0: every diagonal entry
//       d += lambda d + lambda, then lambda *= damping_factor
//       (lambda starts at damping_initial);
//     band_cholesky + band_solve (be_cholesky.h, the code of navion_be_solve_top);
//     the step is good when the factorization succeeds, every entry of dx is
//       finite and, per keyframe, |dtheta| <= max_step_rotation and
//       |dp| <= max_step_position; the first good step ends the loop.
// Outputs: dx (15 n words, zero past them and when no attempt succeeded),
// and the report
//   rep[kStepOk]          1 when a good step was found
//   rep[kStepAttempts]    attempts made (1 .. damping_retries + 1)
//   rep[kStepConverged]   a good step with |dx| < step_tolerance
//   rep[kStepReason + 2a] attempt a's step_reason, rep[.. + 1] its failed row
//   val[kStepLambda]      the damping golden prints for a good damped step
//                         (the grown lambda / damping_factor; 0 at attempt 0)
//   val[kStepNorm]        |dx| of the good step (sum of squares in index
//                         order, then sqrt; 0 without one)
//   val[kStepAttempt + 4a .. + 3]  attempt a's min and max Cholesky pivot,
//                         largest rotation and position norm of its step
// so the host can print golden's messages word for word. The norms take the
// larger value only when it compares greater (a NaN entry leaves them
// unchanged, as std::max in golden); finite means x - x == 0.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/be/be_band.h"
#include "navion/be/be_cholesky.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

inline constexpr int kStepMaxAttempts = 8;  // damping_retries <= 7

// golden BeParams' solver and step-control fields.
struct step_params {
  double pivot_floor, condition_limit;
  double damping_initial, damping_factor;
  int damping_retries;
  double max_step_rotation, max_step_position;
  double step_tolerance;
};

enum step_reason : int {
  kStepGood = 0,
  kStepNotPositive = 1,
  kStepIllConditioned = 2,
  kStepImplausible = 3
};

// Indices into rep / val.
inline constexpr int kStepOk = 0, kStepAttempts = 1, kStepConverged = 2, kStepReason = 3;
inline constexpr int kStepRepWords = kStepReason + 2 * kStepMaxAttempts;
inline constexpr int kStepLambda = 0, kStepNorm = 1, kStepAttempt = 2;
inline constexpr int kStepValWords = kStepAttempt + 4 * kStepMaxAttempts;

template <class T, class Sys>
void gn_step(const Sys& sys, Sys& work, int n, const step_params& p, T* dx, int* rep, T* val) {
  using L = typename Sys::layout;
  constexpr int kDim = Sys::kSlots * kS;
  const int m = n < 1 ? 1 : (n > Sys::kSlots ? Sys::kSlots : n);
  const int retries =
      p.damping_retries < 0
          ? 0
          : (p.damping_retries > kStepMaxAttempts - 1 ? kStepMaxAttempts - 1 : p.damping_retries);
step_clear:
  for (int k = 0; k < kStepRepWords; ++k) rep[k] = 0;
step_clear_val:
  for (int k = 0; k < kStepValWords; ++k) val[k] = T(0.0);
  T lambda = T(p.damping_initial);
  int good = 0, attempts = 0;
step_attempts:
  for (int a = 0; a <= retries; ++a) {
    if (good) break;
    attempts = a + 1;
  step_copy_h:
    NAVION_PIPELINE(1)
    for (int k = 0; k < L::kSize; ++k) work.h[k] = sys.h[k];
  step_copy_e:
    NAVION_PIPELINE(1)
    for (int k = 0; k < kDim; ++k) work.e[k] = sys.e[k];
    for (int k = 0; k < Sys::kSlots; ++k) work.touched[k] = sys.touched[k];
    if (a > 0) {
    step_damp:
      for (int i = 0; i < m; ++i) {
        const int o = L::offset(i, i);
        NAVION_PIPELINE(1)
        for (int k = 0; k < kS; ++k) {
          const T d = work.h[o + k * kS + k];
          work.h[o + k * kS + k] = d + (lambda * d + lambda);
        }
      }
      lambda = lambda * T(p.damping_factor);
    }
    const chol_report<T> c = band_cholesky<T>(work, m, T(p.pivot_floor), T(p.condition_limit));
    rep[kStepReason + 2 * a + 1] = c.failed_row;
    val[kStepAttempt + 4 * a] = c.min_pivot;
    val[kStepAttempt + 4 * a + 1] = c.max_pivot;
    if (c.status != kCholOk) {
      rep[kStepReason + 2 * a] =
          c.status == kCholNotPositive ? kStepNotPositive : kStepIllConditioned;
      continue;
    }
    band_solve<T>(work, m, work.e);
    T rot = T(0.0), pos = T(0.0);
    bool finite = true;
  step_check:
    for (int i = 0; i < m; ++i) {
      T r2 = T(0.0), p2 = T(0.0);
      for (int c3 = 0; c3 < 3; ++c3) {
        const T r = work.e[kS * i + c3], q = work.e[kS * i + 3 + c3];
        r2 = r2 + r * r;
        p2 = p2 + q * q;
      }
      const T rn = ksqrt(r2), pn = ksqrt(p2);
      if (rot < rn) rot = rn;
      if (pos < pn) pos = pn;
      NAVION_PIPELINE(1)
      for (int k = 0; k < kS; ++k) {
        const T v = work.e[kS * i + k];
        // NOLINTNEXTLINE(misc-redundant-expression): v - v is 0 for finite v only
        finite = finite && (v - v == T(0.0));
      }
    }
    val[kStepAttempt + 4 * a + 2] = rot;
    val[kStepAttempt + 4 * a + 3] = pos;
    if (finite && rot <= T(p.max_step_rotation) && pos <= T(p.max_step_position)) {
      rep[kStepReason + 2 * a] = kStepGood;
      good = 1;
      if (a > 0) val[kStepLambda] = lambda / T(p.damping_factor);
    } else {
      rep[kStepReason + 2 * a] = kStepImplausible;
    }
  }
  T s2 = T(0.0);
step_out:
  for (int k = 0; k < kDim; ++k) {
    const T v = good && k < kS * m ? work.e[k] : T(0.0);
    dx[k] = v;
    s2 = s2 + v * v;
  }
  const T norm = good ? ksqrt(s2) : T(0.0);
  rep[kStepOk] = good;
  rep[kStepAttempts] = attempts;
  rep[kStepConverged] = good && norm < T(p.step_tolerance) ? 1 : 0;
  val[kStepNorm] = norm;
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
