// Structureless vision factor (golden/be/smart_factor.h, stereo_factor.h,
// mono_factor.h): a landmark seen from n <= AGE keyframes is triangulated
// at the current poses (stereo: from the disparity of its newest stereo
// observation, else the midpoint of the bearings; mono: the midpoint, with
// the parallax check), refined by Gauss-Newton on the landmark alone,
// checked (depth range, outliers, conditioning of its 3x3 information) and
// eliminated by the Schur complement
//   H = F^T F - F^T E (E^T E)^-1 E^T F,  e = -(F^T r - F^T E (E^T E)^-1 E^T r)
// with Huber-weighted rows whitened by pixel_sigma. The result is a dense
// 6n x 6n block over the poses of the observing keyframes (lower 6x6 blocks)
// and a 6n gradient, streamed entry by entry to a sink: landmark_sink keeps
// them in landmark_lin (the vision factor top), band_sink adds them straight
// into H's pose rows (the window's linearization: no landmark-sized scratch,
// one pass over the entries).
//
// The parallax test compares cosines (acos is decreasing): parallax < X
// degrees <=> min cos > cos(X pi / 180). The conditioning test takes the
// extreme eigenvalues of E^T E in closed form (golden: Eigen's eigen
// solver), (E^T E)^-1 its adjugate.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/be/be_band.h"
#include "navion/be/be_dense_small.h"
#include "navion/be/be_state.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

struct vision_camera {
  double R_c_b[9];  // body -> camera, row-major
  double t_c_b[3];  // body origin in the camera frame
  double f, cx, cy, cx_right, baseline;
};

struct vision_params {
  double pixel_sigma, huber_pixels, outlier_pixels, min_depth, max_depth, min_parallax_deg,
      landmark_condition;
  int triangulation_iterations;
  int stereo;  // 1: stereo landmarks (disparity start), 0: mono
};

// Golden's LandmarkStatus order, and one status of the fixed pattern.
enum landmark_status : int {
  kLmValid = 0,
  kLmTooFew = 1,
  kLmDegenerate = 2,
  kLmBehind = 3,
  kLmTooFar = 4,
  kLmOutlier = 5,
  kLmOutOfPattern = 6,  // observations farther apart than the track age allows
};

template <class T, int AGE>
struct landmark_lin {
  int status;
  int n;
  T p_w[3];
  T H[(6 * AGE) * (6 * AGE)];  // row-major, stride 6 AGE; lower 6x6 blocks valid
  T e[6 * AGE];
  T cost;
  T max_error_px;
};

// One observation: the window slot of its keyframe, (u_l, v, u_r) pixels,
// u_r used only when right.
template <class T>
struct vision_obs {
  int slot;
  T z[3];
  bool right;
};

namespace vis {

using so3k::m3;
using so3k::v3;

template <class T>
NAVION_INLINE m3<T> Rcb(const vision_camera& c) {
  m3<T> R;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) R.a[k] = T(c.R_c_b[k]);
  return R;
}

template <class T>
NAVION_INLINE v3<T> to_camera(const vision_camera& cam, const kf_state<T>& x, const T p[3]) {
  v3<T> d;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) d.a[k] = p[k] - x.p[k];
  const v3<T> pb = so3k::mulv_t(rot(x), d);
  v3<T> c = so3k::mulv(Rcb<T>(cam), pb);
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) c.a[k] = c.a[k] + T(cam.t_c_b[k]);
  return c;
}

// The reprojection residual of the point at c in the camera frame, iz = 1 / c_z.
template <class T>
NAVION_INLINE v3<T> residual_at(const vision_camera& cam, const v3<T>& c, T iz,
                                const vision_obs<T>& m) {
  const T f = T(cam.f);
  v3<T> r;
  r.a[0] = f * c.a[0] * iz + T(cam.cx) - m.z[0];
  r.a[1] = f * c.a[1] * iz + T(cam.cy) - m.z[1];
  r.a[2] = m.right ? f * (c.a[0] - T(cam.baseline)) * iz + T(cam.cx_right) - m.z[2] : T(0.0);
  return r;
}

