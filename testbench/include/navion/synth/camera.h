// Pinhole camera with radial-tangential distortion (the EuRoC/OpenCV model) and the
// per-pixel ray table the renderer uses.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "navion/dataset/types.h"

namespace navion::synth {

struct PinholeRadTan {
  double fu = 0, fv = 0, cu = 0, cv = 0;  // intrinsics [px]
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0;  // distortion
  int width = 0, height = 0;

  static PinholeRadTan from(const CameraCalibration& c);

  // Normalized undistorted (x, y) -> normalized distorted coordinates.
  Eigen::Vector2d distort(const Eigen::Vector2d& xy) const;
  Eigen::Matrix2d distort_jacobian(const Eigen::Vector2d& xy) const;
  // Camera-frame point -> pixel (OpenCV convention: integer coordinates are pixel centres).
  Eigen::Vector2d project(const Eigen::Vector3d& p_c) const;
  // Pixel -> normalized undistorted (x, y) by Newton iteration; nullopt if it does not converge.
  std::optional<Eigen::Vector2d> undistort(const Eigen::Vector2d& uv) const;
};

// Precomputed per pixel (row-major): undistorted ray (x, y, 1) in the camera frame,
// d(u,v)/d(x,y), the pixel's angular size and the vignetting factor.
struct RayTable {
  static constexpr int kTile = 16;

  int width = 0, height = 0;
  std::vector<float> x, y;                // ray = (x, y, 1)
  std::vector<float> j00, j01, j10, j11;  // d(u,v)/d(x,y)
  std::vector<float> footprint;  // |ray|^1.5 * pixel angle: footprint = Z * this / sqrt(|d . n|)
  std::vector<float> vignette;   // multiplicative, 1 at the centre
  // Per 16x16 tile: unit axis of the cone holding every ray of the tile and its half-angle.
  int tiles_x = 0, tiles_y = 0;
  std::vector<Eigen::Vector3f> tile_axis;
  std::vector<float> tile_half_angle;

  static RayTable build(const PinholeRadTan& cam, double vignetting);
};

}  // namespace navion::synth
