// SO(3) maps of the IFE and BE kernels on row-major 3x3 arrays (the 3x3
// and 3-vector helpers are navion/common/mat3.h): Exp,
// Log (through the unit quaternion, as golden/ife/so3.h), the right Jacobian
// and its inverse, the rotation-matrix/quaternion conversions used by the
// retraction. Small-angle series below kSmallAngle as the golden.
#pragma once

#include "navion/common/mat3.h"
#include "navion/hls_pragmas.h"
#include "navion/ife/ife_math.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::so3k {

using kmath::ksqrt;

inline constexpr double kSmallAngle = 1e-2;
inline constexpr double kLogSeries = 1e-5;

template <class T>
struct quat {
  T w, x, y, z;
};

// I + a W + b W^2 with W = hat(phi).
template <class T>
NAVION_INLINE m3<T> rodrigues_form(const v3<T>& phi, T a, T b) {
  const m3<T> W = hat(phi);
  const m3<T> W2 = mul(W, W);
  m3<T> R = identity<T>();
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) R.a[k] = R.a[k] + a * W.a[k] + b * W2.a[k];
  return R;
}

// (1 - cos t) / t^2 = 2 (sin(t/2) / t)^2, without cancellation.
template <class T>
NAVION_INLINE T one_minus_cos_over_t2(T t) {
  const T s = kmath::ksin(T(0.5) * t) / t;
  return T(2.0) * s * s;
}

template <class T>
m3<T> Exp(const v3<T>& phi) {
  const T t2 = norm2(phi);
  const T t = ksqrt(t2);
  T a, b;
  if (t < T(kSmallAngle)) {
    a = T(1.0) - t2 / T(6.0) * (T(1.0) - t2 / T(20.0) * (T(1.0) - t2 / T(42.0)));
    b = T(0.5) - t2 / T(24.0) * (T(1.0) - t2 / T(30.0) * (T(1.0) - t2 / T(56.0)));
  } else {
    a = kmath::ksin(t) / t;
    b = one_minus_cos_over_t2(t);
  }
  return rodrigues_form(phi, a, b);
}

// Jr(phi) = I - (1 - cos t)/t^2 W + (t - sin t)/t^3 W^2.
template <class T>
m3<T> right_jacobian(const v3<T>& phi) {
  const T t2 = norm2(phi);
  const T t = ksqrt(t2);
  T a, b;
  if (t < T(kSmallAngle)) {
    a = T(0.5) - t2 / T(24.0) * (T(1.0) - t2 / T(30.0) * (T(1.0) - t2 / T(56.0)));
    b = T(1.0 / 6.0) - t2 / T(120.0) * (T(1.0) - t2 / T(42.0) * (T(1.0) - t2 / T(72.0)));
  } else {
    a = one_minus_cos_over_t2(t);
    b = (t - kmath::ksin(t)) / (t2 * t);
  }
  return rodrigues_form(phi, -a, b);
}

// Jr(phi)^-1 = I + W/2 + (1/t^2 - (1 + cos t) / (2 t sin t)) W^2.
// Exp(phi) and right_jacobian(phi) with the same bits as the two calls,
// sharing the angle, its sine, (1 - cos t)/t^2 and hat(phi)^k (Exp's b is
// Jr's a in both branches), so hardware builds them once.
template <class T>
void exp_and_right_jacobian(const v3<T>& phi, m3<T>& E, m3<T>& J) {
  const T t2 = norm2(phi);
  const T t = ksqrt(t2);
  T ea, omc, jb;
  if (t < T(kSmallAngle)) {
    ea = T(1.0) - t2 / T(6.0) * (T(1.0) - t2 / T(20.0) * (T(1.0) - t2 / T(42.0)));
    omc = T(0.5) - t2 / T(24.0) * (T(1.0) - t2 / T(30.0) * (T(1.0) - t2 / T(56.0)));
    jb = T(1.0 / 6.0) - t2 / T(120.0) * (T(1.0) - t2 / T(42.0) * (T(1.0) - t2 / T(72.0)));
  } else {
    const T st = kmath::ksin(t);
    ea = st / t;
    omc = one_minus_cos_over_t2(t);
    jb = (t - st) / (t2 * t);
  }
  const m3<T> W = hat(phi);
  const m3<T> W2 = mul(W, W);
  const T ja = -omc;
  E = identity<T>();
  J = identity<T>();
  NAVION_UNROLL_FULL
  for (int k = 0; k < 9; ++k) {
    E.a[k] = E.a[k] + ea * W.a[k] + omc * W2.a[k];
    J.a[k] = J.a[k] + ja * W.a[k] + jb * W2.a[k];
  }
}