template <class T>
NAVION_INLINE v3<T> residual(const vision_camera& cam, const kf_state<T>& x, const T p[3],
                             const vision_obs<T>& m) {
  const v3<T> c = to_camera(cam, x, p);
  return residual_at(cam, c, T(1.0) / c.a[2], m);
}

// Residual, F^T (6 x 3: F, 3 x 6, is the pose Jacobian; F^T row-major, so
// that F^T[i][t] of one t sits in one bank of a cyclic-3 partition) and E
// (3 x 3, landmark).
template <class T>
v3<T> linearize_observation(const vision_camera& cam, const kf_state<T>& x, const T p[3],
                            const vision_obs<T>& m, T F[18], T E[9], v3<T>* c_out = nullptr) {
  v3<T> d;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) d.a[k] = p[k] - x.p[k];
  const m3<T> R = rot(x);
  const v3<T> pb = so3k::mulv_t(R, d);
  v3<T> c = so3k::mulv(Rcb<T>(cam), pb);
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) c.a[k] = c.a[k] + T(cam.t_c_b[k]);
  const T iz = T(1.0) / c.a[2];
  const T f = T(cam.f);
  m3<T> P;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) P.a[k] = T(0.0);
  P(0, 0) = f * iz;
  P(0, 2) = -f * c.a[0] * iz * iz;
  P(1, 1) = f * iz;
  P(1, 2) = -f * c.a[1] * iz * iz;
  if (m.right) {
    P(2, 0) = f * iz;
    P(2, 2) = -f * (c.a[0] - T(cam.baseline)) * iz * iz;
  }
  // P R_cb without P's structural zeros (P01, P10, P21; the third row only
  // for a right observation).
  const m3<T> Rc = Rcb<T>(cam);
  m3<T> PR;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) {
    PR(0, k) = P(0, 0) * Rc(0, k) + P(0, 2) * Rc(2, k);
    PR(1, k) = P(1, 1) * Rc(1, k) + P(1, 2) * Rc(2, k);
    PR(2, k) = m.right ? P(2, 0) * Rc(0, k) + P(2, 2) * Rc(2, k) : T(0.0);
  }
  const m3<T> F0 = so3k::mul(PR, so3k::hat(pb));
  const m3<T> Em = so3k::mul_nt(PR, R);  // PR R^T
  NAVION_UNROLL_FULL
  for (int a = 0; a < 3; ++a) {
    NAVION_UNROLL_FULL
    for (int b = 0; b < 3; ++b) {
      F[b * 3 + a] = F0(a, b);
      F[(3 + b) * 3 + a] = -Em(a, b);
      E[a * 3 + b] = Em(a, b);
    }
  }
  if (c_out) *c_out = c;
  return residual_at(cam, c, iz, m);  // c and iz as residual() has them
}

// Per observation, a 6 x 3 block (F^T, C = F^T E, C A^-1) row by row in
// rows of four words, in an array partitioned cyclic 4: column t is bank t
// (bank 3 is never used), so that a pipelined loop reads the three entries
// of a row in one cycle. (k, i, t): observation, row, column.
NAVION_INLINE int b63(int k, int i, int t) { return (6 * k + i) * 4 + t; }

template <class T>
NAVION_INLINE T norm3(const v3<T>& v) {
  return ksqrt(so3k::norm2(v));
}

template <class T>
NAVION_INLINE bool finite3(const T p[3]) {
  return p[0] - p[0] == T(0.0) && p[1] - p[1] == T(0.0) && p[2] - p[2] == T(0.0);
}

