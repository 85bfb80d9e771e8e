// Keyframe state of the back end and its manifold maps (golden/be/state.h):
// R_w_b, p_w_b, v_w_b, b_g, b_a; error state [dtheta, dp, dv, db_g, db_a];
// retraction R Exp(dtheta) (re-orthonormalized through the unit
// quaternion, as golden), everything else additive.
#pragma once

#include "navion/hls_pragmas.h"
#include "navion/ife/ife_so3.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

inline constexpr int kRot = 0, kPos = 3, kVel = 6, kBg = 9, kBa = 12;

template <class T>
struct kf_state {
  T R[9];  // R_w_b, row-major
  T p[3], v[3], bg[3], ba[3];
};

template <class T>
NAVION_INLINE so3k::m3<T> rot(const kf_state<T>& x) {
  so3k::m3<T> R;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) R.a[k] = x.R[k];
  return R;
}

template <class T>
NAVION_INLINE so3k::v3<T> vec3(const T* v) {
  return {{v[0], v[1], v[2]}};
}

template <class T>
void retract_state(kf_state<T>& x, const T* dx) {
  const so3k::m3<T> R = so3k::mul(rot(x), so3k::Exp(vec3(dx + kRot)));
  const so3k::m3<T> Rn = so3k::to_matrix(so3k::normalized(so3k::to_quaternion(R)));
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) x.R[k] = Rn.a[k];
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) {
    x.p[k] = x.p[k] + dx[kPos + k];
    x.v[k] = x.v[k] + dx[kVel + k];
    x.bg[k] = x.bg[k] + dx[kBg + k];
    x.ba[k] = x.ba[k] + dx[kBa + k];
  }
}

// d = a.local(b): [Log(R_a^T R_b), p_b - p_a, v_b - v_a, bg_b - bg_a, ba_b - ba_a].
template <class T>
void local_coordinates(const kf_state<T>& a, const kf_state<T>& b, T* d) {
  const so3k::v3<T> l = so3k::Log(so3k::mul_tn(rot(a), rot(b)));
  NAVION_UNROLL_FULL
  for (int k = 0; k < 3; ++k) {
    d[kRot + k] = l.a[k];
    d[kPos + k] = b.p[k] - a.p[k];
    d[kVel + k] = b.v[k] - a.v[k];
    d[kBg + k] = b.bg[k] - a.bg[k];
    d[kBa + k] = b.ba[k] - a.ba[k];
  }
}

// Retraction of the first n states of the window by dx (15 per keyframe).
template <class T, int N>
void retract_window(kf_state<T> x[N], int n, const T* dx) {
retract_keyframes:
  for (int k = 0; k < n; ++k) retract_state(x[k], dx + 15 * k);
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
