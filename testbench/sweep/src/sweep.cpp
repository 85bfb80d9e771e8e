#include "navion/sweep/sweep.h"

#include "navion/sweep/progress.h"

namespace navion::sweep {

namespace {

std::vector<RunRow> collect(const std::vector<RunSpec>& plan, const Grid& grid,
                            const std::vector<DatasetSpec>& datasets, std::size_t& complete,
                            std::size_t& failed) {
  std::vector<RunRow> rows;
  complete = failed = 0;
  for (const RunSpec& r : plan) {
    rows.push_back(read_row(r, grid, datasets));
    if (rows.back().status == "complete")
      ++complete;
    else if (rows.back().status == "failed" || rows.back().status == "interrupted")
      ++failed;
  }
  return rows;
}

}  // namespace

SweepReport run_sweep(const Grid& grid, std::vector<DatasetSpec>& datasets, const SweepOptions& o,
                      const Backend& backend) {
  std::filesystem::create_directories(o.out);
  for (DatasetSpec& d : datasets) ensure_dataset(d, o.out / "data");
  const std::vector<RunSpec> plan = make_plan(grid, datasets, o);
  SweepReport rep;
  std::vector<RunSpec> todo;
  for (const RunSpec& r : plan) {
    if (finished(r)) {
      ++rep.kept;
      continue;
    }
    prepare_run(r, grid, datasets, o);
    todo.push_back(r);
  }
  // Runs that failed earlier are run again; "done" counts this invocation's ends.
  ProgressLine progress(plan.size(), rep.kept);
  const auto tick = [&](std::size_t running) {
    std::size_t complete = 0, failed = 0;
    const std::vector<RunRow> rows = collect(plan, grid, datasets, complete, failed);
    std::size_t failed_here = 0;
    for (const RunSpec& r : todo) {
      const std::string s = run_status(r);
      failed_here += s == "failed" || s == "interrupted";
    }
    write_results(o.out, grid, rows);
    progress.update(complete + failed_here, failed_here, running);
  };
  tick(0);
  if (backend.slurm)
    rep.interrupted = !run_slurm(todo, o.out, backend.slurm_options, tick);
  else
    rep.interrupted = !run_local(todo, backend.jobs, tick);
  // A run that ended without writing run.json (killed, or navion could not
  // start) stays "pending" or "in_progress": reported as failed with its log.
  rep.rows = collect(plan, grid, datasets, rep.complete, rep.failed);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    RunRow& row = rep.rows[i];
    if (row.status == "pending" || row.status == "in_progress") {
      if (rep.interrupted) continue;
      row.error = "the run ended without finishing its run.json (" + row.status + "); see " +
                  plan[i].log().string();
      row.status = "failed";
      ++rep.failed;
    }
  }
  write_results(o.out, grid, rep.rows);
  return rep;
}

}  // namespace navion::sweep