// Gauss-Newton on the landmark alone; false if its information is singular
// or a point falls behind a camera.
template <class T, int AGE>
bool refine(const vision_camera& cam, const vision_params& prm, const kf_state<T>* xs,
            const vision_obs<T> obs[AGE], int n, T p[3]) {
  T F[18], E[9];
refine_iterations:
  for (int it = 0; it < prm.triangulation_iterations; ++it) {
    T A[9], b[3];
    NAVION_UNROLL_FULL
    for (int k = 0; k < 9; ++k) A[k] = T(0.0);
    NAVION_UNROLL_FULL
    for (int k = 0; k < 3; ++k) b[k] = T(0.0);
    // A point behind a camera fails the landmark after the pass (no early
    // exit, so that the loop pipelines; A and b are then not used).
    bool behind = false;
  refine_observations:
    NAVION_PIPELINE(1)
    for (int k = 0; k < n; ++k) {
      const vision_obs<T> m = obs[k];
      const kf_state<T> x = xs[m.slot];  // read once: registers
      v3<T> c;
      const v3<T> r = linearize_observation(cam, x, p, m, F, E, &c);
      if (c.a[2] <= T(1e-6)) behind = true;
      NAVION_UNROLL_FULL
      for (int i = 0; i < 3; ++i) {
        NAVION_UNROLL_FULL
        for (int j = 0; j < 3; ++j) {
          // A stays symmetric: (i, j) and (j, i) add the same bits.
          if (j < i) {
            A[i * 3 + j] = A[j * 3 + i];
          } else {
            A[i * 3 + j] = A[i * 3 + j] + (E[i] * E[j] + E[3 + i] * E[3 + j] + E[6 + i] * E[6 + j]);
          }
        }
        b[i] = b[i] + (E[i] * r.a[0] + E[3 + i] * r.a[1] + E[6 + i] * r.a[2]);
      }
    }
    if (behind) return false;
    T dl[3];
    if (!ldlt_solve3(A, b, dl)) return false;
    NAVION_UNROLL_FULL
    for (int k = 0; k < 3; ++k) p[k] = p[k] - dl[k];
    if (!finite3(p)) return false;
    const T nd = ksqrt(dl[0] * dl[0] + dl[1] * dl[1] + dl[2] * dl[2]);
    const T np = ksqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    if (nd < T(1e-9) * (T(1.0) + np)) break;
  }
  return true;
}

// Camera centre and unit bearing in the world.
template <class T>
void ray(const vision_camera& cam, const kf_state<T>& x, const vision_obs<T>& m, T o[3], T d[3]) {
  const m3<T> Rwc = so3k::mul_nt(rot(x), Rcb<T>(cam));
  const v3<T> t = so3k::mulv(Rwc, v3<T>{{T(cam.t_c_b[0]), T(cam.t_c_b[1]), T(cam.t_c_b[2])}});
  const T f = T(cam.f);
  const v3<T> dc{{(m.z[0] - T(cam.cx)) / f, (m.z[1] - T(cam.cy)) / f, T(1.0)}};
  const v3<T> dw = so3k::mulv(Rwc, dc);
  const T nn = norm3(dw);
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) {
    o[k] = x.p[k] - t.a[k];
    d[k] = dw.a[k] / nn;
  }
}

// Midpoint of the bearings; false when (nearly) parallel or below the
// parallax cosine bound cos_min_parallax (pass 2 to skip that test).
template <class T, int AGE>
bool midpoint(const vision_camera& cam, const kf_state<T>* xs, const vision_obs<T> obs[AGE], int n,
              T cos_min_parallax, T p[3]) {
  T A[9], b[3], o[AGE][3], d[AGE][3];
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) A[k] = T(0.0);
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) b[k] = T(0.0);
  T min_cos = T(1.0);
