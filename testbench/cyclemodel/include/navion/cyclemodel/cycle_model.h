// The cycle model: RTL clock cycles of every VFE kernel call predicted as a
// linear function of its workload features (workload.h), one coefficient
// vector per operation, fitted by least squares to the calls of RTL runs
// (`navion cycles --fit`). The calibrated model is config/cycle_model.json,
// compiled into the program (builtin()).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "navion/cyclemodel/workload.h"

namespace navion::cyclemodel {

// Cycles of one run, predicted or measured.
struct BlockCycles {
  std::map<std::string, double> block;  // per block (ft, fd, ur, sm, gv, fc), over the run
  std::vector<double> frame;            // per frame, all blocks
  std::vector<bool> keyframe;           // per frame: FD ran (the front end's keyframes)
  double total() const;
  double per_frame() const;           // total / frames
  double per_keyframe() const;        // mean over keyframes (0 without one)
  double per_tracking_frame() const;  // mean over the other frames (0 without one)
};

class CycleModel {
 public:
  // Least squares per operation over the calls of `logs` (RTL runs: every
  // call's cycles measured). A feature that never varies falls back on the
  // constant term. std::invalid_argument if an operation has no call.
  static CycleModel fit(const std::vector<WorkloadLog>& logs);
  // A model of to_json()'s form; an error names `source` and the operation.
  static CycleModel from_json(const nlohmann::json& j, const std::string& source);
  // config/cycle_model.json as built into the program.
  static const CycleModel& builtin();

  nlohmann::json to_json() const;
  double predict(const Call& c) const;
  BlockCycles predict(const WorkloadLog& log) const;
  // The cycles the log's calls measured (an RTL run).
  static BlockCycles measured(const WorkloadLog& log);
  const std::map<std::string, std::vector<double>>& coefficients() const { return coef_; }

  nlohmann::json calibration;  // what the model was fitted on (sequences, calls)

 private:
  std::map<std::string, std::vector<double>> coef_;
};

// metrics.json's "cycle_model" section of a run: predicted cycles per block
// (total, per frame), per frame, per keyframe and per tracking frame.
nlohmann::json prediction_json(const BlockCycles& p);

}  // namespace navion::cyclemodel
