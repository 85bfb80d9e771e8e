// Pinhole camera with radial-tangential (plumb bob, k1 k2 p1 p2) distortion,
// as in the EuRoC calibration files (cam0/sensor.yaml).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>

#include "navion/common/calibration.h"

namespace navion::golden {

struct PinholeRadtan {
  int width = 752;                        // image width, pixels
  int height = 480;                       // image height, pixels
  double fu = 0, fv = 0, cu = 0, cv = 0;  // focal lengths and principal point, pixels
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0;  // radial k1 k2, tangential p1 p2
  Eigen::Isometry3d T_b_c =
      Eigen::Isometry3d::Identity();  // camera (sensor) in body frame, EuRoC T_BS

  Eigen::Matrix3d K() const;
  bool has_distortion() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0; }

  // Normalized undistorted image coordinates -> normalized distorted.
  Eigen::Vector2d distort(const Eigen::Vector2d& xn) const;
  // Jacobian of distort() at xn.
  Eigen::Matrix2d distort_jacobian(const Eigen::Vector2d& xn) const;

  // Normalized undistorted coordinates -> pixel (distortion applied).
  Eigen::Vector2d normalized_to_pixel(const Eigen::Vector2d& xn) const;
  // Point in the camera frame (z > 0) -> pixel.
  Eigen::Vector2d project(const Eigen::Vector3d& p_c) const;

  // Pixel -> normalized undistorted coordinates, by Gauss-Newton on distort()
  // (converges to 1e-12 in a few steps over the EuRoC field of view).
  Eigen::Vector2d pixel_to_normalized(const Eigen::Vector2d& px, int max_iterations = 20,
                                      double tolerance = 1e-12) const;
  // Pixel -> unit bearing vector in the camera frame.
  Eigen::Vector3d bearing(const Eigen::Vector2d& px) const;

  bool operator==(const PinholeRadtan& o) const;
};

// Loads an EuRoC-format camera sensor.yaml (intrinsics, distortion_coefficients,
// resolution, T_BS). A missing or malformed field is a ParamError naming the
// file and the field.
PinholeRadtan load_euroc_camera(const std::string& path);

// The camera model of one calibrated camera; T_b_c is its T_B_S as is (the
// rig's body frame).
PinholeRadtan pinhole_radtan(const CameraCalibration& cam);

}  // namespace navion::golden
