// Files a run writes: trajectories in TUM format (navion::eval::write_tum,
// t x y z qx qy qz qw) and the sparse map as an ASCII PLY point cloud, filtered
// by map_filter.h's rule.
#pragma once

#include <filesystem>
#include <vector>

#include "navion/golden/be/smoother.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/map_filter.h"

namespace navion::run {

// Vertices x y z (float), the landmark's observation count, its reprojection RMS
// [px], depth and depth standard deviation [m] (nan where unknown); throws
// std::runtime_error naming the file if it cannot be written.
void write_ply(const std::filesystem::path& file, const std::vector<golden::be::MapPoint>& points);

// Writes <dir>/keyframes.tum, smoothed_keyframes.tum, tracking.tum and
// map.ply with the points that pass `filter` (the directory is created).
MapFilterStats write_outputs(const std::filesystem::path& dir, const golden::vio::VioResult& result,
                             const MapFilter& filter = {});

}  // namespace navion::run
