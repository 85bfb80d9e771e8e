// A sweep's grid: parameter overrides of a VIO configuration (the keys of
// `navion run --config` files, docs/config.md), as a cross product or an
// explicit list:
//
//   grid:                       # every combination (a scalar is one value)
//     keyframe.max_features: [50, 100, 200]
//     be.horizon: [10, 20]
//   runs:                       # or: the points one by one
//     - {keyframe.max_features: 50, be.horizon: 10}
//
// Every point is checked with the configuration loader's ranges and rules on
// top of the base configuration, so a bad key or value is an error naming the
// grid file, the line and the key.
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "navion/golden/vio/config.h"

namespace navion::sweep {

struct Override {
  std::string key;    // "be.horizon"
  std::string value;  // as written ("10")
  YAML::Node node;    // the grid's scalar (its line for errors)
};

// One configuration of the sweep: the overrides in the grid's key order.
struct Point {
  std::vector<Override> overrides;
  // "be.horizon=10 keyframe.max_features=50" (the empty string for no override).
  std::string label() const;
  // A short stable name from the label (8 hex digits of its FNV-1a hash).
  std::string id() const;
  const std::string* find(const std::string& key) const;
};

struct Grid {
  std::string file;
  std::vector<std::string> keys;  // every key set by a point, in first-use order
  std::vector<Point> points;
};

// The base configuration file ("" for the defaults) and the overrides
// applied on it; a ParamError names `file` (the grid) and the line of a bad
// override, or the base file.
golden::vio::VioConfig apply_point(const std::string& base_config, const Point& p,
                                   const std::string& file);

// Reads and checks a grid file against the base configuration.
Grid load_grid(const std::string& path, const std::string& base_config);

// A point from "key=value" strings (navion adapt); checked like a grid's.
Point point_from_assignments(const std::vector<std::pair<std::string, std::string>>& kv,
                             const std::string& base_config, const std::string& what);

// The YAML text of a configuration file holding the base file's content with
// the point's overrides set: what each run's --config is.
std::string point_config_yaml(const std::string& base_config, const Point& p);

}  // namespace navion::sweep
