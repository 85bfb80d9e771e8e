// Input files of the probe cases: text files, trajectories, and small EuRoC
// sequences (6 stereo frames of 32x24 pixels) with an edit applied.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "navion/dataset/types.h"

namespace navion::probe {

void write_text(const std::filesystem::path& file, const std::string& text);
std::string read_text(const std::filesystem::path& file);

// A TUM trajectory of n poses every dt seconds from t0, positions p(i).
std::string tum(int n, const std::function<std::array<double, 3>(int)>& p, double t0 = 1403636579.0,
                double dt = 0.05);

// The parts of a small sequence; `edit` changes them before writing.
struct SmallSequence {
  Calibration calibration;
  std::vector<ImuSample> imu;
  std::vector<dataset::GroundTruthState> ground_truth;
  SmallSequence();
  // Writes <dir>/mav0 and returns dir.
  std::filesystem::path write(const std::filesystem::path& dir) const;
};

}  // namespace navion::probe
