// Point geometry of the front end in binary64, in golden's operation order
// (bit-identical to the host's Eigen code on x86-64 SSE2, no contraction):
// pixel -> undistorted normalized coordinates (PinholeRadtan::
// pixel_to_normalized, Gauss-Newton with Eigen's 2x2 PartialPivLU solve),
// the unit bearing, the forward model (distort, normalized_to_pixel), the
// gyro prediction of a feature (vfe::predict_from_rotation), the rectified
// pixel (vfe::rectify_point, StereoRectifier::rectify_left) and the point of
// a stereo disparity (StereoMatcher::point_from_disparity).
//
// Eigen's evaluation order, measured against golden bit by bit
// (chip_geometry_csim_test) and followed here:
// - Matrix3d * Vector3d: rows 0 and 1 are one SSE2 packet, summed in index
//   order (a0 b0 + a1 b1) + a2 b2; row 2 is a scalar coefficient reduced by
//   halving, a0 b0 + (a1 b1 + a2 b2) (dot3_row2). The same for the
//   coefficients of Matrix3d * Matrix3d.
// - Matrix3d^T * Vector3d: every row in index order.
// - Matrix3d * v.homogeneous(): Eigen rewrites it as M.leftCols<2>() * v +
//   M.col(2), (m0 v0 + m1 v1) + m2 in every row.
// - squaredNorm() of a Vector2d / of a homogeneous Vector3d and
//   normalized(): (x0^2 + x1^2) (+ 1), then each coefficient / sqrt.
// Matrices are row-major arrays of 9 doubles.
#pragma once

#include <cmath>

#include "navion/hls_pragmas.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::chip {

// Gauss-Newton steps of the undistortion at most (UR_UNDISTORT_ITERATIONS'
// range, chip_registers.def) and golden's default for bearing() and
// predict_from_rotation (PinholeRadtan::pixel_to_normalized).
inline constexpr int kGeomMaxIterations = 31;
inline constexpr int kGeomDefaultIterations = 20;
// Convergence of the undistortion: |step|^2 < tolerance^2, tolerance 1e-12
// (golden's default, squared in binary64 as golden does).
inline constexpr double kGeomTolerance = 1e-12;
// Features rotated to z <= this are kept at their old position.
inline constexpr double kGeomMinPredictZ = 1e-6;

// StereoStatus of golden/vfe/stereo_match.h, by value.
enum geom_stereo_status : int {
  kStereoValid = 0,
  kStereoOutOfImage = 1,
  kStereoLowTexture = 2,
  kStereoNoMatch = 3,
  kStereoTooFar = 4,
  kStereoTooNear = 5,
  kStereoNoRightImage = 6,
};

// Pinhole camera with radial-tangential distortion (PinholeRadtan).
struct geom_camera {
  double fu, fv, cu, cv;  // focal lengths and principal point, px
  double k1, k2, p1, p2;  // radial k1 k2, tangential p1 p2
};

// The rectified left camera (vfe::StereoRectification).
struct geom_rectification {
  double K_left[9];   // rectified left camera matrix, row-major
  double R_rl_c0[9];  // rotation left camera -> rectified left, row-major
  double baseline;    // m
};

// What StereoMatcher::point_from_disparity returns (mean_ssd stays 0 there).
struct geom_stereo_point {
  int status;            // geom_stereo_status
  double left_rect[2];   // rectified left pixel
  double right_rect[2];  // rectified right pixel (valid, too far, too near)
  double disparity;      // px
  double depth;          // m, along the rectified optical axis (valid only)
  double p_c0[3];        // point in the left camera frame, m (valid only)
};

// Row 2 of a 3x3 product (see the header comment): a0 b0 + (a1 b1 + a2 b2).
NAVION_INLINE double dot3_row2(double a0, double a1, double a2, double b0, double b1, double b2) {
  return a0 * b0 + (a1 * b1 + a2 * b2);
}

// PinholeRadtan::distort: normalized undistorted -> normalized distorted.
NAVION_INLINE void distort(const geom_camera& c, double x, double y, double& xd, double& yd) {
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (c.k1 + r2 * c.k2);
  xd = x * radial + 2.0 * c.p1 * x * y + c.p2 * (r2 + 2.0 * x * x);
  yd = y * radial + c.p1 * (r2 + 2.0 * y * y) + 2.0 * c.p2 * x * y;
}

// PinholeRadtan::distort_jacobian, j = {d00, d01, d10, d11}.
NAVION_INLINE void distort_jacobian(const geom_camera& c, double x, double y, double j[4]) {
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (c.k1 + r2 * c.k2);
  const double dradial_dr2 = c.k1 + 2.0 * c.k2 * r2;
  j[0] = radial + x * dradial_dr2 * 2.0 * x + 2.0 * c.p1 * y + c.p2 * 6.0 * x;
  j[1] = x * dradial_dr2 * 2.0 * y + 2.0 * c.p1 * x + c.p2 * 2.0 * y;
  j[2] = y * dradial_dr2 * 2.0 * x + c.p1 * 2.0 * x + 2.0 * c.p2 * y;
  j[3] = radial + y * dradial_dr2 * 2.0 * y + c.p1 * 6.0 * y + 2.0 * c.p2 * x;
}