midpoint_rays:
  for (int k = 0; k < n; ++k) {
    ray(cam, xs[obs[k].slot], obs[k], o[k], d[k]);
    T Pm[9];
    NAVION_UNROLL_FULL
    for (int i = 0; i < 3; ++i) {
      NAVION_UNROLL_FULL
      for (int j = 0; j < 3; ++j) Pm[i * 3 + j] = T(i == j ? 1.0 : 0.0) - d[k][i] * d[k][j];
    }
    NAVION_UNROLL_FULL
    for (int i = 0; i < 9; ++i) A[i] = A[i] + Pm[i];
    NAVION_UNROLL_FULL
    for (int i = 0; i < 3; ++i)
      b[i] = b[i] + (Pm[i * 3] * o[k][0] + Pm[i * 3 + 1] * o[k][1] + Pm[i * 3 + 2] * o[k][2]);
    for (int l = 0; l < k; ++l) {
      const T c = d[k][0] * d[l][0] + d[k][1] * d[l][1] + d[k][2] * d[l][2];
      if (c < min_cos) min_cos = c;
    }
  }
  // parallax < 1e-3 degrees: cos(1e-3 pi / 180) = 1 - 1.523e-10.
  if (n < 2 || min_cos > T(0.99999999984769128)) return false;
  if (min_cos > cos_min_parallax) return false;
  if (!ldlt_solve3(A, b, p)) return false;
  return finite3(p);
}

// The smallest and largest eigenvalue of a symmetric 3 x 3 A (the
// trigonometric closed form, as Eigen's computeDirect: A - q I scaled by
// p has its eigenvalues at 2 cos(phi + 2 pi k / 3), phi = acos(det / 2) / 3).
// The smallest loses about eps * lmax to cancellation, far below what the
// conditioning test (lmin > 1e-6 lmax) can see.
template <class T>
NAVION_INLINE void sym3_eigen_extremes(const T A[9], T& lmin, T& lmax) {
  const T q = (A[0] + A[4] + A[8]) / T(3.0);
  const T p1 = A[1] * A[1] + A[2] * A[2] + A[5] * A[5];
  const T b0 = A[0] - q, b4 = A[4] - q, b8 = A[8] - q;
  const T p2 = b0 * b0 + b4 * b4 + b8 * b8 + T(2.0) * p1;
  if (!(p2 > T(0.0))) {  // A = q I (or not a number)
    lmin = q, lmax = q;
    return;
  }
  const T pp = ksqrt(p2 / T(6.0));
  const T ip = T(1.0) / pp;
  const T c0 = b0 * ip, c4 = b4 * ip, c8 = b8 * ip, c1 = A[1] * ip, c2 = A[2] * ip, c5 = A[5] * ip;
  const T det = c0 * (c4 * c8 - c5 * c5) - c1 * (c1 * c8 - c5 * c2) + c2 * (c1 * c5 - c4 * c2);
  T r = T(0.5) * det;
  if (r < T(-1.0)) r = T(-1.0);
  if (r > T(1.0)) r = T(1.0);
  const T phi = kmath::katan2(ksqrt(T(1.0) - r * r), r) / T(3.0);
  lmax = q + T(2.0) * pp * kmath::kcos(phi);
  lmin = q + T(2.0) * pp * kmath::kcos(phi + T(2.0 * kmath::kPi / 3.0));
}

// A^-1 = adj(A) / det(A) for a symmetric 3 x 3 A (positive definite here);
// returns det(A), and the leading 2 x 2 minor in *minor2.
template <class T>
NAVION_INLINE T sym3_inverse(const T A[9], T Ai[9], T* minor2) {
  const T c00 = A[4] * A[8] - A[5] * A[5], c01 = A[5] * A[2] - A[1] * A[8],
          c02 = A[1] * A[5] - A[4] * A[2];
  const T c11 = A[0] * A[8] - A[2] * A[2], c12 = A[1] * A[2] - A[0] * A[5],
          c22 = A[0] * A[4] - A[1] * A[1];
  const T det = A[0] * c00 + A[1] * c01 + A[2] * c02;
  const T id = T(1.0) / det;
  *minor2 = c22;
  Ai[0] = c00 * id, Ai[1] = c01 * id, Ai[2] = c02 * id;
  Ai[3] = Ai[1], Ai[4] = c11 * id, Ai[5] = c12 * id;
  Ai[6] = Ai[2], Ai[7] = Ai[5], Ai[8] = c22 * id;
  return det;
}

