// Files a run writes: trajectories in TUM format (navion::eval::write_tum,
// t x y z qx qy qz qw) and the sparse map as an ASCII PLY point cloud.
#pragma once

#include <filesystem>
#include <vector>

#include "navion/golden/be/smoother.h"
#include "navion/golden/vio/pipeline.h"

namespace navion::run {

// Vertices x y z (float) and the landmark's observation count; throws
// std::runtime_error naming the file if it cannot be written.
void write_ply(const std::filesystem::path& file, const std::vector<golden::be::MapPoint>& points);

// Writes <dir>/keyframes.tum, smoothed_keyframes.tum, tracking.tum and
// map.ply (the directory is created).
void write_outputs(const std::filesystem::path& dir, const golden::vio::VioResult& result);

}  // namespace navion::run
