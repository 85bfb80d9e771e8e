// Ray-casting renderer of a Scene through one distorted camera: trilinear mipmapped
// texture lookups, 4x supersampling at silhouettes, motion blur along each pixel's
// image-space velocity, vignetting, fixed-pattern, shot and read noise.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "navion/synth/camera.h"
#include "navion/synth/fixed_pattern.h"
#include "navion/synth/scene.h"

namespace navion::synth {

struct RenderSettings {
  double gain = 1.0;         // global illumination x exposure gain
  double exposure_s = 0.0;   // 0 = no motion blur
  double noise_sigma = 0.0;  // read noise [grey levels]
  double shot_noise = 0.0;   // variance per grey level
  bool antialias = true;     // supersample silhouette pixels
  std::uint64_t noise_seed = 0;
  // Per-pixel gain and offset of the sensor (nullptr or empty = none): the signal is
  // multiplied by the gain before shot noise, the offset added with the read noise.
  const FixedPattern* fixed_pattern = nullptr;
};

// Velocity of the camera during exposure, in the camera frame.
struct CameraVelocity {
  Eigen::Vector3d omega_c = Eigen::Vector3d::Zero();  // angular [rad/s]
  Eigen::Vector3d v_c = Eigen::Vector3d::Zero();      // linear [m/s]
};

class Renderer {
 public:
  Renderer(const Scene& scene, const PinholeRadTan& camera, double vignetting);

  // Renders an 8-bit grey image seen from camera pose T_w_c (camera in world).
  cv::Mat render(const Eigen::Isometry3d& T_w_c, const CameraVelocity& vel,
                 const RenderSettings& s);

  const PinholeRadTan& camera() const { return camera_; }
  const RayTable& rays() const { return rays_; }
  // Depth Z of each pixel of the last render (camera frame), row-major.
  const std::vector<float>& depth() const { return depth_; }

 private:
  struct Frame;
  struct BoxF;
  void trace_tile(const Frame& f, int tx, int ty, const BoxF* boxes, int nboxes);
  float shade(const Frame& f, const BoxF* boxes, int nboxes, float x, float y, float fp, float& z,
              std::uint8_t& id) const;
  float surface(const Frame& f, const float* d, float t, int object, int face, float fp, float& z,
                std::uint8_t& id) const;
  void motion_blur(const CameraVelocity& vel, double exposure_s);
  void shade_face(const Frame& f, float x, float y, float& z, std::uint8_t& id) const;

  const Scene& scene_;
  PinholeRadTan camera_;
  RayTable rays_;
  std::vector<float> sharp_;
  std::vector<float> depth_;
  std::vector<std::uint8_t> id_;
  std::vector<float> blurred_;
  std::vector<float> flow_u_, flow_v_;
};

}  // namespace navion::synth