// Golden's test lmin > cond lmax on the eigenvalues of a symmetric 3 x 3 A,
// with Ai = A^-1 from sym3_inverse. For a positive definite A (Sylvester:
// A00, the leading minor and det positive) the condition number k = lmax /
// lmin lies in [x / 9, x], x = tr(A) tr(A^-1); when x decides the test with
// a margin (1e-6, far above the rounding of x) the eigenvalues are not
// needed, else they come in closed form.
template <class T>
NAVION_INLINE bool sym3_conditioned(const T A[9], const T Ai[9], T det, T minor2, T cond) {
  const bool pd = A[0] > T(0.0) && minor2 > T(0.0) && det > T(0.0);
  const T x = (A[0] + A[4] + A[8]) * (Ai[0] + Ai[4] + Ai[8]);
  if (pd && x < T(1e15) && x * cond < T(1.0 - 1e-6)) return true;  // k <= x < 1 / cond
  if (pd && x * cond > T(9.0 * (1.0 + 1e-6))) return false;        // k >= x / 9 > 1 / cond
  T lmin, lmax;
  sym3_eigen_extremes(A, lmin, lmax);
  return lmin > cond * lmax && lmax > T(0.0);
}

}  // namespace vis

// Sinks of a landmark's Schur complement: accept(obs, n) is asked once the
// landmark is valid (false: out of the sink's pattern, nothing is written),
// then h(a, c, i, j, v) gets entry (i, j) of block (a, c), c <= a, and
// e(a, i, v) entry i of observation a's gradient.
template <class T, int AGE>
struct landmark_sink {
  landmark_lin<T, AGE>& l;
  bool accept(const vision_obs<T>*, int) { return true; }
  NAVION_INLINE void h(int a, int c, int i, int j, T v) {
    l.H[(6 * a + i) * (6 * AGE) + 6 * c + j] = v;
  }
  NAVION_INLINE void e(int a, int i, T v) { l.e[6 * a + i] = v; }
};

// Adds the blocks at the window slots of the observations (increasing); a
// landmark whose observations are farther apart than the pattern holds is
// refused.
template <class T, class Sys>
struct band_sink {
  using L = typename Sys::layout;
  explicit band_sink(Sys& sys) : s(sys) {}  // the tables are written by accept()
  Sys& s;
  int slot[Sys::kAge];
  int block[Sys::kAge * Sys::kAge];  // first word of block (a, c), c <= a
  bool accept(const vision_obs<T>* obs, int n) {
    for (int a = 0; a < n; ++a)
      if (obs[a].slot - obs[0].slot > L::kBand || (a > 0 && obs[a].slot <= obs[a - 1].slot))
        return false;
    for (int a = 0; a < n; ++a) {
      slot[a] = obs[a].slot;
      s.touched[obs[a].slot] = true;
    }
    for (int a = 0; a < n; ++a) {
      const int sa = slot[a];
      NAVION_PIPELINE(1)
      for (int c = 0; c <= a; ++c) block[a * Sys::kAge + c] = L::offset(sa, slot[c]);
    }
    return true;
  }
  NAVION_INLINE void h(int a, int c, int i, int j, T v) {
    const int w = block[a * Sys::kAge + c] + i * kS + j;
    s.h[w] = s.h[w] + v;
  }
  NAVION_INLINE void e(int a, int i, T v) { s.e[slot[a] * kS + i] = s.e[slot[a] * kS + i] + v; }
};

