// Mono structureless vision factor: the landmark is seen in the left camera
// only, as an undistorted normalized image point (x, y) scaled to pixels by
// the camera's focal length (u = f x, v = f y). Without depth, the landmark
// is triangulated from the bearings (midpoint least squares), and it is
// degenerate (skipped) until their largest angle reaches min_parallax_deg.
#pragma once

#include <optional>
#include <vector>

#include "navion/golden/be/smart_factor.h"

namespace navion::golden::be {

// Camera centre and unit bearing in the world of an observation.
struct Ray {
  Vec3 origin, direction;
};
Ray observation_ray(const VisionCamera& cam, const KeyframeState& x, const VisionMeasurement& m);

// Point closest to all rays (least squares), and the largest angle between
// two of them in degrees. nullopt when the rays are (nearly) parallel.
std::optional<Vec3> triangulate_midpoint(const std::vector<Ray>& rays,
                                         double* parallax_deg = nullptr);

class MonoFactor {
 public:
  // `camera` has baseline 0, cx = cy = 0 and f the left camera's focal length.
  MonoFactor(const VisionCamera& camera, const BeParams& params) : core_(camera, params) {}

  // The measurement of an undistorted normalized point.
  VisionMeasurement measurement(int slot, const Vec2& xn) const;

  LandmarkLinearization linearize(const std::vector<const KeyframeState*>& states,
                                  const std::vector<VisionMeasurement>& obs) const;

  const SmartVisionFactor& core() const { return core_; }

 private:
  SmartVisionFactor core_;
};

}  // namespace navion::golden::be
