#include "navion/golden/common/yaml_params.h"

#include <fstream>

namespace navion::golden {

YAML::Node load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParamError(path + ": cannot open parameter file");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  // OpenCV FileStorage writes "%YAML:1.0", which is not a YAML 1.2 directive.
  if (s.rfind("%YAML:", 0) == 0) s[5] = ' ';
  try {
    return YAML::Load(s);
  } catch (const YAML::Exception& e) {
    throw ParamError(path + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

YamlReader::YamlReader(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {}

std::string YamlReader::where(const std::string& name) const {
  return path_.empty() ? name : path_ + "." + name;
}

void YamlReader::fail(const YAML::Node& field, const char* name, const std::string& why) const {
  std::string line;
  if (field.Mark().line >= 0) line = ":" + std::to_string(field.Mark().line + 1);
  throw ParamError(file_ + line + ": field '" + where(name) + "': " + why);
}

void YamlReader::reject_unknown() const {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (!seen_.count(key)) {
      std::string line;
      if (kv.first.Mark().line >= 0) line = ":" + std::to_string(kv.first.Mark().line + 1);
      throw ParamError(file_ + line + ": unknown field '" + where(key) + "'");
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
