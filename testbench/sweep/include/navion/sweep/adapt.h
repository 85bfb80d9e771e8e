// navion adapt: the cheapest configuration that meets a target normalized
// error on a sequence. A greedy coordinate descent from the maximum
// configuration: each round tries, for every parameter not yet frozen, its
// next cheaper value (all other parameters as chosen so far); among the
// moves whose judged error meets the target it takes the cheapest; a
// parameter whose next value misses the target is frozen. It stops when no
// move is left. Every configuration is run on N seeds (synthetic sequences:
// the generator's seed; a folder: the RANSAC seed gv.seed) and judged on the
// mean or the worst error of the N runs. Cost: the cycle model's VFE cycles
// per frame (mean over the seeds). The runs are a sweep's (OUT/runs/...,
// kept between rounds and invocations).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "navion/sweep/sweep.h"

namespace navion::sweep {

struct SearchParameter {
  std::string key;
  std::vector<std::string> values;  // from the most expensive (the maximum) to the cheapest
};

// The default search: keyframe.max_features, ft.max_iterations and the
// keyframe rule (keyframe.interval, keyframe.min_tracked). The chip's FT
// kernel fixes levels (3) and window (15 px), and the back end has no cycle
// model, so horizon and BE iterations are not searched unless given.
std::vector<SearchParameter> default_search();
// "key=v1,v2,..." (most expensive first); checked against the ranges.
SearchParameter parse_search(const std::string& s, const std::string& base_config);

struct AdaptOptions {
  double target_error_pct = 0.35;
  bool worst = false;  // judge on the worst seed instead of the mean
  int seeds = 3;
  std::vector<SearchParameter> search;
};

struct Evaluation {
  Point point;
  std::vector<double> errors;  // per seed (NaN for a failed run)
  std::vector<double> cycles;  // per seed, cycles per frame
  double error = NAN;          // judged
  double cost = NAN;           // mean cycles per frame
  bool meets = false;
  nlohmann::json to_json() const;
};

struct AdaptResult {
  Evaluation maximum, chosen;
  std::vector<Evaluation> tried;  // in the order evaluated
  bool feasible = false;          // the maximum meets the target
  double saving_pct() const;      // 100 (1 - chosen cost / maximum cost)
  nlohmann::json to_json(const AdaptOptions& o, const DatasetSpec& d) const;
};

AdaptResult adapt(const DatasetSpec& dataset, const AdaptOptions& a, const SweepOptions& o,
                  const Backend& backend);

}  // namespace navion::sweep
