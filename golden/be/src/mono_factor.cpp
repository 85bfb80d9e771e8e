#include "navion/golden/be/mono_factor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>

namespace navion::golden::be {

Ray observation_ray(const VisionCamera& cam, const KeyframeState& x, const VisionMeasurement& m) {
  const Mat3 R_w_c = x.R_w_b * cam.R_c_b.transpose();
  const Vec3 origin = x.p_w_b - R_w_c * cam.t_c_b;
  const Vec3 d_c((m.z(0) - cam.cx) / cam.f, (m.z(1) - cam.cy) / cam.f, 1.0);
  return {origin, (R_w_c * d_c).normalized()};
}

std::optional<Vec3> triangulate_midpoint(const std::vector<Ray>& rays, double* parallax_deg) {
  Mat3 A = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  double min_cos = 1.0;
  for (std::size_t k = 0; k < rays.size(); ++k) {
    const Mat3 P = Mat3::Identity() - rays[k].direction * rays[k].direction.transpose();
    A += P;
    b += P * rays[k].origin;
    for (std::size_t l = 0; l < k; ++l)
      min_cos = std::min(min_cos, rays[k].direction.dot(rays[l].direction));
  }
  const double parallax = std::acos(std::clamp(min_cos, -1.0, 1.0)) * 180.0 / std::numbers::pi;
  if (parallax_deg) *parallax_deg = parallax;
  if (rays.size() < 2 || parallax < 1e-3) return std::nullopt;
  const Eigen::LDLT<Mat3> ldlt(A);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return std::nullopt;
  const Vec3 p = ldlt.solve(b);
  if (!p.allFinite()) return std::nullopt;
  return p;
}

VisionMeasurement MonoFactor::measurement(int slot, const Vec2& xn) const {
  const VisionCamera& c = core_.camera();
  VisionMeasurement m;
  m.slot = slot;
  m.z = Vec3(c.f * xn.x() + c.cx, c.f * xn.y() + c.cy, 0.0);
  m.has_right = false;
  return m;
}

LandmarkLinearization MonoFactor::linearize(const std::vector<const KeyframeState*>& states,
                                            const std::vector<VisionMeasurement>& obs) const {
  LandmarkLinearization out;
  for (const auto& m : obs) out.slots.push_back(m.slot);
  if (obs.size() < 2) return out;
  std::vector<Ray> rays;
  for (std::size_t k = 0; k < obs.size(); ++k)
    rays.push_back(observation_ray(core_.camera(), *states[k], obs[k]));
  double parallax = 0;
  const auto p = triangulate_midpoint(rays, &parallax);
  if (!p || parallax < core_.params().min_parallax_deg) {
    out.status = LandmarkStatus::kDegenerate;
    return out;
  }
  return core_.linearize(states, obs, *p);
}

}  // namespace navion::golden::be
