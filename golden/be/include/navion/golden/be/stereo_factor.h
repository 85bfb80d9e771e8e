// Stereo structureless vision factor on the rectified pair: each observation
// is (u_l, v, u_r) in rectified pixels (u_r missing where stereo matching
// failed). The landmark starts from the disparity of its newest stereo
// observation (or from the bearings when none has one), then is refined and
// eliminated by SmartVisionFactor.
#pragma once

#include <optional>
#include <vector>

#include "navion/golden/be/smart_factor.h"

namespace navion::golden::be {

// Point in the world from one rectified stereo observation; nullopt for a
// non-positive disparity.
std::optional<Vec3> stereo_point(const VisionCamera& cam, const KeyframeState& x,
                                 const VisionMeasurement& m);

class StereoFactor {
 public:
  // `camera` is the rectified left camera with the baseline of the pair.
  StereoFactor(const VisionCamera& camera, const BeParams& params) : core_(camera, params) {}

  LandmarkLinearization linearize(const std::vector<const KeyframeState*>& states,
                                  const std::vector<VisionMeasurement>& obs) const;

  const SmartVisionFactor& core() const { return core_; }

 private:
  SmartVisionFactor core_;
};

}  // namespace navion::golden::be
