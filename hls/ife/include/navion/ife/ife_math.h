// Scalar double-precision functions for the IFE and BE kernels, built from
// the operators of the FP64 library only (add, multiply, divide, square
// root, compare, conversions): no libm.
//
//  - sin/cos: Cody-Waite reduction by pi/2 (pi/2 split in a 33-bit head and
//    its tail, exact k*head for |k| < 2^20), then Taylor polynomials on
//    [-pi/4, pi/4] to x^17 / x^18, whose first dropped term is below
//    1e-19: within about 1 ulp of the correctly rounded value for
//    |x| < 1e5 (tested against glibc over [-40, 40]).
//  - atan2: octant folding to atan(z), z in [0, 1]; z > tan(pi/8) moves by
//    pi/4; one half-angle step z / (1 + sqrt(1 + z^2)) brings |z| below
//    tan(pi/16) where 13 series terms leave less than 1e-18.
//  - sqrt is the FP64 library's square-root unit (IEEE exact), written as
//    __builtin_sqrt so that clang emits llvm.sqrt, not a libm call.
//
// Every function is a template over the scalar type so that tests can count
// operations with an instrumented type; ksqrt is found by argument-dependent
// lookup for such a type.
#pragma once

#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::kmath {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kPiOver2 = 1.57079632679489661923;
inline constexpr double kPiOver4 = 0.78539816339744830962;
inline constexpr double kTwoOverPi = 0.63661977236758134308;
// pi/2 = kPio2Hi + kPio2Lo; kPio2Hi has 33 significant bits (fdlibm's pio2_1).
inline constexpr double kPio2Hi = 1.57079632673412561417e+00;
inline constexpr double kPio2Lo = 6.07710050650619224932e-11;

NAVION_INLINE double ksqrt(double x) { return __builtin_sqrt(x); }

// Any NaN as the default NaN (0xFFF8000000000000, what an invalid binary64 operation returns):
// which operand's NaN a sum or product of two NaNs returns follows the operand order, and a
// native compiler may commute the operands of an unrolled chain; past this point both builds
// carry the same bits.
template <class T>
NAVION_INLINE T kcanon(T x) {
  // NOLINTNEXTLINE(misc-redundant-expression): x == x is false for NaN only
  return x == x ? x : T(__builtin_bit_cast(double, 0xFFF8000000000000ull));
}

template <class T>
NAVION_INLINE T kabs(T x) {
  return x < T(0.0) ? -x : x;
}

// sin and cos of r, |r| <= pi/4 (Taylor, Horner in r^2).
template <class T>
NAVION_INLINE T sin_poly(T r) {
  const T z = r * r;
  T p = T(1.0 / 355687428096000.0);  // 1/17!
  p = p * z - T(1.0 / 1307674368000.0);
  p = p * z + T(1.0 / 6227020800.0);
  p = p * z - T(1.0 / 39916800.0);
  p = p * z + T(1.0 / 362880.0);
  p = p * z - T(1.0 / 5040.0);
  p = p * z + T(1.0 / 120.0);
  p = p * z - T(1.0 / 6.0);
  return r + r * z * p;
}

template <class T>
NAVION_INLINE T cos_poly(T r) {
  const T z = r * r;
  T p = T(-1.0 / 6402373705728000.0);  // -1/18!
  p = p * z + T(1.0 / 20922789888000.0);
  p = p * z - T(1.0 / 87178291200.0);
  p = p * z + T(1.0 / 479001600.0);
  p = p * z - T(1.0 / 3628800.0);
  p = p * z + T(1.0 / 40320.0);
  p = p * z - T(1.0 / 720.0);
  p = p * z + T(1.0 / 24.0);
  // 1 - z/2 + z^2 p, with the large term added last.
  const T hz = T(0.5) * z;
  const T w = T(1.0) - hz;
  return w + (((T(1.0) - w) - hz) + z * z * p);
}

// x = k pi/2 + r, |r| <= pi/4 (about); returns r and the quadrant k mod 4.
template <class T>
NAVION_INLINE T reduce_pio2(T x, int& quadrant) {
  const T fk = x * T(kTwoOverPi);
  // Outside +-2^52 (or NaN) there is no meaningful reduction: k = 0 keeps
  // the conversion defined and lets NaN and infinity propagate.
  const bool in_range = fk < T(4503599627370496.0) && fk > T(-4503599627370496.0);
  const long long k =
      in_range ? static_cast<long long>(fk < T(0.0) ? fk - T(0.5) : fk + T(0.5)) : 0;
  const T kd = T(static_cast<double>(k));
  quadrant = static_cast<int>(k & 3);
  return (x - kd * T(kPio2Hi)) - kd * T(kPio2Lo);
}

template <class T>
T ksin(T x) {
  int q = 0;
  const T r = reduce_pio2(x, q);
  const T sp = sin_poly(r), cp = cos_poly(r);  // one of each in hardware
  const T v = (q & 1) ? cp : sp;
  return (q & 2) ? -v : v;
}

template <class T>
T kcos(T x) {
  int q = 0;
  const T r = reduce_pio2(x, q);
  const T sp = sin_poly(r), cp = cos_poly(r);
  const T v = (q & 1) ? sp : cp;
  return ((q + 1) & 2) ? -v : v;
}

// atan(z) for 0 <= z <= 1.
template <class T>
T atan_unit(T z) {
  T base = T(0.0);
  if (z > T(0.41421356237309504880)) {  // tan(pi/8)
    z = (z - T(1.0)) / (z + T(1.0));
    base = T(kPiOver4);
  }
  // atan(z) = 2 atan(z / (1 + sqrt(1 + z^2))), |result| <= tan(pi/16).
  const T h = z / (T(1.0) + ksqrt(T(1.0) + z * z));
  const T s = h * h;
  T p = T(1.0 / 25.0);
atan_series:
  NAVION_UNROLL_FULL  // a chain of 12 multiply-adds, no loop overhead
      for (int k = 11; k >= 0; --k) {
    const T c = T((k & 1) ? -1.0 / (2 * k + 1) : 1.0 / (2 * k + 1));
    p = p * s + c;
  }
  return base + T(2.0) * (h * p);
}

template <class T>
T katan2(T y, T x) {
  const T ax = kabs(x), ay = kabs(y);
  T a = T(0.0);
  if (ay > ax) {
    a = T(kPiOver2) - atan_unit(ax / ay);
  } else if (ax > T(0.0)) {
    a = atan_unit(ay / ax);
  }
  if (x < T(0.0)) a = T(kPi) - a;
  if (y < T(0.0)) a = -a;
  return a;
}

}  // namespace navion::kernels::kmath

NAVION_KERNEL_END