// Triangulates, checks and eliminates one landmark into `sink`. obs[k] is
// the k-th observation (oldest first).
template <class T, int AGE, class Sink>
void vision_linearize(const vision_camera& cam_in, const vision_params& prm_in,
                      const kf_state<T>* xs, const vision_obs<T> obs[AGE], int n,
                      landmark_lin<T, AGE>& out, Sink& sink) {
  // The camera and the parameters in registers: every observation uses them.
  const vision_camera cam = cam_in;
  const vision_params prm = prm_in;
  out.n = n;
  out.cost = T(0.0);
  out.max_error_px = T(0.0);
  out.status = kLmTooFew;
  if (n < 2) return;
  T p[3];
  bool have = false;
  if (prm.stereo) {
  stereo_start:
    for (int k = n - 1; k >= 0 && !have; --k) {
      const vision_obs<T>& m = obs[k];
      if (!m.right) continue;
      const T dsp = (m.z[0] - T(cam.cx)) - (m.z[2] - T(cam.cx_right));
      if (!(dsp > T(0.0))) continue;
      const T f = T(cam.f);
      const T Z = f * T(cam.baseline) / dsp;
      so3k::v3<T> pc{{(m.z[0] - T(cam.cx)) * Z / f, (m.z[1] - T(cam.cy)) * Z / f, Z}};
      NAVION_UNROLL_FULL
      for (int c = 0; c < 3; ++c) pc.a[c] = pc.a[c] - T(cam.t_c_b[c]);
      const so3k::v3<T> pb = so3k::mulv_t(vis::Rcb<T>(cam), pc);
      const kf_state<T>& x = xs[m.slot];
      const so3k::v3<T> pw = so3k::mulv(rot(x), pb);
      NAVION_UNROLL_FULL
      for (int c = 0; c < 3; ++c) p[c] = pw.a[c] + x.p[c];
      have = true;
    }
  }
  if (!have) {
    const T cos_par = kmath::kcos(T(prm.min_parallax_deg) * T(kmath::kPi / 180.0));
    have = vis::midpoint<T, AGE>(cam, xs, obs, n, cos_par, p);
    if (!have) {
      out.status = kLmDegenerate;
      return;
    }
  }
  if (!vis::refine<T, AGE>(cam, prm, xs, obs, n, p)) {
    out.status = kLmDegenerate;
    return;
  }
  NAVION_UNROLL_FULL
  for (int c = 0; c < 3; ++c) out.p_w[c] = p[c];
  // The first observation that fails decides the status; the largest
  // error is over the observations before it. No early exit, so that the
  // loop pipelines.
  // Squared norms in the loop (no root per observation): the root of the
  // largest square is the largest root (the rounded root is monotonic), and
  // |c| > max_depth is |c|^2 > max_depth^2 up to the last bit of both.
  T max_err2 = T(0.0);
  int bad = kLmValid;
  const T max_depth2 = T(prm.max_depth) * T(prm.max_depth);
vision_checks:
  NAVION_PIPELINE(1)
  for (int k = 0; k < n; ++k) {
    const vision_obs<T> m = obs[k];
    const kf_state<T> x = xs[m.slot];
    const so3k::v3<T> c = vis::to_camera(cam, x, p);
    const bool behind = !(c.a[2] >= T(prm.min_depth));
    const bool too_far = so3k::norm2(c) > max_depth2;
    const T err2 = so3k::norm2(vis::residual_at(cam, c, T(1.0) / c.a[2], m));
    if (bad == kLmValid) {
      if (behind) {
        bad = kLmBehind;
      } else if (too_far) {
        bad = kLmTooFar;
      } else if (err2 > max_err2) {
        max_err2 = err2;
      }
    }
  }
  out.max_error_px = ksqrt(max_err2);
  if (bad != kLmValid) {
    out.status = bad;
    return;
  }
  if (out.max_error_px > T(prm.outlier_pixels)) {
    out.status = kLmOutlier;
    return;
  }

  // Whitened, Huber-weighted rows.
  const T inv_sigma = T(1.0) / T(prm.pixel_sigma);
  const T k_huber = T(prm.huber_pixels) * inv_sigma;
  T F[24 * AGE], Fd[24 * AGE];  // F^T per observation, vis::b63, and a copy (two reads per bank)
  NAVION_ARRAY_PARTITION(F, cyclic, 4);
  NAVION_ARRAY_PARTITION(Fd, cyclic, 4);
  T E[AGE][9], r[AGE][3];
  T A[9], b[3];
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) A[k] = T(0.0);
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) b[k] = T(0.0);
  T chi2 = T(0.0);
