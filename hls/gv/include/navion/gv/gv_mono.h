// GV, mono: gyro-informed 2-point RANSAC for the translation direction
// (paper section 2.1, Kneip et al. 2011) in fixed point, the hypothesis and
// consensus loop of golden's mono_ransac (golden/vfe/src/ransac.cpp): each
// correspondence gives the epipolar-plane normal n = (R f_prev) x f_curr;
// correspondences whose normal is longer than the threshold move (the
// others fit any t); two moving ones drawn by the shared generator (lfsr.h,
// golden's sequence) give t = n_a x n_b; a correspondence is an inlier when
// f_curr lies within the threshold angle of the plane through t and
// R f_prev:  (n_t . f_curr)^2 < thr^2 |n_t|^2 with n_t = t x R f_prev.
// Then, as golden, the least-squares direction over the best hypothesis'
// inliers (the smallest eigenvector of the sum of unit-normal outer
// products, by power iteration on its adjugate), its inliers, and its sign
// by the vote of points in front of / behind both cameras.
//
// Formats: unit bearings and rotation entries at 16 fraction bits; t is
// renormalized after the cross product so that its largest component lies
// in [2^15, 2^16) (a leading-zero count and a shift), which keeps every
// product of the residual test within 64 bits.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/common/lfsr.h"
#include "navion/gv/gv_stereo.h"
#include "navion/types/fixed.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels {

namespace gvk {

using bearing = fixed<18, 2, true>;   // unit-vector component
using raw_b = integer<18, true>;      // 16 fraction bits, |.| <= 2^16
using raw_tn = integer<18, true>;     // normalized t component, |.| < 2^16
using raw_cross = integer<36, true>;  // a x b of 18-bit values: |.| <= 2^33

NAVION_INLINE raw_b round16(const raw_cross& v) {
  return raw_b((v + raw_cross(1 << (kFrac - 1))) >> kFrac);
}

// Cross product of two 16-fraction-bit vectors, rounded back to 16 bits.
NAVION_INLINE void cross16(const raw_b a[3], const raw_b b[3], raw_b out[3]) {
  out[0] = round16(raw_cross(a[1] * b[2]) - raw_cross(a[2] * b[1]));
  out[1] = round16(raw_cross(a[2] * b[0]) - raw_cross(a[0] * b[2]));
  out[2] = round16(raw_cross(a[0] * b[1]) - raw_cross(a[1] * b[0]));
}

// |n|^2 at 32 fraction bits: < 3 * 2^34.
using norm2 = integer<36, false>;
// The squared threshold at 32 fraction bits: 24 bits cover thresholds up to
// 0.0625 rad (golden's is 1.4e-3) and keep thr^2 |n_t|^2 within 60 bits.
using thr2_t = integer<24, false>;

// f lies within the threshold of the plane through t and v (= R f_prev):
// (n_t . f)^2 < thr^2 |n_t|^2 with n_t = t x v, both sides at 32 fraction
// bits; a plane that does not exist (n_t = 0) fits.
NAVION_INLINE bool mono_inlier(const raw_b t[3], const raw_b v[3], const raw_b f[3],
                               const thr2_t& thr2) {
  raw_b nt[3];
  cross16(t, v, nt);  // |nt| components <= 2^17
  using dot_t = integer<40, true>;
  const dot_t dot = dot_t(dot_t(dot_t(nt[0] * f[0]) + dot_t(nt[1] * f[1]) + dot_t(nt[2] * f[2]) +
                                dot_t(1 << (kFrac - 1))) >>
                          kFrac);  // 16 fraction bits, |.| < 2^19
  const norm2 nt2 = norm2(norm2(nt[0] * nt[0]) + norm2(nt[1] * nt[1]) + norm2(nt[2] * nt[2]));
  const integer<42, false> lhs = integer<42, false>(dot * dot);
  const integer<42, false> rhs = integer<42, false>(integer<60, false>(thr2 * nt2) >> 32);
  return nt2 == norm2(0) || lhs < rhs;
}

// Shifts v (|.| < 2^(W-1)) so that its largest component lies in
// [2^15, 2^16) (left or right, by a leading-zero count); false for v = 0.
template <int W>
NAVION_INLINE bool normalize16(const integer<W, true> v[3], raw_tn out[3]) {
  using mag = integer<W, false>;
  mag big = 0;
n16_magnitude:
  for (int k = 0; k < 3; ++k) {
    const mag a =
        mag(v[k] < integer<W, true>(0) ? integer<W + 1, true>(-v[k]) : integer<W + 1, true>(v[k]));
    if (a > big) big = a;
  }
  if (big == mag(0)) return false;
  int len = 0;
n16_bitlen:
  for (int k = 0; k < W; ++k)
    if ((big >> k) != mag(0)) len = k + 1;
n16_shift:
  for (int k = 0; k < 3; ++k)
    out[k] = raw_tn(len > 16 ? integer<W, true>(v[k] >> (len - 16))
                             : integer<W, true>(v[k] << (16 - len)));
  return true;
}

// The right shift that brings every |v[k]| below 2^B.
template <int W, int N, int B>
NAVION_INLINE int shift_below(const integer<W, true> v[N]) {
  int sh = 0;
sb_entries:
  for (int k = 0; k < N; ++k) {
    const integer<W + 1, true> a =
        v[k] < integer<W, true>(0) ? integer<W + 1, true>(-v[k]) : integer<W + 1, true>(v[k]);
  sb_bits:
    for (int b = B; b < W; ++b)
      if ((a >> b) != integer<W + 1, true>(0) && b - B + 1 > sh) sh = b - B + 1;
  }
  return sh;
}

// Least-squares direction over the inliers, as golden: the eigenvector of
// A = sum u u^T (unit normals of the moving inliers) with the smallest
// eigenvalue, by power iteration on adj(A) (whose dominant eigenvector it
// is) from the best hypothesis; A and adj(A) normalized to 20 bits.
// Iterations converge by lambda_min / lambda_mid per step.
inline constexpr int kUnitFrac = 20;  // u_j u_k at 2^-20
inline constexpr int kPowerSteps = 8;
using a_t = integer<30, true>;    // sum over <= 255 inliers of |u_j u_k| <= 2^20
using an_t = integer<21, true>;   // normalized A entries
using adj_t = integer<44, true>;  // 2x2 minors of 21-bit entries
using y_t = integer<44, true>;    // adj x: 3 * 2^20 * 2^16

}  // namespace gvk

