#include "navion/sweep/dataset_spec.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "navion/common/atomic_file.h"
#include "navion/synth/generator.h"

namespace navion::sweep {

namespace fs = std::filesystem;

namespace {

std::string synth_name(const DatasetSpec& d) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s-%gs-seed%llu", d.preset.c_str(), d.duration_s,
                static_cast<unsigned long long>(d.seed));
  return buf;
}

}  // namespace

DatasetSpec parse_dataset_spec(const std::string& spec) {
  DatasetSpec d;
  d.spec = spec;
  if (spec.rfind("synth:", 0) == 0) {
    std::vector<std::string> parts;
    std::stringstream ss(spec.substr(6));
    std::string p;
    while (std::getline(ss, p, ':')) parts.push_back(p);
    const auto bad = [&](const std::string& why) {
      throw std::invalid_argument("dataset '" + spec + "': " + why +
                                  " (synth:PRESET:DURATION[:SEED], e.g. synth:easy:2:1)");
    };
    if (parts.size() < 2 || parts.size() > 3) bad("expected 2 or 3 fields after synth:");
    d.synthetic = true;
    d.preset = parts[0];
    if (d.preset != "easy" && d.preset != "medium" && d.preset != "difficult")
      bad("unknown preset '" + d.preset + "' (easy, medium, difficult)");
    std::size_t used = 0;
    try {
      d.duration_s = std::stod(parts[1], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != parts[1].size() || !std::isfinite(d.duration_s) || d.duration_s < 0.05 ||
        d.duration_s > 86400)
      bad("duration '" + parts[1] + "' is not a number of seconds in [0.05, 86400]");
    if (parts.size() == 3) {
      const std::string& s = parts[2];
      if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 19)
        bad("seed '" + s + "' is not a plain decimal integer");
      d.seed = std::stoull(s);
    }
    d.name = synth_name(d);
    return d;
  }
  d.path = fs::path(spec);
  if (!fs::is_directory(d.path))
    throw std::invalid_argument("dataset '" + spec +
                                "' is not a folder (an EuRoC ASL sequence) nor "
                                "synth:PRESET:DURATION[:SEED]");
  d.name = fs::absolute(d.path).lexically_normal().filename().string();
  if (d.name.empty()) d.name = fs::absolute(d.path).lexically_normal().parent_path().filename();
  return d;
}

DatasetSpec with_seed(const DatasetSpec& d, std::uint64_t seed) {
  DatasetSpec o = d;
  if (!d.synthetic) return o;
  o.seed = seed;
  o.name = synth_name(o);
  o.path.clear();
  char buf[160];
  std::snprintf(buf, sizeof buf, "synth:%s:%g:%llu", o.preset.c_str(), o.duration_s,
                static_cast<unsigned long long>(seed));
  o.spec = buf;
  return o;
}

void ensure_dataset(DatasetSpec& d, const fs::path& data_dir) {
  if (!d.synthetic) return;
  d.path = data_dir / d.name;
  if (fs::exists(d.path / ".complete")) return;
  fs::remove_all(d.path);
  synth::GeneratorOptions go;
  go.preset = d.preset;
  go.duration_s = d.duration_s;
  go.seed = d.seed;
  synth::Generator gen(go);
  const synth::GeneratorStats s = gen.write(d.path);
  write_file_atomic(d.path / ".complete", std::to_string(s.frames) + " frames\n");
}

}  // namespace navion::sweep
