// The results table of a sweep: one row per run (sequence, parameters,
// status, normalized error, ATE, RPE, keyframes, frames, and the cycle
// model's cycles per frame and per keyframe when the run recorded its
// workload), written as OUT/results.csv and OUT/results.json (atomically).
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "navion/sweep/plan.h"

namespace navion::sweep {

struct RunRow {
  std::string sequence;
  std::string point;                // its id
  std::vector<std::string> values;  // per grid key ("" where the point does not set it)
  std::string status;               // complete | failed | interrupted | in_progress | pending
  std::string error;                // run.json's error, or why the metrics are missing
  double normalized_error_pct = NAN;
  double ate_rmse_m = NAN;
  double rpe_trans_mean_pct = NAN;
  double rpe_rot_mean_deg = NAN;
  double keyframes = NAN;
  double frames = NAN;
  double cycles_per_frame = NAN;     // cycle model (metrics.json cycle_model)
  double cycles_per_keyframe = NAN;  // cycle model, frames where FD ran
  std::string run_dir;
};

// The row of one run from its folder.
RunRow read_row(const RunSpec& r, const Grid& grid, const std::vector<DatasetSpec>& datasets);

nlohmann::json row_json(const RunRow& row, const Grid& grid);

// results.csv and results.json of the rows.
void write_results(const std::filesystem::path& out, const Grid& grid,
                   const std::vector<RunRow>& rows);

}  // namespace navion::sweep
