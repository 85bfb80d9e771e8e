#include "navion/golden/be/params.h"

namespace navion::golden::be {

// Single-field ranges are the Range of each field (params.h); these are the
// rules across fields and open bounds.
void BeParams::check(const YamlReader& r) const {
  r.require(max_depth > min_depth, "max_depth", "must exceed min_depth");
  r.require(min_parallax_deg < 90, "min_parallax_deg", "must be in [0, 90)");
  r.require(landmark_condition < 1, "landmark_condition", "must be in [0, 1)");
  r.require(pivot_floor > 0 && pivot_floor < 1, "pivot_floor", "must be in (0, 1)");
  r.require(condition_limit > 1, "condition_limit", "must exceed 1");
  r.require(damping_factor > 1, "damping_factor", "must exceed 1");
}

BeParams load_be_params(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (root && !root.IsNull() && !root.IsMap())
    throw ParamError(path + ": expected a map of sections");
  BeParams p;
  YamlReader top(root, path, "");
  top.known("be");
  load_fields(p, root["be"], path, "be");
  top.reject_unknown();
  return p;
}

std::ostream& operator<<(std::ostream& os, const BeParams& p) {
  print_fields(os, p, "be");
  return os;
}

}  // namespace navion::golden::be
