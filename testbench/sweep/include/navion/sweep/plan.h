// The runs of a sweep: every point of the grid on every sequence, each one
// `navion run` process in its own folder
//   OUT/runs/<sequence>/<point id>/   config.yaml, command.sh, log.txt,
//                                     run/ (navion run's --out: run.json, metrics.json, ...)
// A run whose run/run.json says "complete" is finished and kept.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "navion/sweep/dataset_spec.h"
#include "navion/sweep/grid.h"

namespace navion::sweep {

struct SweepOptions {
  std::filesystem::path out;
  std::string base_config;            // "" for the defaults
  std::filesystem::path navion;       // the program the runs execute
  std::vector<std::string> run_args;  // passed to every navion run (--vfe csim, --mono)
};

struct RunSpec {
  std::size_t dataset = 0;  // index into the sweep's sequences
  std::size_t point = 0;    // index into the grid's points
  std::string id;           // "<sequence>/<point id>"
  std::filesystem::path dir;
  std::filesystem::path run_dir() const { return dir / "run"; }
  std::filesystem::path log() const { return dir / "log.txt"; }
  std::filesystem::path script() const { return dir / "command.sh"; }
};

// The runs, sequences outer, points inner.
std::vector<RunSpec> make_plan(const Grid& grid, const std::vector<DatasetSpec>& datasets,
                               const SweepOptions& o);

// Writes the run's config.yaml and command.sh (atomically); the script runs
// navion run with its output and errors into log.txt.
void prepare_run(const RunSpec& r, const Grid& grid, const std::vector<DatasetSpec>& datasets,
                 const SweepOptions& o);

// run/run.json's status: complete, failed, interrupted, in_progress, or
// "pending" when there is none (or it cannot be read).
std::string run_status(const RunSpec& r);
inline bool finished(const RunSpec& r) { return run_status(r) == "complete"; }

// Single-quoted for bash.
std::string shell_quote(const std::string& s);

}  // namespace navion::sweep
