// navion adapt: the cheapest configuration (cycle model, VFE cycles per
// frame) that meets a target normalized error on a sequence, judged on the
// mean or worst of N seeds, found by greedy coordinate descent from the
// maximum configuration (navion/sweep/adapt.h); the saving against the
// maximum. Writes OUT/adapt.json and OUT/adapted.yaml (the configuration).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "navion/common/atomic_file.h"
#include "navion/run/interrupt.h"
#include "navion/sweep/adapt.h"

namespace {

namespace fs = std::filesystem;
namespace sw = navion::sweep;

struct AdaptArgs {
  std::string dataset;
  std::string out;
  std::string config;
  std::string objective = "cycles";
  std::string judge = "mean";
  std::vector<std::string> search;
  bool mono = false;
  int jobs = 1;
  sw::AdaptOptions a;
};

int adapt(AdaptArgs& args) {
  sw::DatasetSpec d = sw::parse_dataset_spec(args.dataset);
  sw::SweepOptions o;
  o.out = args.out;
  o.base_config = args.config.empty() ? "" : fs::absolute(args.config).string();
  std::error_code ec;
  o.navion = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the navion program (/proc/self/exe)");
  // The cycle model's workload comes from the kernels' C simulation.
  o.run_args = {"--vfe", "csim"};
  if (args.mono) o.run_args.push_back("--mono");
  args.a.worst = args.judge == "worst";
  if (args.search.empty()) {
    args.a.search = sw::default_search();
  } else {
    for (const std::string& s : args.search)
      args.a.search.push_back(sw::parse_search(s, o.base_config));
  }
  sw::Backend b;
  b.jobs = args.jobs;
  navion::run::install_interrupt_handlers();
  const sw::AdaptResult r = sw::adapt(d, args.a, o, b);
  const nlohmann::json j = r.to_json(args.a, d);
  navion::write_file_atomic(fs::path(args.out) / "adapt.json", j.dump(2) + "\n");
  const char* judged = args.a.worst ? "worst" : "mean";
  std::printf("maximum configuration: %s error %.3f %% (%s of %d seeds), %.0f cycles per frame\n",
              r.maximum.point.label().c_str(), r.maximum.error, judged, args.a.seeds,
              r.maximum.cost);
  if (!r.feasible) {
    std::printf("the maximum configuration misses the target %.3f %%: no configuration chosen\n",
                args.a.target_error_pct);
    return 1;
  }
  navion::write_file_atomic(fs::path(args.out) / "adapted.yaml",
                            "# navion adapt " + d.spec + ": target " +
                                std::to_string(args.a.target_error_pct) + " % (" + judged + ")\n" +
                                sw::point_config_yaml(o.base_config, r.chosen.point));
  std::printf("adapted configuration: %s error %.3f %% (%s of %d seeds), %.0f cycles per frame\n",
              r.chosen.point.label().c_str(), r.chosen.error, judged, args.a.seeds, r.chosen.cost);
  std::printf(
      "saving: %.1f %% of the VFE cycles per frame (%zu configurations tried); wrote "
      "%s/adapt.json, adapted.yaml\n",
      r.saving_pct(), r.tried.size(), args.out.c_str());
  return 0;
}

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<AdaptArgs>();
  app.add_option("--dataset", a->dataset,
                 "Sequence: an EuRoC ASL folder or synth:PRESET:DURATION[:SEED]")
      ->required();
  app.add_option("--target-error", a->a.target_error_pct, "Target normalized error [%]")
      ->check(navion::cli::number_in(1e-6, 1e6, "%"))
      ->capture_default_str();
  app.add_option("--objective", a->objective,
                 "Cost to minimise: cycles (the cycle model's VFE cycles per frame)")
      ->check(CLI::IsMember({"cycles"}))
      ->capture_default_str();
  app.add_option("--seeds", a->a.seeds,
                 "Runs per configuration (synthetic: sequence seeds; a folder: gv.seed)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--judge", a->judge, "Judge a configuration on the mean or the worst seed")
      ->check(CLI::IsMember({"mean", "worst"}))
      ->capture_default_str();
  app.add_option("--search", a->search,
                 "Searched parameter, key=v1,v2,... from the most expensive (repeatable; "
                 "default: keyframe.max_features, ft.max_iterations, keyframe.interval, "
                 "keyframe.min_tracked)");
  app.add_option("--config", a->config, "Base configuration")->check(CLI::ExistingFile);
  app.add_flag("--mono", a->mono, "Monocular runs");
  app.add_option("--jobs", a->jobs, "Runs at a time")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  app.add_option("--out", a->out, "Folder of the runs and the result")->required();
  return [a] { return adapt(*a); };
}

}  // namespace

NAVION_REGISTER_COMMAND(adapt, "adapt",
                        "Find the cheapest configuration that meets a target error on a sequence",
                        setup);
