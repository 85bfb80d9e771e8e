#include "navion/golden/vio/config.h"

#include <stdexcept>

namespace navion::golden::vio {

// Single-field ranges are the Range of each field (config.h).
void VioParams::check(const YamlReader& r) const {
  r.require(init == "auto" || init == "rest" || init == "motion", "init",
            "must be auto, rest or motion");
}

void StageSelection::check(const YamlReader& r) const {
  fields(*this, [&](const char* name, const std::string& v) {
    r.require(valid_implementation(v), name,
              "must be golden, csim, rtl or oracle (got '" + shorten(v) + "')");
  });
}

void StageSelection::set(const std::string& stage, const std::string& implementation) {
  std::string* slot = nullptr;
  fields(*this, [&](const char* name, std::string& v) {
    if (stage == name) slot = &v;
  });
  if (!slot)
    throw std::invalid_argument("unknown stage '" + stage +
                                "' (stages: ft, fd, ur, sm, gv, fc, ife, be, imu, init)");
  if (!valid_implementation(implementation))
    throw std::invalid_argument("stage '" + stage + "': unknown implementation '" + implementation +
                                "' (golden, csim, rtl or oracle)");
  *slot = implementation;
}

const std::string& StageSelection::get(const std::string& stage) const {
  const std::string* slot = nullptr;
  fields(*this, [&](const char* name, const std::string& v) {
    if (stage == name) slot = &v;
  });
  if (!slot)
    throw std::invalid_argument("unknown stage '" + stage +
                                "' (stages: ft, fd, ur, sm, gv, fc, ife, be, imu, init)");
  return *slot;
}

void StageSelection::set_from_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw std::invalid_argument("stage selection '" + assignment +
                                "' is not of the form STAGE=IMPLEMENTATION (e.g. ft=csim)");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

void StageSelection::set_vfe(const std::string& implementation) {
  if (!valid_implementation(implementation))
    throw std::invalid_argument("--vfe: unknown implementation '" + implementation +
                                "' (golden, csim or rtl)");
  if (implementation == "oracle")
    throw std::invalid_argument(
        "--vfe oracle: the oracles replace single stages (--stage ft=oracle, sm=oracle)");
  for (const char* s : kVfeStages) set(s, implementation);
}

VioConfig load_vio_config(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (root && !root.IsNull() && !root.IsMap())
    throw ParamError(path + ": expected a map of sections");
  VioConfig c;
  YamlReader top(root, path, "");
  for_each_section(c, [&](const char* name, auto& params) {
    top.known(name);
    load_fields(params, root[name], path, name);
  });
  top.reject_unknown();
  return c;
}

std::ostream& operator<<(std::ostream& os, const VioParams& p) {
  print_fields(os, p, "vio");
  return os;
}

std::ostream& operator<<(std::ostream& os, const StageSelection& s) {
  print_fields(os, s, "stages");
  return os;
}

std::ostream& operator<<(std::ostream& os, const VioConfig& c) {
  os << c.vio << c.be << c.imu << c.vfe << c.stages;
  return os;
}

}  // namespace navion::golden::vio