template <class T>
m3<T> right_jacobian_inverse(const v3<T>& phi) {
  const T t2 = norm2(phi);
  const T t = ksqrt(t2);
  T b;
  if (t < T(kSmallAngle)) {
    b = T(1.0 / 12.0) + t2 / T(720.0) + t2 * t2 / T(30240.0) + t2 * t2 * t2 / T(1209600.0);
  } else {
    b = T(1.0) / t2 - (T(1.0) + kmath::kcos(t)) / (T(2.0) * t * kmath::ksin(t));
  }
  return rodrigues_form(phi, T(0.5), b);
}

// Unit quaternion of a rotation matrix (Shepperd's method, the branch order
// of Eigen's Quaternion(Matrix3) that golden uses).
template <class T>
quat<T> to_quaternion(const m3<T>& m) {
  quat<T> q;
  const T tr = m(0, 0) + m(1, 1) + m(2, 2);
  if (tr > T(0.0)) {
    T t = ksqrt(tr + T(1.0));
    q.w = T(0.5) * t;
    t = T(0.5) / t;
    q.x = (m(2, 1) - m(1, 2)) * t;
    q.y = (m(0, 2) - m(2, 0)) * t;
    q.z = (m(1, 0) - m(0, 1)) * t;
  } else {
    int i = 0;
    if (m(1, 1) > m(0, 0)) i = 1;
    if (m(2, 2) > m(i, i)) i = 2;
    const int j = (i + 1) % 3, k = (j + 1) % 3;
    T t = ksqrt(m(i, i) - m(j, j) - m(k, k) + T(1.0));
    T v[3];
    v[i] = T(0.5) * t;
    t = T(0.5) / t;
    q.w = (m(k, j) - m(j, k)) * t;
    v[j] = (m(j, i) + m(i, j)) * t;
    v[k] = (m(k, i) + m(i, k)) * t;
    q.x = v[0], q.y = v[1], q.z = v[2];
  }
  return q;
}

template <class T>
NAVION_INLINE quat<T> normalized(const quat<T>& q) {
  const T n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (!(n2 > T(0.0))) return q;
  const T n = ksqrt(n2);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

template <class T>
m3<T> to_matrix(const quat<T>& q) {
  const T tx = T(2.0) * q.x, ty = T(2.0) * q.y, tz = T(2.0) * q.z;
  const T twx = tx * q.w, twy = ty * q.w, twz = tz * q.w;
  const T txx = tx * q.x, txy = ty * q.x, txz = tz * q.x;
  const T tyy = ty * q.y, tyz = tz * q.y, tzz = tz * q.z;
  m3<T> R;
  R(0, 0) = T(1.0) - (tyy + tzz), R(0, 1) = txy - twz, R(0, 2) = txz + twy;
  R(1, 0) = txy + twz, R(1, 1) = T(1.0) - (txx + tzz), R(1, 2) = tyz - twx;
  R(2, 0) = txz - twy, R(2, 1) = tyz + twx, R(2, 2) = T(1.0) - (txx + tyy);
  return R;
}

// Rotation vector of R, |result| <= pi.
template <class T>
v3<T> Log(const m3<T>& R) {
  quat<T> q = normalized(to_quaternion(R));
  if (q.w < T(0.0)) q = {-q.w, -q.x, -q.y, -q.z};
  const T n = ksqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  T s;
  if (n < T(kLogSeries)) {
    s = (T(2.0) / q.w) * (T(1.0) - n * n / (T(3.0) * q.w * q.w));
  } else {
    s = T(2.0) * kmath::katan2(n, q.w) / n;
  }
  return {{s * q.x, s * q.y, s * q.z}};
}

}  // namespace navion::kernels::so3k

NAVION_KERNEL_END
