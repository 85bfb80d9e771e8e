#include "navion/sweep/grid.h"

#include <cstdint>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "navion/golden/common/yaml_params.h"
#include "navion/golden/vio/config_reference.h"

namespace navion::sweep {
namespace {

using golden::ParamError;

std::string line_of(const YAML::Node& n) {
  return n.Mark().line >= 0 ? ":" + std::to_string(n.Mark().line + 1) : "";
}

// The keys a configuration file takes, from the configuration reference
// (the parameter structs' fields() lists).
const std::set<std::string>& known_keys() {
  static const std::set<std::string> keys = [] {
    std::set<std::string> k;
    for (const golden::FieldInfo& f : golden::vio::config_fields()) k.insert(f.key);
    return k;
  }();
  return keys;
}

void check_key(const std::string& key, const YAML::Node& key_node, const std::string& file) {
  if (!known_keys().count(key))
    throw ParamError(file + line_of(key_node) + ": unknown field '" + golden::shorten(key) +
                     "' (the keys of docs/config.md, section.key)");
}

// The sections of a configuration file, as load_vio_config reads them; the
// test golden_sweep_grid_test checks that every key of config_fields() is
// reached.
void load_sections(golden::vio::VioConfig& c, const YAML::Node& root, const std::string& file) {
  golden::vio::for_each_section(c, [&](const char* name, auto& params) {
    if (root[name]) golden::load_fields(params, root[name], file, name);
  });
}

std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  return {key.substr(0, dot), key.substr(dot + 1)};
}

YAML::Node scalar_of(const YAML::Node& v, const std::string& key, const std::string& file) {
  if (!v.IsScalar())
    throw ParamError(file + line_of(v) + ": field '" + key + "': expected a scalar value");
  return v;
}

}  // namespace

std::string Point::label() const {
  std::string s;
  for (const Override& o : overrides) s += (s.empty() ? "" : " ") + o.key + "=" + o.value;
  return s;
}

std::string Point::id() const {
  std::uint32_t h = 2166136261u;
  for (unsigned char ch : label()) h = (h ^ ch) * 16777619u;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%08x", h);
  return buf;
}

const std::string* Point::find(const std::string& key) const {
  for (const Override& o : overrides)
    if (o.key == key) return &o.value;
  return nullptr;
}

golden::vio::VioConfig apply_point(const std::string& base_config, const Point& p,
                                   const std::string& file) {
  golden::vio::VioConfig c =
      base_config.empty() ? golden::vio::VioConfig{} : golden::vio::load_vio_config(base_config);
  YAML::Node root(YAML::NodeType::Map);
  for (const Override& o : p.overrides) {
    const auto [section, key] = split_key(o.key);
    root[section][key] = o.node;
  }
  load_sections(c, root, file);
  return c;
}

Grid load_grid(const std::string& path, const std::string& base_config) {
  const YAML::Node root = golden::load_yaml_file(path);
  if (!root || !root.IsMap())
    throw ParamError(path + ": expected a map with 'grid' (a cross product) or 'runs' (a list)");
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (k != "grid" && k != "runs")
      throw ParamError(path + line_of(kv.first) + ": unknown section '" + golden::shorten(k) +
                       "' (grid or runs)");
  }
  if (root["grid"] && root["runs"])
    throw ParamError(path + ": give either 'grid' (a cross product) or 'runs' (a list), not both");
  Grid g;
  g.file = path;
  const auto use_key = [&](const std::string& key) {
    for (const std::string& k : g.keys)
      if (k == key) return;
    g.keys.push_back(key);
  };
  if (const YAML::Node grid = root["grid"]) {
    if (!grid.IsMap()) throw ParamError(path + line_of(grid) + ": 'grid' must be a map");
    g.points.push_back({});
    for (const auto& kv : grid) {
      const std::string key = kv.first.Scalar();
      check_key(key, kv.first, path);
      use_key(key);
      std::vector<YAML::Node> values;
      if (kv.second.IsSequence()) {
        for (const YAML::Node& v : kv.second) values.push_back(scalar_of(v, key, path));
      } else {
        values.push_back(scalar_of(kv.second, key, path));
      }
      if (values.empty())
        throw ParamError(path + line_of(kv.first) + ": field '" + key + "': no values");
      std::vector<Point> next;
      for (const Point& p : g.points)
        for (const YAML::Node& v : values) {
          Point q = p;
          q.overrides.push_back({key, v.Scalar(), v});
          next.push_back(q);
        }
      g.points = next;
    }
  } else if (const YAML::Node runs = root["runs"]) {
    if (!runs.IsSequence()) throw ParamError(path + line_of(runs) + ": 'runs' must be a list");
    for (const YAML::Node& r : runs) {
      if (!r.IsMap())
        throw ParamError(path + line_of(r) + ": each entry of 'runs' must be a map of key: value");
      Point p;
      for (const auto& kv : r) {
        const std::string key = kv.first.Scalar();
        check_key(key, kv.first, path);
        if (p.find(key))
          throw ParamError(path + line_of(kv.first) + ": field '" + key + "' given twice");
        use_key(key);
        const YAML::Node v = scalar_of(kv.second, key, path);
        p.overrides.push_back({key, v.Scalar(), v});
      }
      g.points.push_back(p);
    }
  } else {
    throw ParamError(path + ": expected 'grid' (a cross product) or 'runs' (a list)");
  }
  if (g.points.empty()) throw ParamError(path + ": the grid has no point");
  std::set<std::string> ids;
  for (const Point& p : g.points) {
    apply_point(base_config, p, path);
    if (!ids.insert(p.label()).second)
      throw ParamError(path + ": the point '" + p.label() + "' is listed twice");
  }
  return g;
}

Point point_from_assignments(const std::vector<std::pair<std::string, std::string>>& kv,
                             const std::string& base_config, const std::string& what) {
  Point p;
  for (const auto& [k, v] : kv) {
    check_key(k, YAML::Node(), what);
    p.overrides.push_back({k, v, YAML::Node(v)});
  }
  apply_point(base_config, p, what);
  return p;
}

std::string point_config_yaml(const std::string& base_config, const Point& p) {
  YAML::Node root = base_config.empty() ? YAML::Node(YAML::NodeType::Map)
                                        : YAML::Clone(golden::load_yaml_file(base_config));
  if (!root.IsMap()) root = YAML::Node(YAML::NodeType::Map);
  for (const Override& o : p.overrides) {
    const auto [section, key] = split_key(o.key);
    root[section][key] = o.value;
  }
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

}  // namespace navion::sweep