vision_rows:
  NAVION_PIPELINE(1)
  for (int k = 0; k < n; ++k) {
    T Fo[18], Eo[9];
    const vision_obs<T> m = obs[k];
    const kf_state<T> x = xs[m.slot];
    so3k::v3<T> rr = vis::linearize_observation(cam, x, p, m, Fo, Eo);
    NAVION_UNROLL_FULL
    for (int c = 0; c < 3; ++c) rr.a[c] = rr.a[c] * inv_sigma;
    const T s = vis::norm3(rr);
    T w = T(1.0);
    if (k_huber > T(0.0) && s > k_huber) {
      w = k_huber / s;
      chi2 = chi2 + (T(2.0) * k_huber * s - k_huber * k_huber);
    } else {
      chi2 = chi2 + s * s;
    }
    const T sqw = ksqrt(w);
    const T sw = sqw * inv_sigma;
    NAVION_UNROLL_FULL
    for (int c = 0; c < 18; ++c) Fo[c] = Fo[c] * sw;
    NAVION_UNROLL_FULL
    for (int c = 0; c < 9; ++c) Eo[c] = Eo[c] * sw;
    T ro[3];
    NAVION_UNROLL_FULL
    for (int c = 0; c < 3; ++c) ro[c] = sqw * rr.a[c];
    NAVION_UNROLL_FULL
    for (int i = 0; i < 3; ++i) {
      NAVION_UNROLL_FULL
      for (int j = 0; j < 3; ++j) {
        if (j < i) {
          A[i * 3 + j] = A[j * 3 + i];  // symmetric: the same bits
        } else {
          A[i * 3 + j] =
              A[i * 3 + j] + (Eo[i] * Eo[j] + Eo[3 + i] * Eo[3 + j] + Eo[6 + i] * Eo[6 + j]);
        }
      }
      b[i] = b[i] + (Eo[i] * ro[0] + Eo[3 + i] * ro[1] + Eo[6 + i] * ro[2]);
    }
    NAVION_UNROLL_FULL
    for (int i = 0; i < 6; ++i) {
      NAVION_UNROLL_FULL
      for (int t = 0; t < 3; ++t) {
        F[vis::b63(k, i, t)] = Fo[i * 3 + t];
        Fd[vis::b63(k, i, t)] = Fo[i * 3 + t];
      }
    }
    NAVION_UNROLL_FULL
    for (int c = 0; c < 9; ++c) E[k][c] = Eo[c];
    NAVION_UNROLL_FULL
    for (int c = 0; c < 3; ++c) r[k][c] = ro[c];
  }
  // A^-1 from its adjugate; the conditioning test on the extreme
  // eigenvalues of A = E^T E (sym3_conditioned).
  T Ainv[9], Ab[3], minor2;
  const T det = vis::sym3_inverse(A, Ainv, &minor2);
  if (!vis::sym3_conditioned(A, Ainv, det, minor2, T(prm.landmark_condition))) {
    out.status = kLmDegenerate;
    return;
  }
  NAVION_UNROLL_FULL
  for (int i = 0; i < 3; ++i)
    Ab[i] = Ainv[i * 3] * b[0] + Ainv[i * 3 + 1] * b[1] + Ainv[i * 3 + 2] * b[2];

  // C_a = F_a^T E_a (6 x 3), CA_a = C_a A^-1.
  T C[24 * AGE], CA[24 * AGE];  // vis::b63
  NAVION_ARRAY_PARTITION(C, cyclic, 4);
  NAVION_ARRAY_PARTITION(CA, cyclic, 4);