// f_prev, f_curr: n unit bearings (x, y, z per correspondence); R: R_curr_prev
// row-major; thr2_raw: the squared residual bound at 32 fraction bits
// (thr^2 * 2^32, below 2^24). Outputs: inliers of the refined direction, t
// (largest component in [2^15, 2^16)), status (golden's: kOk,
// kTooFewPoints, kLowParallax with every correspondence an inlier,
// kTooFewInliers), inlier count and iterations.
template <int MAXN, int MAX_IT>
gvk::result ransac_mono2(const gvk::bearing f_prev[3 * MAXN], const gvk::bearing f_curr[3 * MAXN],
                         const gvk::rot R[9], int n, int max_iterations, int min_inliers,
                         int thr2_raw, std::uint32_t seed, const std::uint8_t needed_for[MAXN + 1],
                         std::uint8_t inliers[MAXN], std::int32_t t_out[3]) {
  static_assert(MAXN <= 255, "sample indices and counts stay below 256 (lfsr32::below)");
  using namespace gvk;
  raw_b rf[3 * MAXN];         // R f_prev
  raw_b fc[3 * MAXN];         // f_curr
  raw_b nrm[3 * MAXN];        // epipolar-plane normals
  std::uint8_t moving[MAXN];  // indices of the moving correspondences
  std::uint8_t moves[MAXN];   // 1 when correspondence i moves
  result res{kTooFewPoints, 0, 0};
  t_out[0] = t_out[1] = t_out[2] = 0;
m2_clear:
  for (int i = 0; i < MAXN; ++i) inliers[i] = 0;
  if (n > MAXN) n = MAXN;  // the arrays hold MAXN matches
  if (n < min_inliers) return res;
  raw_b r[9];
m2_rotation:
  for (int k = 0; k < 9; ++k) r[k] = raw_b(R[k].template slc<18>(0));
  const thr2_t thr2 = thr2_t(thr2_raw);
  int m = 0;
m2_normals:
  for (int i = 0; i < MAXN; ++i) {
    if (i >= n) break;
    raw_b f[3], v[3], c[3];
  m2_load:
    for (int k = 0; k < 3; ++k) {
      f[k] = raw_b(f_prev[3 * i + k].template slc<18>(0));
      c[k] = raw_b(f_curr[3 * i + k].template slc<18>(0));
    }
  m2_rotate:
    for (int k = 0; k < 3; ++k)
      v[k] = round16(raw_cross(raw_cross(r[3 * k] * f[0]) + raw_cross(r[3 * k + 1] * f[1]) +
                               raw_cross(r[3 * k + 2] * f[2])));
    raw_b nn[3];
    cross16(v, c, nn);
  m2_store:
    for (int k = 0; k < 3; ++k) {
      rf[3 * i + k] = v[k];
      fc[3 * i + k] = c[k];
      nrm[3 * i + k] = nn[k];
    }
    const norm2 len2 = norm2(norm2(nn[0] * nn[0]) + norm2(nn[1] * nn[1]) + norm2(nn[2] * nn[2]));
    moves[i] = len2 > thr2 ? 1 : 0;
    if (len2 > thr2) {
      moving[m] = static_cast<std::uint8_t>(i);
      ++m;
    }
  }
  if (m < min_inliers) {
  m2_all:
    for (int i = 0; i < MAXN; ++i) {
      if (i >= n) break;
      inliers[i] = 1;
    }
    res.status = kLowParallax;
    res.inliers = n;
    return res;
  }
  lfsr32 rng = lfsr32::seeded(seed);
  int best = -1;
  raw_tn best_t[3] = {0, 0, 0};
  int needed = max_iterations;
m2_iterations:
  for (int it = 0; it < MAX_IT; ++it) {
    if (it >= needed) break;
    ++res.iterations;
    const int a = rng.below(m);
    int b = rng.below(m - 1);
    if (b >= a) ++b;
    const int ia = moving[a], ib = moving[b];
    // t = n_a x n_b at 32 fraction bits (exact), then normalized.
    raw_cross t[3];
    t[0] =
        raw_cross(nrm[3 * ia + 1] * nrm[3 * ib + 2]) - raw_cross(nrm[3 * ia + 2] * nrm[3 * ib + 1]);
    t[1] = raw_cross(nrm[3 * ia + 2] * nrm[3 * ib]) - raw_cross(nrm[3 * ia] * nrm[3 * ib + 2]);
    t[2] = raw_cross(nrm[3 * ia] * nrm[3 * ib + 1]) - raw_cross(nrm[3 * ia + 1] * nrm[3 * ib]);
    raw_tn tn[3];
    if (!normalize16<36>(t, tn)) continue;  // parallel planes: degenerate sample
    int c = 0;
  m2_count:
    for (int i = 0; i < MAXN; ++i) {
      if (i >= n) break;
      c += mono_inlier(tn, &rf[3 * i], &fc[3 * i], thr2) ? 1 : 0;
    }
    if (c > best) {
      best = c;
      best_t[0] = tn[0];
      best_t[1] = tn[1];
      best_t[2] = tn[2];
      const int table = needed_for[c];
      const int lo = table > it + 1 ? table : it + 1;
      needed = lo < max_iterations ? lo : max_iterations;
    }
  }
  if (best < 0) {
    res.status = kTooFewInliers;
    return res;
  }
m2_best_flags:
  for (int i = 0; i < MAXN; ++i) {
    if (i >= n) break;
    inliers[i] = mono_inlier(best_t, &rf[3 * i], &fc[3 * i], thr2) ? 1 : 0;
  }
  // A = sum over moving inliers of n n^T / |n|^2 (entries 00 01 02 11 12 22).
  a_t A[6] = {0, 0, 0, 0, 0, 0};
m2_normal_matrix:
  for (int i = 0; i < MAXN; ++i) {
    if (i >= n) break;
    if (!inliers[i] || !moves[i]) continue;
    const raw_b* v = &nrm[3 * i];
    const norm2 len2 = norm2(norm2(v[0] * v[0]) + norm2(v[1] * v[1]) + norm2(v[2] * v[2]));
  m2_outer:
    for (int e = 0; e < 6; ++e) {
      const int j = e < 3 ? 0 : (e < 5 ? 1 : 2);
      const int k = e < 3 ? e : (e < 5 ? e - 2 : 2);
      // (n_j n_k << 20) / |n|^2: a 56-bit dividend, |quotient| <= 2^20.
      using q_t = integer<56, true>;
      const q_t num = q_t(q_t(v[j] * v[k]) << kUnitFrac);
      A[e] = a_t(A[e] + a_t(num / len2));
    }
  }
  const int sa = shift_below<30, 6, 20>(A);
  an_t a[6];
m2_norm_a:
  for (int e = 0; e < 6; ++e) a[e] = an_t(A[e] >> sa);
  // adj(A) of the symmetric A (00 01 02 / 01 11 12 / 02 12 22).
  adj_t C[6];
  C[0] = adj_t(a[3] * a[5]) - adj_t(a[4] * a[4]);
  C[1] = adj_t(a[2] * a[4]) - adj_t(a[1] * a[5]);
  C[2] = adj_t(a[1] * a[4]) - adj_t(a[2] * a[3]);
  C[3] = adj_t(a[0] * a[5]) - adj_t(a[2] * a[2]);
  C[4] = adj_t(a[1] * a[2]) - adj_t(a[0] * a[4]);
  C[5] = adj_t(a[0] * a[3]) - adj_t(a[1] * a[1]);
  const int sc = shift_below<44, 6, 20>(C);
  an_t cn[6];
m2_norm_adj:
  for (int e = 0; e < 6; ++e) cn[e] = an_t(C[e] >> sc);
  raw_tn x[3] = {best_t[0], best_t[1], best_t[2]};
m2_power:
  for (int step = 0; step < kPowerSteps; ++step) {
    y_t y[3];
    y[0] = y_t(y_t(cn[0] * x[0]) + y_t(cn[1] * x[1]) + y_t(cn[2] * x[2]));
    y[1] = y_t(y_t(cn[1] * x[0]) + y_t(cn[3] * x[1]) + y_t(cn[4] * x[2]));
    y[2] = y_t(y_t(cn[2] * x[0]) + y_t(cn[4] * x[1]) + y_t(cn[5] * x[2]));
    raw_tn z[3];
    if (!normalize16<44>(y, z)) break;  // adj(A) = 0 (rank <= 1): keep the estimate
    x[0] = z[0];
    x[1] = z[1];
    x[2] = z[2];
  }
  // Inliers of the refined direction, and its sign: points in front of both
  // cameras, lambda_c f_curr = lambda_p R f_prev + t, by the signs of the
  // 2x2 normal equations' numerators (their determinant is >= 0).
  int c = 0, front = 0, back = 0;
m2_flags:
  for (int i = 0; i < MAXN; ++i) {
    if (i >= n) break;
    const raw_b* v = &rf[3 * i];
    const raw_b* f = &fc[3 * i];
    const bool in = mono_inlier(x, v, f, thr2);
    inliers[i] = in ? 1 : 0;
    c += in ? 1 : 0;
    if (!in || !moves[i]) continue;
    using d32 = integer<38, true>;  // dot products of 16-bit vectors, 32 fraction bits
    using d16 = integer<22, true>;  // rounded back to 16
    const auto dot = [](const raw_b* p, const raw_b* q) {
      return d16(
          (d32(d32(p[0] * q[0]) + d32(p[1] * q[1]) + d32(p[2] * q[2])) + d32(1 << (kFrac - 1))) >>
          kFrac);
    };
    const d16 aa = dot(v, v), bb = dot(v, f), dd = dot(f, f), e = dot(v, x), g = dot(f, x);
    using p_t = integer<45, true>;
    const p_t l0 = p_t(p_t(bb * g) - p_t(dd * e));  // lambda_p * det
    const p_t l1 = p_t(p_t(aa * g) - p_t(bb * e));  // lambda_c * det
    if (l0 > p_t(0) && l1 > p_t(0)) ++front;
    if (l0 < p_t(0) && l1 < p_t(0)) ++back;
  }
  if (back > front) {
    x[0] = raw_tn(-x[0]);
    x[1] = raw_tn(-x[1]);
    x[2] = raw_tn(-x[2]);
  }
  t_out[0] = static_cast<std::int32_t>(x[0].to_int64());
  t_out[1] = static_cast<std::int32_t>(x[1].to_int64());
  t_out[2] = static_cast<std::int32_t>(x[2].to_int64());
  res.inliers = c;
  res.status = c >= min_inliers ? kOk : kTooFewInliers;
  return res;
}

}  // namespace navion::kernels

NAVION_KERNEL_END
