#include "navion/cyclemodel/workload.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "navion/common/atomic_file.h"

namespace navion::cyclemodel {

const std::vector<Operation>& operations() {
  // The kernels' inputs that vary from call to call (their sizes are fixed
  // at synthesis: 752 x 480 frames, 3 levels, 15 px windows, 200 features).
  static const std::vector<Operation> ops = {
      {"ft.pyramid", "ft", {"calls"}},
      {"ft.track",
       "ft",
       {"calls", "points", "tracked", "correction_px", "points_x_max_iterations"}},
      {"fd.detect", "fd", {"calls"}},
      {"fd.select", "fd", {"calls", "existing", "needed", "selected"}},
      {"ur.rectify", "ur", {"calls", "right_frames"}},
      {"sm.set_pair", "sm", {"calls"}},
      {"sm.match", "sm", {"calls", "points"}},
      {"gv.mono", "gv", {"calls", "points", "iterations"}},
      {"gv.stereo", "gv", {"calls", "points", "iterations"}},
      {"fc.compress", "fc", {"calls"}},
  };
  return ops;
}

const Operation& operation(const std::string& name) {
  for (const Operation& o : operations())
    if (name == o.name) return o;
  throw std::invalid_argument("unknown cycle-model operation '" + name + "'");
}

const std::vector<std::string>& blocks() {
  static const std::vector<std::string> b = [] {
    std::vector<std::string> out;
    for (const Operation& o : operations())
      if (out.empty() || out.back() != o.block) out.push_back(o.block);
    return out;
  }();
  return b;
}

void WorkloadLog::add(Call c) {
  const Operation& o = operation(c.op);
  if (c.features.size() != o.features.size())
    throw std::invalid_argument("cycle-model operation '" + c.op + "' takes " +
                                std::to_string(o.features.size()) + " features, got " +
                                std::to_string(c.features.size()));
  calls_.push_back(std::move(c));
}

std::map<std::string, std::vector<double>> WorkloadLog::sums() const {
  std::map<std::string, std::vector<double>> s;
  for (const Call& c : calls_) {
    auto& v = s[c.op];
    v.resize(c.features.size(), 0.0);
    for (std::size_t i = 0; i < c.features.size(); ++i) v[i] += c.features[i];
  }
  return s;
}

void WorkloadLog::write_csv(const std::filesystem::path& path) const {
  std::ostringstream os;
  os << "# frames " << frames_ << "\nop,frame,cycles,features...\n";
  for (const Call& c : calls_) {
    os << c.op << ',' << c.frame << ',' << c.cycles;
    for (double f : c.features) os << ',' << f;
    os << '\n';
  }
  write_file_atomic(path, os.str());
}

WorkloadLog WorkloadLog::read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the workload file");
  WorkloadLog log;
  std::string line;
  int n = 0;
  const auto bad = [&](const std::string& why) {
    throw std::runtime_error(path.string() + ":" + std::to_string(n) + ": " + why);
  };
  while (std::getline(in, line)) {
    ++n;
    if (line.rfind("# frames ", 0) == 0) {
      log.frames_ = std::stoull(line.substr(9));
      continue;
    }
    if (line.empty() || line.rfind("op,", 0) == 0) continue;
    std::istringstream ls(line);
    std::string field;
    std::vector<std::string> f;
    while (std::getline(ls, field, ',')) f.push_back(field);
    if (f.size() < 4) bad("expected op,frame,cycles,features...");
    Call c;
    c.op = f[0];
    try {
      c.frame = std::stoull(f[1]);
      c.cycles = std::stoull(f[2]);
      for (std::size_t i = 3; i < f.size(); ++i) c.features.push_back(std::stod(f[i]));
      log.add(std::move(c));
    } catch (const std::exception& e) {
      bad(e.what());
    }
  }
  return log;
}

}  // namespace navion::cyclemodel
