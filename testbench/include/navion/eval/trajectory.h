// Pose trajectories (navion::Trajectory) for evaluation: TUM text files (t x y z qx qy
// qz qw) and EuRoC CSV (ground truth or estimates: t[ns], p xyz, q wxyz, ...).
// Timestamps kept in ns, exactly.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "navion/common/pose.h"
#include "navion/common/time.h"
#include "navion/dataset/types.h"

namespace navion::eval {

// Parses a decimal time in seconds ("1403636579.763555584") into ns without rounding
// through a double; throws DatasetError naming file and line. The inverse is
// navion::format_seconds.
std::int64_t parse_seconds_ns(const std::string& text, const std::string& file, std::size_t line);

Trajectory parse_tum(const std::string& content, const std::string& file);
Trajectory parse_euroc_csv(const std::string& content, const std::string& file);
// Reads TUM or EuRoC CSV, told apart by the first data row (commas = EuRoC).
Trajectory read_trajectory(const std::filesystem::path& file);
void write_tum(const std::filesystem::path& file, const Trajectory& traj);

Trajectory from_ground_truth(const std::vector<dataset::GroundTruthState>& gt);
double path_length(const Trajectory& traj);

}  // namespace navion::eval
