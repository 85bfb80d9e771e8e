#include "navion/golden/ife/params.h"

#include <cmath>

namespace navion::golden::ife {

// Single-field ranges are the Range of each field (params.h).
void ImuParams::check(const YamlReader& r) const {
  r.require(max_gap * rate_hz >= 1.0, "max_gap",
            "must be positive and at least one nominal sample period (1 / rate_hz)");
}

ImuParams load_ife_params(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (root && !root.IsNull() && !root.IsMap())
    throw ParamError(path + ": expected a map of sections");
  ImuParams p;
  YamlReader top(root, path, "");
  top.known("imu");
  load_fields(p, root["imu"], path, "imu");
  top.reject_unknown();
  return p;
}

std::ostream& operator<<(std::ostream& os, const ImuParams& p) {
  print_fields(os, p, "imu");
  return os;
}

}  // namespace navion::golden::ife
