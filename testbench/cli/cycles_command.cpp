// navion cycles: the cycle model against the RTL cycles of runs (each run of
// `navion run --vfe rtl` holds workload.csv, every kernel call's workload and
// measured cycles), per block and in total; --fit calibrates the model on the
// runs first (config/cycle_model.json is such a fit).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "command.h"
#include "navion/common/atomic_file.h"
#include "navion/cyclemodel/cycle_model.h"

namespace {

namespace fs = std::filesystem;
namespace cm = navion::cyclemodel;

struct CyclesArgs {
  std::vector<std::string> runs;
  std::string fit;
  std::string report;
};

double error_pct(double predicted, double measured) {
  return measured != 0 ? 100.0 * (predicted - measured) / measured
                       : (predicted == 0 ? 0.0 : INFINITY);
}

int cycles(const CyclesArgs& a) {
  std::vector<cm::WorkloadLog> logs;
  for (const std::string& r : a.runs) {
    const fs::path f = fs::path(r) / "workload.csv";
    if (!fs::exists(f))
      throw std::runtime_error(f.string() +
                               " does not exist (a `navion run` with every VFE stage csim or rtl "
                               "writes it)");
    logs.push_back(cm::WorkloadLog::read_csv(f));
  }
  cm::CycleModel model = cm::CycleModel::builtin();
  if (!a.fit.empty()) {
    model = cm::CycleModel::fit(logs);
    model.calibration["runs"] = a.runs;
    navion::write_file_atomic(a.fit, model.to_json().dump(2) + "\n");
    std::cerr << "navion cycles: wrote the model fitted on " << a.runs.size() << " runs to "
              << a.fit << "\n";
  }
  nlohmann::json report = nlohmann::json::array();
  std::printf("%-28s %-6s %14s %14s %8s\n", "run", "block", "measured", "predicted", "error");
  for (std::size_t i = 0; i < logs.size(); ++i) {
    const cm::BlockCycles m = cm::CycleModel::measured(logs[i]);
    const cm::BlockCycles p = model.predict(logs[i]);
    nlohmann::json rj = {{"run", a.runs[i]}, {"frames", logs[i].frames()}};
    std::string name = fs::path(a.runs[i]).filename().string();
    if (name.empty()) name = a.runs[i];
    for (const std::string& b : cm::blocks()) {
      const double e = error_pct(p.block.at(b), m.block.at(b));
      std::printf("%-28s %-6s %14.0f %14.0f %7.2f%%\n", name.c_str(), b.c_str(), m.block.at(b),
                  p.block.at(b), e);
      rj["blocks"][b] = {
          {"measured", m.block.at(b)}, {"predicted", p.block.at(b)}, {"error_pct", e}};
    }
    const double e = error_pct(p.total(), m.total());
    std::printf("%-28s %-6s %14.0f %14.0f %7.2f%%  (%llu frames, per frame %.0f vs %.0f)\n",
                name.c_str(), "total", m.total(), p.total(), e,
                static_cast<unsigned long long>(logs[i].frames()), m.per_frame(), p.per_frame());
    rj["total"] = {{"measured", m.total()}, {"predicted", p.total()}, {"error_pct", e}};
    if (m.total() == 0)
      std::cerr << "navion cycles: warning: " << a.runs[i]
                << " measured no cycles (a C-sim run? the comparison needs --vfe rtl)\n";
    report.push_back(rj);
  }
  if (!a.report.empty()) navion::write_file_atomic(a.report, report.dump(2) + "\n");
  return 0;
}

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<CyclesArgs>();
  app.add_option("--runs", a->runs, "Run folders of `navion run --vfe rtl` (holding workload.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--fit", a->fit,
                 "Fit the model on the runs first and write it here (config/cycle_model.json)");
  app.add_option("--report", a->report, "Write the comparison as JSON here");
  return [a] { return cycles(*a); };
}

}  // namespace

NAVION_REGISTER_COMMAND(cycles, "cycles",
                        "Compare the cycle model with the RTL cycles of runs, or fit it", setup);
