#include "navion/run/map_filter.h"

#include <cmath>

namespace navion::run {

std::vector<golden::be::MapPoint> filter_map(const std::vector<golden::be::MapPoint>& points,
                                             const MapFilter& filter, MapFilterStats& stats) {
  stats = MapFilterStats{};
  stats.total = points.size();
  std::vector<golden::be::MapPoint> out;
  out.reserve(points.size());
  for (const golden::be::MapPoint& p : points) {
    if (std::isnan(p.reprojection_rms_px) || std::isnan(p.depth_sigma_m) || std::isnan(p.depth_m)) {
      ++stats.unchecked;
      out.push_back(p);
      continue;
    }
    if (!(p.reprojection_rms_px <= filter.max_reprojection_px)) {
      ++stats.rejected_reprojection;
      continue;
    }
    if (!(p.depth_sigma_m <= filter.max_depth_sigma_ratio * p.depth_m)) {
      ++stats.rejected_depth;
      continue;
    }
    out.push_back(p);
  }
  stats.kept = out.size();
  return out;
}

}  // namespace navion::run
