#include "navion/golden/vfe/params.h"

#include <cstdint>

namespace navion::golden::vfe {

// Single-field ranges are the Range of each field (params.h); these are the
// rules across fields, parity and open bounds. Window and template sizes are
// bounded so that kernels can use fixed-size scratch buffers.
void FtParams::check(const YamlReader& r) const {
  r.require(window % 2 == 1, "window", "must be odd, in 3..31");
}

void FdParams::check(const YamlReader& r) const {
  // 64-bit product: each factor is at most 64, but the rule must not depend on it.
  r.require(
      static_cast<std::int64_t>(max_candidates) >= static_cast<std::int64_t>(grid_cols) * grid_rows,
      "max_candidates", "must be at least one per grid cell (grid_cols * grid_rows)");
  r.require(quality_level < 1, "quality_level", "must be in [0, 1)");
}

void UrParams::check(const YamlReader&) const {}

void SmParams::check(const YamlReader& r) const {
  r.require(template_cols % 2 == 1, "template_cols", "must be odd and at least 3");
  r.require(template_rows % 2 == 1, "template_rows", "must be odd");
  r.require(search_cols > template_cols, "search_cols", "must be wider than template_cols");
  r.require(search_rows >= template_rows && (search_rows - template_rows) % 2 == 0, "search_rows",
            "must be at least template_rows, with the same parity");
  r.require(max_depth > min_depth, "max_depth", "must exceed min_depth");
}

void GvParams::check(const YamlReader& r) const {
  r.require(probability > 0 && probability < 1, "probability", "must be in (0, 1)");
}

void KeyframeParams::check(const YamlReader& r) const {
  r.require(min_tracked <= max_features, "min_tracked", "must be in 0..max_features");
}

VfeParams load_vfe_params(const std::string& path) {
  const YAML::Node root = load_yaml_file(path);
  if (root && !root.IsNull() && !root.IsMap())
    throw ParamError(path + ": expected a map of sections");
  VfeParams p;
  YamlReader top(root, path, "");
  const auto section = [&](const char* name, auto& params) {
    top.known(name);
    load_fields(params, root[name], path, name);
  };
  section("ft", p.ft);
  section("fd", p.fd);
  section("ur", p.ur);
  section("sm", p.sm);
  section("gv", p.gv);
  section("keyframe", p.keyframe);
  top.reject_unknown();
  return p;
}

std::ostream& operator<<(std::ostream& os, const FtParams& p) {
  return print_fields(os, p, "ft"), os;
}
std::ostream& operator<<(std::ostream& os, const FdParams& p) {
  return print_fields(os, p, "fd"), os;
}
std::ostream& operator<<(std::ostream& os, const UrParams& p) {
  return print_fields(os, p, "ur"), os;
}
std::ostream& operator<<(std::ostream& os, const SmParams& p) {
  return print_fields(os, p, "sm"), os;
}
std::ostream& operator<<(std::ostream& os, const GvParams& p) {
  return print_fields(os, p, "gv"), os;
}
std::ostream& operator<<(std::ostream& os, const KeyframeParams& p) {
  return print_fields(os, p, "keyframe"), os;
}
std::ostream& operator<<(std::ostream& os, const VfeParams& p) {
  return os << p.ft << p.fd << p.ur << p.sm << p.gv << p.keyframe;
}

}  // namespace navion::golden::vfe
