#include "navion/golden/common/yaml_params.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

namespace navion::golden {

namespace {

// yaml-cpp recurses on nesting (a stack overflow on 100,000 '['); bound the
// text, the flow nesting and the block indentation before handing it over.
void check_structure(const std::string& s, const std::string& path) {
  constexpr std::size_t kMaxBytes = 4 << 20;
  constexpr int kMaxFlowDepth = 64;
  constexpr std::size_t kMaxIndent = 256;
  if (s.size() > kMaxBytes) throw ParamError(path + ": file larger than 4 MiB");
  int depth = 0;
  std::size_t line = 1, indent = 0;
  bool at_start = true;
  for (char c : s) {
    if (c == '\n') {
      ++line;
      indent = 0;
      at_start = true;
      continue;
    }
    if (at_start && c == ' ') {
      if (++indent > kMaxIndent)
        throw ParamError(path + ":" + std::to_string(line) + ": indented deeper than 256 columns");
      continue;
    }
    at_start = false;
    if (c == '[' || c == '{') {
      if (++depth > kMaxFlowDepth)
        throw ParamError(path + ":" + std::to_string(line) + ": nesting deeper than 64 levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParamError(path + ": cannot open parameter file");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  check_structure(s, path);
  // OpenCV FileStorage writes "%YAML:1.0", which is not a YAML 1.2 directive.
  if (s.rfind("%YAML:", 0) == 0) s[5] = ' ';
  try {
    return YAML::Load(s);
  } catch (const YAML::Exception& e) {
    throw ParamError(path + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

std::string shorten(const std::string& s) {
  constexpr std::size_t kMax = 40;
  if (s.size() <= kMax) return s;
  return s.substr(0, 32) + "... (" + std::to_string(s.size()) + " characters)";
}

namespace {

std::string line_of(const YAML::Node& n) {
  return n.Mark().line >= 0 ? ":" + std::to_string(n.Mark().line + 1) : "";
}

// A number for a message: as written, or shortest round-trip form.
std::string number(double v) {
  // Integers as integers (4294967295, not 4.29497e+09), others in the shortest
  // form that reads back exactly.
  if (std::abs(v) < 1e15 && v == std::floor(v)) return std::to_string(static_cast<long long>(v));
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

}  // namespace

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  // yaml-cpp keeps the first of two equal keys and drops the second silently.
  if (!node_ || !node_.IsMap()) return;
  std::map<std::string, YAML::Node> first;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) continue;
    const auto [it, inserted] = first.emplace(kv.first.Scalar(), kv.first);
    if (!inserted) {
      const std::string l1 = line_of(it->second), l2 = line_of(kv.first);
      throw ParamError(file_ + l2 + ": duplicate key '" + where(shorten(kv.first.Scalar())) +
                       "' (first at line " + (l1.empty() ? "?" : l1.substr(1)) + ")");
    }
  }
}

void YamlReader::check_range(const YAML::Node& field, const char* name, double v,
                             const Range& r) const {
  if (v >= r.min && v <= r.max) return;
  const std::string unit = *r.unit ? std::string(" ") + r.unit : "";
  fail(field, name,
       "'" + shorten(field.Scalar()) + "' is out of range [" + number(r.min) + ", " +
           number(r.max) + "]" + unit);
}

std::string YamlReader::where(const std::string& name) const {
  return path_.empty() ? name : path_ + "." + name;
}

void YamlReader::fail(const YAML::Node& field, const char* name, const std::string& why) const {
  const std::string line = line_of(field);
  throw ParamError(file_ + line + ": field '" + where(name) + "': " + why);
}

void YamlReader::reject_unknown() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!seen_.count(key)) {
      std::string line;
      if (kv.first.Mark().line >= 0) line = ":" + std::to_string(kv.first.Mark().line + 1);
      throw ParamError(file_ + line + ": unknown field '" + where(shorten(key)) + "'");
    }
  }
}

void YamlReader::require(bool ok, const char* name, const std::string& rule) const {
  if (ok) return;
  const YAML::Node field = node_ ? node_[name] : YAML::Node();
  std::string line;
  if (field && field.Mark().line >= 0) line = ":" + std::to_string(field.Mark().line + 1);
  throw ParamError(file_ + line + ": field '" + where(name) + "' " + rule);
}

}  // namespace navion::golden