// Eigen's PartialPivLU<Matrix2d>(j).solve(r): the pivot is row 1 only when
// |j10| > |j00| (ties and NaNs keep row 0); the multiplier l = j10 / j00 is
// divided out only for a non-zero pivot; u11 = j11 - l j01. The solve:
// permute, unit-lower forward, upper backward (unrolled, no zero test).
NAVION_INLINE void lu_solve2(const double j[4], double r0, double r1, double& s0, double& s1) {
  const bool swap = std::fabs(j[2]) > std::fabs(j[0]);
  const double u00 = swap ? j[2] : j[0];
  const double u01 = swap ? j[3] : j[1];
  const double a10 = swap ? j[0] : j[2];
  const double a11 = swap ? j[1] : j[3];
  const double biggest = std::fabs(u00);
  const double l10 = biggest != 0.0 ? a10 / u00 : a10;
  const double u11 = a11 - l10 * u01;
  const double b0 = swap ? r1 : r0;
  const double c1 = (swap ? r0 : r1) - l10 * b0;
  s1 = c1 / u11;
  s0 = (b0 - u01 * s1) / u00;
}

// PinholeRadtan::pixel_to_normalized(px, iterations, 1e-12): at most
// min(iterations, kGeomMaxIterations) Gauss-Newton steps on distort().
NAVION_INLINE void pixel_to_normalized(const geom_camera& c, double px, double py, int iterations,
                                       double& xn, double& yn) {
  constexpr double tol2 = kGeomTolerance * kGeomTolerance;
  const double xd = (px - c.cu) / c.fu, yd = (py - c.cv) / c.fv;
  double x = xd, y = yd;
undistort_steps:
  for (int i = 0; i < kGeomMaxIterations; ++i) {
    if (i >= iterations) break;
    double dx, dy, j[4], s0, s1;
    distort(c, x, y, dx, dy);
    distort_jacobian(c, x, y, j);
    lu_solve2(j, dx - xd, dy - yd, s0, s1);
    x = x - s0;
    y = y - s1;
    if (s0 * s0 + s1 * s1 < tol2) break;
  }
  xn = x;
  yn = y;
}

// The unit bearing of normalized (x, y): (x, y, 1).normalized().
NAVION_INLINE void bearing_of_normalized(double x, double y, double b[3]) {
  const double n2 = x * x + y * y + 1.0;
  if (n2 > 0.0) {
    const double n = std::sqrt(n2);
    b[0] = x / n;
    b[1] = y / n;
    b[2] = 1.0 / n;
  } else {
    b[0] = x;
    b[1] = y;
    b[2] = 1.0;
  }
}

// PinholeRadtan::bearing: pixel_to_normalized(px).homogeneous().normalized().
NAVION_INLINE void bearing(const geom_camera& c, double px, double py, double b[3]) {
  double x, y;
  pixel_to_normalized(c, px, py, kGeomDefaultIterations, x, y);
  bearing_of_normalized(x, y, b);
}

// PinholeRadtan::normalized_to_pixel: distortion, then K.
NAVION_INLINE void normalized_to_pixel(const geom_camera& c, double x, double y, double& u,
                                       double& v) {
  double xd, yd;
  distort(c, x, y, xd, yd);
  u = c.fu * xd + c.cu;
  v = c.fv * yd + c.cv;
}

// vfe::predict_from_rotation for one feature at pixel (px, py) (the float
// position widened) whose normalized coordinates are (x, y): its ray
// (x, y, 1) turned by R_curr_prev and projected. Returns 0 when the turned
// ray has z <= 1e-6 (golden keeps the old position: u, v = px, py), 1
// otherwise. Golden rounds (u, v) to float.
NAVION_INLINE int predict_from_normalized(const geom_camera& c, const double R[9], double px,
                                          double py, double x, double y, double& u, double& v) {
  const double z = 1.0;
  const double g0 = R[0] * x + R[1] * y + R[2] * z;
  const double g1 = R[3] * x + R[4] * y + R[5] * z;
  const double g2 = dot3_row2(R[6], R[7], R[8], x, y, z);
  if (g2 <= kGeomMinPredictZ) {
    u = px;
    v = py;
    return 0;
  }
  normalized_to_pixel(c, g0 / g2, g1 / g2, u, v);
  return 1;
}

