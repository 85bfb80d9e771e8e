#include "navion/golden/vio/keyframe_diagnostics.h"

#include <unordered_map>

namespace navion::golden::vio {

double parallax_px(std::span<const vfe::Observation> previous,
                   std::span<const vfe::Observation> current, const Eigen::Matrix3d& R_ckf_c,
                   double f, int& continued) {
  std::unordered_map<std::uint64_t, const vfe::Observation*> by_id;
  by_id.reserve(previous.size());
  for (const vfe::Observation& o : previous) by_id.emplace(o.id, &o);
  // A point at bearing b_kf in the previous keyframe's camera is seen, without
  // translation, at R_c_ckf b_kf = R_ckf_c^T b_kf in the current one.
  const Eigen::Matrix3d R_c_ckf = R_ckf_c.transpose();
  double sum = 0;
  continued = 0;
  for (const vfe::Observation& o : current) {
    const auto it = by_id.find(o.id);
    if (it == by_id.end()) continue;
    const Eigen::Vector3d b = R_c_ckf * it->second->xn.homogeneous();
    if (!(b.z() > 0)) continue;
    sum += f * (o.xn - b.hnormalized()).norm();
    ++continued;
  }
  return continued > 0 ? sum / continued : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace navion::golden::vio