vision_schur_c:
  NAVION_PIPELINE(1)
  for (int k = 0; k < n; ++k) {
    T e9[9];  // E_k read once
    NAVION_UNROLL_FULL
    for (int c = 0; c < 9; ++c) e9[c] = E[k][c];
    NAVION_UNROLL_FULL
    for (int i = 0; i < 6; ++i) {
      T ci[3], fi[3];  // row i of F^T read once
      NAVION_UNROLL_FULL
      for (int t = 0; t < 3; ++t) fi[t] = F[vis::b63(k, i, t)];
      NAVION_UNROLL_FULL
      for (int j = 0; j < 3; ++j) {
        T s = T(0.0);
        NAVION_UNROLL_FULL
        for (int t = 0; t < 3; ++t) s = s + fi[t] * e9[t * 3 + j];
        ci[j] = s;
        C[vis::b63(k, i, j)] = s;
      }
      NAVION_UNROLL_FULL
      for (int j = 0; j < 3; ++j)
        CA[vis::b63(k, i, j)] = ci[0] * Ainv[j] + ci[1] * Ainv[3 + j] + ci[2] * Ainv[6 + j];
    }
  }
  if (!sink.accept(obs, n)) {
    out.status = kLmOutOfPattern;
    return;
  }
  // H_ac = F_a^T F_a [a == c] - CA_a C_c^T, 6 x 6 per pair c <= a, one entry
  // per pipelined iteration over the pairs (row/column counters); the terms
  // of every entry in the order of the plain loops.
  int a = 0, c = 0, i = 0, j = 0;
vision_schur:
  NAVION_PIPELINE(1)
  NAVION_INDEPENDENT  // one entry per iteration
      for (int q = 0; q < 18 * n * (n + 1); ++q) {
    T hd = T(0.0);
    hd = hd + F[vis::b63(a, i, 0)] * Fd[vis::b63(a, j, 0)];
    hd = hd + F[vis::b63(a, i, 1)] * Fd[vis::b63(a, j, 1)];
    hd = hd + F[vis::b63(a, i, 2)] * Fd[vis::b63(a, j, 2)];
    const T h = c == a ? hd : T(0.0);
    const T sc = CA[vis::b63(a, i, 0)] * C[vis::b63(c, j, 0)] +
                 CA[vis::b63(a, i, 1)] * C[vis::b63(c, j, 1)] +
                 CA[vis::b63(a, i, 2)] * C[vis::b63(c, j, 2)];
    sink.h(a, c, i, j, h - sc);
    if (j == 5) {
      j = 0;
      if (i == 5) {
        i = 0;
        if (c == a) {
          c = 0;
          ++a;
        } else {
          ++c;
        }
      } else {
        ++i;
      }
    } else {
      ++j;
    }
  }
vision_gradient:
  NAVION_PIPELINE(1)
  NAVION_INDEPENDENT  // one observation's six entries per iteration
      for (int k = 0; k < n; ++k) {
    T rk[3];  // read once
    NAVION_UNROLL_FULL
    for (int t = 0; t < 3; ++t) rk[t] = r[k][t];
    NAVION_UNROLL_FULL
    for (int r6 = 0; r6 < 6; ++r6) {
      T g = T(0.0);
      NAVION_UNROLL_FULL
      for (int t = 0; t < 3; ++t) g = g + F[vis::b63(k, r6, t)] * rk[t];
      g = g - (C[vis::b63(k, r6, 0)] * Ab[0] + C[vis::b63(k, r6, 1)] * Ab[1] +
               C[vis::b63(k, r6, 2)] * Ab[2]);
      sink.e(k, r6, -g);
    }
  }
  out.cost = T(0.5) * (chi2 - (b[0] * Ab[0] + b[1] * Ab[1] + b[2] * Ab[2]));
  out.status = kLmValid;
}

// Into landmark_lin's H and e.
template <class T, int AGE>
void vision_linearize(const vision_camera& cam, const vision_params& prm, const kf_state<T>* xs,
                      const vision_obs<T> obs[AGE], int n, landmark_lin<T, AGE>& out) {
  landmark_sink<T, AGE> sink{out};
  vision_linearize<T, AGE>(cam, prm, xs, obs, n, out, sink);
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