// vfe::predict_from_rotation for one feature (golden's 20 undistortion steps).
NAVION_INLINE int predict_from_rotation(const geom_camera& c, const double R[9], double px,
                                        double py, double& u, double& v) {
  double x, y;
  pixel_to_normalized(c, px, py, kGeomDefaultIterations, x, y);
  return predict_from_normalized(c, R, px, py, x, y, u, v);
}

// M = K_rect * R_rect_cam as Eigen evaluates it inside rectify_point.
NAVION_INLINE void rect_matrix(const double K[9], const double R[9], double M[9]) {
rect_matrix_cols:
  NAVION_UNROLL_FULL
  for (int j = 0; j < 3; ++j) {
    M[j] = K[0] * R[j] + K[1] * R[3 + j] + K[2] * R[6 + j];
    M[3 + j] = K[3] * R[j] + K[4] * R[3 + j] + K[5] * R[6 + j];
    M[6 + j] = dot3_row2(K[6], K[7], K[8], R[j], R[3 + j], R[6 + j]);
  }
}

// The rectified pixel of normalized (x, y): M (x, y, 1), projected.
NAVION_INLINE void rectify_normalized(const double M[9], double x, double y, double& u, double& v) {
  const double h0 = M[0] * x + M[1] * y + M[2];
  const double h1 = M[3] * x + M[4] * y + M[5];
  const double h2 = M[6] * x + M[7] * y + M[8];
  u = h0 / h2;
  v = h1 / h2;
}

// vfe::rectify_point with M = rect_matrix(K_rect, R_rect_cam): raw pixel ->
// rectified pixel (StereoRectifier::rectify_left with the left camera,
// K_left, R_rl_c0 and UrParams::undistort_iterations).
NAVION_INLINE void rectify_point(const geom_camera& c, const double M[9], double px, double py,
                                 int iterations, double& u, double& v) {
  double x, y;
  pixel_to_normalized(c, px, py, iterations, x, y);
  rectify_normalized(M, x, y, u, v);
}

// StereoMatcher::point_from_disparity: the match of the left feature at
// rectified (lx, ly) with `disparity` and `row_shift` as the SM kernel
// decided with `status`.
NAVION_INLINE void point_from_disparity(const geom_rectification& r, double lx, double ly,
                                        double disparity, int row_shift, int status,
                                        geom_stereo_point& out) {
  out.status = status;
  out.left_rect[0] = lx;
  out.left_rect[1] = ly;
  out.right_rect[0] = 0.0;
  out.right_rect[1] = 0.0;
  out.disparity = 0.0;
  out.depth = 0.0;
  out.p_c0[0] = 0.0;
  out.p_c0[1] = 0.0;
  out.p_c0[2] = 0.0;
  if (status != kStereoValid && status != kStereoTooFar && status != kStereoTooNear) return;
  out.disparity = disparity;
  out.right_rect[0] = lx - disparity;
  out.right_rect[1] = ly + static_cast<double>(row_shift);
  if (status != kStereoValid || disparity <= 0.0) return;
  const double f = r.K_left[0];
  const double depth = f * r.baseline / disparity;
  out.depth = depth;
  const double q0 = (lx - r.K_left[2]) * depth / f;
  const double q1 = (ly - r.K_left[5]) * depth / f;
  const double* R = r.R_rl_c0;
  out.p_c0[0] = R[0] * q0 + R[3] * q1 + R[6] * depth;
  out.p_c0[1] = R[1] * q0 + R[4] * q1 + R[7] * depth;
  out.p_c0[2] = R[2] * q0 + R[5] * q1 + R[8] * depth;
}

// The ports of the geometry top (navion_chip_geometry_top, chip_tops.h).
inline constexpr int kGeomMaxPoints = 200;  // points per call at most

enum geom_op : int {
  kGeomNormalize = 0,  // pixel -> (xn, yn), prm->iterations steps
  kGeomBearing = 1,    // pixel -> unit bearing (golden's 20 steps)
  kGeomPredict = 2,    // pixel -> gyro-predicted pixel (20 steps), flag 1 / 0 kept
  kGeomRectify = 3,    // raw left pixel -> rectified left pixel, prm->iterations steps
  kGeomStereo = 4,     // rectified left pixel + disparity -> geom_stereo_point
};

struct geom_params {
  geom_camera cam;          // the camera of the pixels (left for rectify)
  geom_rectification rect;  // rectify and stereo
  double R_curr_prev[9];    // predict: rotation previous -> current frame, row-major
  int iterations;           // normalize and rectify: Gauss-Newton steps, 1 .. 31
};

struct geom_point {
  double x, y;       // pixel (raw; stereo: rectified left)
  double disparity;  // stereo, px
  int row_shift;     // stereo: row of the match minus the left row
  int status;        // stereo: geom_stereo_status the matcher decided
};

}  // namespace navion::kernels::chip

NAVION_KERNEL_END
