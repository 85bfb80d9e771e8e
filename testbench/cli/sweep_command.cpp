// navion sweep: a grid of configuration overrides crossed with sequences,
// each run one `navion run` process in its own folder, locally (--jobs N) or
// as a Slurm job array (--slurm); resumable; results in OUT/results.csv and
// OUT/results.json (docs/sweep.md).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command.h"
#include "navion/run/interrupt.h"
#include "navion/sweep/sweep.h"

namespace {

namespace fs = std::filesystem;
namespace sw = navion::sweep;

struct SweepArgs {
  std::string grid;
  std::vector<std::string> datasets;
  std::string out;
  std::string config;
  std::string vfe = "csim";
  bool mono = false;
  int jobs = 1;
  bool slurm = false;
  sw::SlurmOptions so;
};

fs::path self_program() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the navion program (/proc/self/exe)");
  return p;
}

int sweep(const SweepArgs& a) {
  const sw::Grid grid = sw::load_grid(a.grid, a.config);
  std::vector<sw::DatasetSpec> datasets;
  for (const std::string& d : a.datasets) {
    datasets.push_back(sw::parse_dataset_spec(d));
    for (std::size_t i = 0; i + 1 < datasets.size(); ++i)
      if (datasets[i].name == datasets.back().name)
        throw std::invalid_argument("--datasets: '" + datasets[i].spec + "' and '" + d +
                                    "' have the same name '" + datasets.back().name + "'");
  }
  sw::SweepOptions o;
  o.out = a.out;
  o.base_config = a.config.empty() ? "" : fs::absolute(a.config).string();
  o.navion = self_program();
  o.run_args = {"--vfe", a.vfe};
  if (a.mono) o.run_args.push_back("--mono");
  sw::Backend b;
  b.jobs = a.jobs;
  b.slurm = a.slurm;
  b.slurm_options = a.so;
  if (a.slurm && b.slurm_options.max_parallel == 0 && a.jobs > 1)
    b.slurm_options.max_parallel = a.jobs;
  navion::run::install_interrupt_handlers();
  std::cerr << "navion sweep: " << grid.points.size() << " points x " << datasets.size()
            << " sequences = " << grid.points.size() * datasets.size() << " runs, "
            << (a.slurm ? "Slurm job array" : std::to_string(a.jobs) + " local jobs") << "\n";
  const sw::SweepReport r = sw::run_sweep(grid, datasets, o, b);
  std::printf("%-24s %-10s %-12s %10s %14s  %s\n", "sequence", "point", "status", "error %",
              "cycles/frame", "parameters");
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const sw::RunRow& row = r.rows[i];
    const sw::Point& p = grid.points[i % grid.points.size()];
    std::printf("%-24s %-10s %-12s %10.3f %14.0f  %s\n", row.sequence.c_str(), row.point.c_str(),
                row.status.c_str(), row.normalized_error_pct, row.cycles_per_frame,
                p.label().c_str());
  }
  std::printf(
      "%zu runs: %zu complete (%zu kept from before), %zu failed; wrote %s/results.csv, "
      "results.json\n",
      r.rows.size(), r.complete, r.kept, r.failed, a.out.c_str());
  if (r.interrupted) {
    std::cerr << "navion sweep: interrupted by "
              << navion::run::signal_name(navion::run::interrupt_signal())
              << "; the finished runs are kept, run the same command again to resume\n";
    return 128 + navion::run::interrupt_signal();
  }
  return r.failed > 0 ? 1 : 0;
}

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  app.add_option("--grid", a->grid, "Grid YAML: 'grid' (a cross product) or 'runs' (a list)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--datasets", a->datasets,
                 "Sequences: EuRoC ASL folders or synth:PRESET:DURATION[:SEED]")
      ->required();
  app.add_option("--out", a->out, "Sweep folder (runs/, data/, results.csv, results.json)")
      ->required();
  app.add_option("--config", a->config, "Base configuration the grid's overrides apply to")
      ->check(CLI::ExistingFile);
  app.add_option("--vfe", a->vfe,
                 "VFE implementation of every run (csim or rtl record the cycle model's "
                 "workload; golden does not)")
      ->check(CLI::IsMember({"golden", "csim", "rtl"}))
      ->capture_default_str();
  app.add_flag("--mono", a->mono, "Monocular runs");
  app.add_option("--jobs", a->jobs, "Runs at a time (with --slurm: the array's task limit)")
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  app.add_flag("--slurm", a->slurm, "Run the runs as a Slurm job array (sbatch --array)");
  app.add_option("--partition", a->so.partition, "Slurm partition (default: the cluster's)");
  app.add_option("--time", a->so.time_limit, "Slurm time limit per run")->capture_default_str();
  app.add_option("--cpus-per-task", a->so.cpus_per_task, "Slurm CPUs per run")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--mem", a->so.mem, "Slurm memory per run")->capture_default_str();
  app.add_option("--slurm-poll", a->so.poll_s, "Seconds between squeue polls")
      ->check(navion::cli::number_in(0.1, 3600, "s"))
      ->capture_default_str();
  app.add_option("--slurm-timeout", a->so.timeout_s,
                 "Seconds to wait for the array before cancelling it")
      ->check(navion::cli::number_in(1, 1e7, "s"))
      ->capture_default_str();
  app.add_option("--sbatch-arg", a->so.sbatch_args, "More sbatch options (repeatable)");
  return [a] { return sweep(*a); };
}

}  // namespace

NAVION_REGISTER_COMMAND(sweep, "sweep",
                        "Run a grid of configurations over sequences (locally or on Slurm)", setup);
