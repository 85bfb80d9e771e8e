#include "navion/sweep/plan.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "navion/common/atomic_file.h"

namespace navion::sweep {

namespace fs = std::filesystem;

std::vector<RunSpec> make_plan(const Grid& grid, const std::vector<DatasetSpec>& datasets,
                               const SweepOptions& o) {
  std::vector<RunSpec> plan;
  for (std::size_t d = 0; d < datasets.size(); ++d)
    for (std::size_t p = 0; p < grid.points.size(); ++p) {
      RunSpec r;
      r.dataset = d;
      r.point = p;
      r.id = datasets[d].name + "/" + grid.points[p].id();
      r.dir = o.out / "runs" / datasets[d].name / grid.points[p].id();
      plan.push_back(r);
    }
  return plan;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void prepare_run(const RunSpec& r, const Grid& grid, const std::vector<DatasetSpec>& datasets,
                 const SweepOptions& o) {
  fs::create_directories(r.dir);
  const Point& p = grid.points[r.point];
  write_file_atomic(r.dir / "config.yaml",
                    "# " + (p.label().empty() ? std::string("no override") : p.label()) + "\n" +
                        point_config_yaml(o.base_config, p));
  std::vector<std::string> argv = {fs::absolute(o.navion).string(),
                                   "run",
                                   "--dataset",
                                   fs::absolute(datasets[r.dataset].path).string(),
                                   "--config",
                                   fs::absolute(r.dir / "config.yaml").string(),
                                   "--out",
                                   fs::absolute(r.run_dir()).string()};
  argv.insert(argv.end(), o.run_args.begin(), o.run_args.end());
  std::string cmd = "#!/usr/bin/env bash\n# " + r.id + ": " + p.label() + "\nexec";
  for (const std::string& a : argv) cmd += " " + shell_quote(a);
  cmd += " >" + shell_quote(fs::absolute(r.log()).string()) + " 2>&1\n";
  write_file_atomic(r.script(), cmd);
}

std::string run_status(const RunSpec& r) {
  std::ifstream in(r.run_dir() / "run.json");
  if (!in) return "pending";
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.value("status", std::string("pending"));
  } catch (const std::exception&) {
    return "pending";
  }
}

}  // namespace navion::sweep
