// navion sweep --slurm end to end on a single-node Slurm started by the test
// (local_slurm.h): a 2 x 2 sweep as a job array, whose table equals the same
// sweep's on the local pool. Skipped, saying why, where slurmd cannot run.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "../../tests/json_util.h"
#include "local_slurm.h"

namespace {

namespace fs = std::filesystem;
using navion::test::read_json;
using navion::test::run_command;

const std::string kNavion = NAVION_CLI;

TEST(SweepSlurm, JobArrayMatchesTheLocalPool) {
  navion::test::ScratchDir dir("sweep_slurm");
  navion::test::LocalSlurm slurm(dir.path() / "slurm");
  const std::string why = slurm.start(std::chrono::seconds(40));
  if (!why.empty()) GTEST_SKIP() << "no local Slurm: " << why;
  const fs::path grid = dir.path() / "grid.yaml";
  std::ofstream(grid) << "grid:\n  keyframe.max_features: [60, 120]\n";
  const std::string common = " --vfe golden --grid " + grid.string() +
                             " --datasets synth:easy:1:1 synth:medium:1:2 --out ";
  // Bounded at every level: squeue polls, the array's wait, the command.
  const auto s = run_command(
      "timeout 240 " + kNavion + " sweep --slurm --jobs 2 --mem 1G --time 10" +
      " --slurm-poll 0.5 --slurm-timeout 200" + common + (dir.path() / "slurm-sweep").string());
  ASSERT_EQ(s.status, 0) << s.output << slurm.tail("slurm/slurmctld.log");
  EXPECT_TRUE(fs::exists(dir.path() / "slurm-sweep" / "slurm" / "job_id"));
  const auto l =
      run_command(kNavion + " sweep --jobs 2" + common + (dir.path() / "local-sweep").string());
  ASSERT_EQ(l.status, 0) << l.output;
  const nlohmann::json a = read_json(dir.path() / "slurm-sweep" / "results.json");
  const nlohmann::json b = read_json(dir.path() / "local-sweep" / "results.json");
  ASSERT_EQ(a["runs"].size(), 4u) << a.dump(2);
  ASSERT_EQ(b["runs"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& x = a["runs"][i];
    const auto& y = b["runs"][i];
    EXPECT_EQ(x["status"], "complete") << x.dump(2);
    EXPECT_EQ(x["sequence"], y["sequence"]);
    EXPECT_EQ(x["parameters"], y["parameters"]);
    EXPECT_EQ(x["normalized_error_pct"], y["normalized_error_pct"]) << i;
    EXPECT_EQ(x["ate_rmse_m"], y["ate_rmse_m"]) << i;
    EXPECT_EQ(x["keyframes"], y["keyframes"]) << i;
  }
  // Submitting again finds every run finished: nothing is submitted.
  const auto again = run_command("timeout 60 " + kNavion + " sweep --slurm" + common +
                                 (dir.path() / "slurm-sweep").string());
  EXPECT_EQ(again.status, 0) << again.output;
  EXPECT_NE(again.output.find("(4 kept from before)"), std::string::npos) << again.output;
  slurm.stop();
}

}  // namespace
