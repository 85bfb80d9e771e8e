// A textured plane z = plane_z (world frame) seen through a calibrated
// camera at any pose: frames whose geometry is known exactly, for the
// keyframe and feature-track tests.
#pragma once

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <vector>

#include "navion/golden/common/camera.h"

namespace navion::golden::vfe::testing {

class PlaneWorld {
 public:
  PlaneWorld(const PinholeRadtan& cam, cv::Mat1f texture, double texels_per_m, double plane_z)
      : cam_(cam), tex_(std::move(texture)), scale_(texels_per_m), z_(plane_z) {
    rays_.reserve(static_cast<std::size_t>(cam.width) * cam.height);
    for (int v = 0; v < cam.height; ++v)
      for (int u = 0; u < cam.width; ++u)
        rays_.push_back(cam.pixel_to_normalized({u, v}).homogeneous());
  }

  // World point on the plane seen at `px` from pose T_w_c.
  Eigen::Vector3d intersect(const Eigen::Isometry3d& T_w_c, const Eigen::Vector3d& ray_c) const {
    const Eigen::Vector3d d = T_w_c.rotation() * ray_c, o = T_w_c.translation();
    return o + d * ((z_ - o.z()) / d.z());
  }
  Eigen::Vector3d intersect(const Eigen::Isometry3d& T_w_c, const Eigen::Vector2d& px) const {
    return intersect(T_w_c, Eigen::Vector3d(cam_.pixel_to_normalized(px).homogeneous()));
  }

  cv::Mat render(const Eigen::Isometry3d& T_w_c) const {
    cv::Mat1f mx(cam_.height, cam_.width), my(cam_.height, cam_.width);
    const double cx = tex_.cols / 2.0, cy = tex_.rows / 2.0;
    for (int v = 0, i = 0; v < cam_.height; ++v)
      for (int u = 0; u < cam_.width; ++u, ++i) {
        const Eigen::Vector3d p = intersect(T_w_c, rays_[static_cast<std::size_t>(i)]);
        mx(v, u) = static_cast<float>(cx + scale_ * p.x());
        my(v, u) = static_cast<float>(cy + scale_ * p.y());
      }
    cv::Mat1f img;
    cv::remap(tex_, img, mx, my, cv::INTER_CUBIC, cv::BORDER_REFLECT);
    cv::Mat out;
    img.convertTo(out, CV_8U);
    return out;
  }

  const PinholeRadtan& camera() const { return cam_; }

 private:
  PinholeRadtan cam_;
  cv::Mat1f tex_;
  double scale_, z_;
  std::vector<Eigen::Vector3d> rays_;
};

}  // namespace navion::golden::vfe::testing
