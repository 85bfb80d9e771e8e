#include "navion/golden/be/stereo_factor.h"

#include "navion/golden/be/mono_factor.h"

namespace navion::golden::be {

std::optional<Vec3> stereo_point(const VisionCamera& cam, const KeyframeState& x,
                                 const VisionMeasurement& m) {
  if (!m.has_right) return std::nullopt;
  const double d = (m.z(0) - cam.cx) - (m.z(2) - cam.cx_right);
  if (!(d > 0)) return std::nullopt;
  const double Z = cam.f * cam.baseline / d;
  const Vec3 p_c((m.z(0) - cam.cx) * Z / cam.f, (m.z(1) - cam.cy) * Z / cam.f, Z);
  const Vec3 p_b = cam.R_c_b.transpose() * (p_c - cam.t_c_b);
  return x.R_w_b * p_b + x.p_w_b;
}

LandmarkLinearization StereoFactor::linearize(const std::vector<const KeyframeState*>& states,
                                              const std::vector<VisionMeasurement>& obs) const {
  std::optional<Vec3> p;
  for (std::size_t k = obs.size(); k-- > 0 && !p;)
    p = stereo_point(core_.camera(), *states[k], obs[k]);
  if (!p && obs.size() >= 2) {
    std::vector<Ray> rays;
    for (std::size_t k = 0; k < obs.size(); ++k)
      rays.push_back(observation_ray(core_.camera(), *states[k], obs[k]));
    double parallax = 0;
    p = triangulate_midpoint(rays, &parallax);
    if (p && parallax < core_.params().min_parallax_deg) p.reset();
  }
  if (!p) {
    LandmarkLinearization out;
    for (const auto& m : obs) out.slots.push_back(m.slot);
    out.status = obs.size() < 2 ? LandmarkStatus::kTooFewObservations : LandmarkStatus::kDegenerate;
    return out;
  }
  return core_.linearize(states, obs, *p);
}

}  // namespace navion::golden::be
