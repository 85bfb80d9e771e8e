#include "navion/golden/vio/stationarity.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace navion::golden::vio {

bool imu_at_rest(const ImuWindowStats& s, const VioParams& p, const RestParams& r, double gravity,
                 const Eigen::Vector3d* gyro_bias) {
  if (s.n < 5) return false;
  if (!(s.gyro_std.maxCoeff() < p.rest_gyro_std && s.accel_std.maxCoeff() < p.rest_accel_std))
    return false;
  if (!(std::abs(s.accel_mean.norm() - gravity) < r.gravity_tolerance)) return false;
  return gyro_bias == nullptr || (s.gyro_mean - *gyro_bias).norm() < r.gyro_rate;
}

double median_flow_px(std::span<const vfe::Observation> previous,
                      std::span<const vfe::Observation> current, double f, int& common) {
  std::unordered_map<std::uint64_t, const vfe::Observation*> by_id;
  by_id.reserve(previous.size());
  for (const vfe::Observation& o : previous) by_id.emplace(o.id, &o);
  std::vector<double> d;
  d.reserve(current.size());
  for (const vfe::Observation& o : current) {
    const auto it = by_id.find(o.id);
    if (it != by_id.end()) d.push_back(f * (o.xn - it->second->xn).norm());
  }
  common = static_cast<int>(d.size());
  if (d.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = d.begin() + static_cast<long>(d.size() / 2);
  std::nth_element(d.begin(), mid, d.end());
  return *mid;
}

StationarityDetector::StationarityDetector(const VioParams& params, const RestParams& rest,
                                           double gravity, double f)
    : params_(params),
      rest_(rest),
      gravity_(gravity),
      f_(f),
      // At most 1e9 s: the cast of a larger window would overflow int64.
      window_ns_(static_cast<std::int64_t>(std::min(1e9, params.rest_window) * 1e9)) {}

RestCheck StationarityDetector::update(std::span<const ImuSample> imu, std::int64_t t_ns,
                                       std::span<const vfe::Observation> features,
                                       const Eigen::Vector3d* gyro_bias) {
  RestCheck c;
  c.imu = imu_at_rest(imu_window_stats(imu, t_ns - window_ns_, t_ns), params_, rest_, gravity_,
                      gyro_bias);
  // The reference: the newest earlier frame at least the rest window old
  // (the oldest one kept while the run is younger).
  while (history_.size() >= 2 && history_[1].first <= t_ns - window_ns_) history_.pop_front();
  if (!history_.empty()) {
    c.flow_px = median_flow_px(history_.front().second, features, f_, c.tracks);
    // A frame where the front end replaced most tracks (they age out
    // together) says nothing new: it keeps the previous frame's verdict.
    const bool replaced = 2 * c.tracks < static_cast<int>(features.size());
    c.images = replaced ? last_.images && c.tracks > 0
                        : c.tracks >= rest_.min_tracks && c.flow_px < rest_.flow_px;
  }
  history_.emplace_back(t_ns, std::vector<vfe::Observation>(features.begin(), features.end()));
  last_ = c;
  return c;
}

}  // namespace navion::golden::vio
