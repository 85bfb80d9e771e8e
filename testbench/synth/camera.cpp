#include "navion/synth/camera.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace navion::synth {

PinholeRadTan PinholeRadTan::from(const CameraCalibration& c) {
  PinholeRadTan p;
  p.fu = c.intrinsics[0];
  p.fv = c.intrinsics[1];
  p.cu = c.intrinsics[2];
  p.cv = c.intrinsics[3];
  p.k1 = c.distortion[0];
  p.k2 = c.distortion[1];
  p.p1 = c.distortion[2];
  p.p2 = c.distortion[3];
  p.width = c.width;
  p.height = c.height;
  return p;
}

Eigen::Vector2d PinholeRadTan::distort(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double rad = 1.0 + k1 * r2 + k2 * r2 * r2;
  return {x * rad + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * rad + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Matrix2d PinholeRadTan::distort_jacobian(const Eigen::Vector2d& xy) const {
  const double x = xy.x(), y = xy.y();
  const double r2 = x * x + y * y;
  const double rad = 1.0 + k1 * r2 + k2 * r2 * r2;
  const double drad = 2.0 * (k1 + 2.0 * k2 * r2);  // d rad / d(x or y) = drad * (x or y)
  Eigen::Matrix2d J;
  J(0, 0) = rad + x * drad * x + 2.0 * p1 * y + 6.0 * p2 * x;
  J(0, 1) = x * drad * y + 2.0 * p1 * x + 2.0 * p2 * y;
  J(1, 0) = y * drad * x + 2.0 * p1 * x + 2.0 * p2 * y;
  J(1, 1) = rad + y * drad * y + 6.0 * p1 * y + 2.0 * p2 * x;
  return J;
}

Eigen::Vector2d PinholeRadTan::project(const Eigen::Vector3d& p_c) const {
  const Eigen::Vector2d d = distort(p_c.head<2>() / p_c.z());
  return {fu * d.x() + cu, fv * d.y() + cv};
}

std::optional<Eigen::Vector2d> PinholeRadTan::undistort(const Eigen::Vector2d& uv) const {
  const Eigen::Vector2d target((uv.x() - cu) / fu, (uv.y() - cv) / fv);
  Eigen::Vector2d xy = target;
  for (int it = 0; it < 60; ++it) {
    const Eigen::Vector2d err = distort(xy) - target;
    if (err.norm() < 1e-14) return xy;
    xy -= distort_jacobian(xy).inverse() * err;
    if (!xy.allFinite()) return std::nullopt;
  }
  if ((distort(xy) - target).norm() < 1e-10) return xy;
  return std::nullopt;
}

RayTable RayTable::build(const PinholeRadTan& cam, double vignetting) {
  RayTable t;
  t.width = cam.width;
  t.height = cam.height;
  const std::size_t n = static_cast<std::size_t>(cam.width) * static_cast<std::size_t>(cam.height);
  for (auto* v : {&t.x, &t.y, &t.j00, &t.j01, &t.j10, &t.j11, &t.footprint, &t.vignette})
    v->resize(n);
  const double half_diag2 =
      0.25 * (double(cam.width) * cam.width + double(cam.height) * cam.height);
  std::vector<Eigen::Vector3d> unit(n);
  std::vector<double> angle(n);
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * cam.width + u;
      std::optional<Eigen::Vector2d> xy = cam.undistort({double(u), double(v)});
      if (!xy)
        throw std::runtime_error("camera model does not invert at pixel " + std::to_string(u) +
                                 "," + std::to_string(v));
      const Eigen::Matrix2d Jd =
          Eigen::DiagonalMatrix<double, 2>(cam.fu, cam.fv) * cam.distort_jacobian(*xy);
      t.x[i] = static_cast<float>(xy->x());
      t.y[i] = static_cast<float>(xy->y());
      t.j00[i] = static_cast<float>(Jd(0, 0));
      t.j01[i] = static_cast<float>(Jd(0, 1));
      t.j10[i] = static_cast<float>(Jd(1, 0));
      t.j11[i] = static_cast<float>(Jd(1, 1));
      // Solid angle of the pixel: |d unit / du x d unit / dv|.
      const Eigen::Vector3d r(xy->x(), xy->y(), 1.0);
      const double rn = r.norm();
      const Eigen::Vector3d ru = r / rn;
      Eigen::Matrix<double, 3, 2> dr_dxy;
      dr_dxy << 1, 0, 0, 1, 0, 0;
      const Eigen::Matrix<double, 3, 2> dunit_duv =
          ((Eigen::Matrix3d::Identity() - ru * ru.transpose()) / rn) * dr_dxy * Jd.inverse();
      const double solid = dunit_duv.col(0).cross(dunit_duv.col(1)).norm();
      angle[i] = std::sqrt(solid);
      unit[i] = ru;
      t.footprint[i] = static_cast<float>(std::pow(rn, 1.5) * angle[i]);
      const double du = u - cam.cu, dv = v - cam.cv;
      t.vignette[i] = static_cast<float>(1.0 - vignetting * (du * du + dv * dv) / half_diag2);
    }
  }
  t.tiles_x = (cam.width + kTile - 1) / kTile;
  t.tiles_y = (cam.height + kTile - 1) / kTile;
  for (int ty = 0; ty < t.tiles_y; ++ty) {
    for (int tx = 0; tx < t.tiles_x; ++tx) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      const int u1 = std::min(cam.width, (tx + 1) * kTile),
                v1 = std::min(cam.height, (ty + 1) * kTile);
      for (int v = ty * kTile; v < v1; ++v)
        for (int u = tx * kTile; u < u1; ++u)
          sum += unit[static_cast<std::size_t>(v) * cam.width + u];
      const Eigen::Vector3d axis = sum.normalized();
      double half = 0;
      for (int v = ty * kTile; v < v1; ++v) {
        for (int u = tx * kTile; u < u1; ++u) {
          const std::size_t i = static_cast<std::size_t>(v) * cam.width + u;
          half = std::max(half, std::acos(std::clamp(axis.dot(unit[i]), -1.0, 1.0)) + angle[i]);
        }
      }
      t.tile_axis.push_back(axis.cast<float>());
      t.tile_half_angle.push_back(static_cast<float>(half));
    }
  }
  return t;
}

}  // namespace navion::synth
