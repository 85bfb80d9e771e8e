// Which landmarks the written map keeps. A point passes when
//   reprojection_rms_px <= max_reprojection_px   (its observations agree), and
//   depth_sigma_m <= max_depth_sigma_ratio * depth_m   (its distance is determined),
// both from the quality the back end exports (golden::be::MapPoint). A point
// without quality (NaN: back ends other than golden's) is kept and counted as
// unchecked.
#pragma once

#include <cstddef>
#include <vector>

#include "navion/golden/be/smoother.h"

namespace navion::run {

struct MapFilter {
  double max_reprojection_px = 1.0;     // RMS over the point's residual rows, pixels
  double max_depth_sigma_ratio = 0.05;  // depth standard deviation / depth
};

struct MapFilterStats {
  std::size_t total = 0, kept = 0;
  std::size_t rejected_reprojection = 0;  // failed the reprojection bound (checked first)
  std::size_t rejected_depth = 0;         // passed it, failed the depth bound
  std::size_t unchecked = 0;              // kept without quality figures
};

std::vector<golden::be::MapPoint> filter_map(const std::vector<golden::be::MapPoint>& points,
                                             const MapFilter& filter, MapFilterStats& stats);

}  // namespace navion::run
