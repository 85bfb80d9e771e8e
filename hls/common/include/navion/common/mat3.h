// The 3x3 matrix and 3-vector helpers the IFE and BE kernels share (row-major
// m3, v3): products, transposes, hat, squared norm. Each is written once,
// in the operation order every user computes (sums left to right over the
// inner index), so C-sim and RTL of every block round the same way. They
// stay in namespace so3k, where the SO(3) maps of navion/ife/ife_so3.h that
// grew them live: the kernels' names (and the RTL's, which carries them)
// are unchanged.
//
// Kept apart: GV's fixed-point rotations and cross products
// (navion/gv/gv_stereo.h, gv_mono.h) round to 16 fraction bits after each
// product, and the BE's symmetric 3x3 solvers (be_dense_small.h,
// be_vision_factor.h) factor in their own orders.
#pragma once

#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::so3k {

template <class T>
struct v3 {
  T a[3];
};
template <class T>
struct m3 {
  T a[9];  // row-major
  T& operator()(int r, int c) { return a[3 * r + c]; }
  const T& operator()(int r, int c) const { return a[3 * r + c]; }
};

template <class T>
NAVION_INLINE m3<T> identity() {
  m3<T> m;
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) m.a[k] = T((k % 4 == 0) ? 1.0 : 0.0);
  return m;
}

template <class T>
NAVION_INLINE m3<T> mul(const m3<T>& A, const m3<T>& B) {
  m3<T> C;
  NAVION_UNROLL_FULL
  for (int r = 0; r < 3; ++r) {
    NAVION_UNROLL_FULL
    for (int c = 0; c < 3; ++c) C(r, c) = A(r, 0) * B(0, c) + A(r, 1) * B(1, c) + A(r, 2) * B(2, c);
  }
  return C;
}

// A^T B
template <class T>
NAVION_INLINE m3<T> mul_tn(const m3<T>& A, const m3<T>& B) {
  m3<T> C;
  NAVION_UNROLL_FULL
  for (int r = 0; r < 3; ++r) {
    NAVION_UNROLL_FULL
    for (int c = 0; c < 3; ++c) C(r, c) = A(0, r) * B(0, c) + A(1, r) * B(1, c) + A(2, r) * B(2, c);
  }
  return C;
}

// A B^T
template <class T>
NAVION_INLINE m3<T> mul_nt(const m3<T>& A, const m3<T>& B) {
  m3<T> C;
  NAVION_UNROLL_FULL
  for (int r = 0; r < 3; ++r) {
    NAVION_UNROLL_FULL
    for (int c = 0; c < 3; ++c) C(r, c) = A(r, 0) * B(c, 0) + A(r, 1) * B(c, 1) + A(r, 2) * B(c, 2);
  }
  return C;
}

template <class T>
NAVION_INLINE v3<T> mulv(const m3<T>& A, const v3<T>& x) {
  v3<T> y;
  NAVION_UNROLL_FULL
  for (int r = 0; r < 3; ++r) y.a[r] = A(r, 0) * x.a[0] + A(r, 1) * x.a[1] + A(r, 2) * x.a[2];
  return y;
}

// A^T x
template <class T>
NAVION_INLINE v3<T> mulv_t(const m3<T>& A, const v3<T>& x) {
  v3<T> y;
  NAVION_UNROLL_FULL
  for (int r = 0; r < 3; ++r) y.a[r] = A(0, r) * x.a[0] + A(1, r) * x.a[1] + A(2, r) * x.a[2];
  return y;
}

template <class T>
NAVION_INLINE m3<T> transpose(const m3<T>& A) {
  m3<T> B;
  NAVION_UNROLL_FULL
  for (int r = 0; r < 3; ++r) {
    NAVION_UNROLL_FULL
    for (int c = 0; c < 3; ++c) B(r, c) = A(c, r);
  }
  return B;
}

template <class T>
NAVION_INLINE m3<T> hat(const v3<T>& w) {
  m3<T> m;
  m(0, 0) = T(0.0), m(0, 1) = -w.a[2], m(0, 2) = w.a[1];
  m(1, 0) = w.a[2], m(1, 1) = T(0.0), m(1, 2) = -w.a[0];
  m(2, 0) = -w.a[1], m(2, 1) = w.a[0], m(2, 2) = T(0.0);
  return m;
}

template <class T>
NAVION_INLINE T norm2(const v3<T>& v) {
  return v.a[0] * v.a[0] + v.a[1] * v.a[1] + v.a[2] * v.a[2];
}

}  // namespace navion::kernels::so3k

NAVION_KERNEL_END
