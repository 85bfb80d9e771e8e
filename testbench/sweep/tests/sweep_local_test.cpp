// navion sweep on a local pool: a 2 x 2 sweep (two configurations on two
// short synthetic sequences) whose table holds the figures of four
// independent `navion run`s; a killed sweep resumes without redoing its
// finished runs; a failed run is a row of the table, not the end of the sweep.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

#include "../../tests/json_util.h"
#include "../../tests/test_util.h"

namespace {

namespace fs = std::filesystem;
using navion::test::read_json;
using navion::test::run_command;
using navion::test::ScratchDir;

const std::string kNavion = NAVION_CLI;

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

// Two 1-s sequences (20 frames each) and two configurations.
const char* kGrid = "grid:\n  keyframe.max_features: [60, 120]\n";
const std::vector<std::string> kSequences = {"synth:easy:1:1", "synth:medium:1:2"};

std::string sweep_command(const fs::path& dir, const std::string& grid, int jobs,
                          const std::string& vfe = "csim") {
  std::string c = kNavion + " sweep --vfe " + vfe + " --grid " + grid + " --out " +
                  (dir / "sweep").string() + " --jobs " + std::to_string(jobs) + " --datasets";
  for (const std::string& s : kSequences) c += " " + s;
  return c;
}

TEST(SweepLocal, TableHoldsTheFiguresOfTheRuns) {
  ScratchDir dir("sweep_local");
  const std::string grid = write(dir.path() / "grid.yaml", kGrid);
  const auto r = run_command(sweep_command(dir.path(), grid, 2));
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json t = read_json(dir.path() / "sweep" / "results.json");
  ASSERT_EQ(t["runs"].size(), 4u) << t.dump(2);
  std::ifstream csv(dir.path() / "sweep" / "results.csv");
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 5) << "header and four rows";
  // Each row against a navion run of its own on the same sequence and
  // configuration, written here (the sequences are those the sweep made).
  const std::map<std::string, std::string> folders = {{"easy-1s-seed1", "synth:easy:1:1"},
                                                      {"medium-1s-seed2", "synth:medium:1:2"}};
  int checked = 0;
  for (const auto& row : t["runs"]) {
    ASSERT_EQ(row["status"], "complete") << row.dump(2);
    const std::string seq = row["sequence"];
    ASSERT_TRUE(folders.count(seq)) << seq;
    const std::string features = row["parameters"]["keyframe.max_features"];
    const fs::path cfg = write(dir.path() / ("cfg-" + seq + "-" + features + ".yaml"),
                               "keyframe:\n  max_features: " + features + "\n");
    const fs::path out = dir.path() / ("ref-" + seq + "-" + features);
    const auto ref = run_command(kNavion + " run --vfe csim --dataset " +
                                 (dir.path() / "sweep" / "data" / seq).string() + " --config " +
                                 cfg.string() + " --out " + out.string());
    ASSERT_EQ(ref.status, 0) << ref.output;
    const nlohmann::json m = read_json(out / "metrics.json");
    // The runs are deterministic: the same figures to the last bit.
    EXPECT_EQ(row["normalized_error_pct"].get<double>(), m["normalized_error_pct"].get<double>())
        << seq << " " << features;
    EXPECT_EQ(row["ate_rmse_m"].get<double>(), m["ate_rmse_m"].get<double>());
    EXPECT_EQ(row["rpe_trans_mean_pct"].get<double>(), m["rpe_trans_mean_pct"].get<double>());
    EXPECT_EQ(row["keyframes"].get<double>(), m["keyframes"].get<double>());
    EXPECT_EQ(row["frames"].get<double>(), 20.0);
    EXPECT_EQ(row["cycles_per_frame"].get<double>(), m["cycle_model"]["per_frame"].get<double>());
    EXPECT_GT(row["cycles_per_frame"].get<double>(), 0.0);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

// The sweep in a process group of its own, killed (SIGKILL, with its runs)
// once its first run has finished (golden VFE: faster runs).
TEST(SweepLocal, KilledSweepResumesWithoutRedoingFinishedRuns) {
  ScratchDir dir("sweep_resume");
  const std::string grid = write(dir.path() / "grid.yaml", kGrid);
  const std::string cmd = sweep_command(dir.path(), grid, 1, "golden") + " >" +
                          (dir.path() / "first.log").string() + " 2>&1";
  const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, &attr, const_cast<char**>(argv), environ), 0);
  posix_spawnattr_destroy(&attr);
  const fs::path runs = dir.path() / "sweep" / "runs";
  const auto complete_runs = [&] {
    std::map<std::string, std::string> started;  // run.json of finished runs: their start time
    if (!fs::exists(runs)) return started;
    for (const auto& e : fs::recursive_directory_iterator(runs))
      if (e.path().filename() == "run.json") {
        try {
          const nlohmann::json j = read_json(e.path());
          if (j["status"] == "complete") started[e.path().string()] = j["started"];
        } catch (const std::exception&) {
        }
      }
    return started;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::map<std::string, std::string> before;
  while ((before = complete_runs()).empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(-pid, SIGKILL);
  int ws = 0;
  waitpid(pid, &ws, 0);
  ASSERT_FALSE(before.empty()) << "no run finished within 120 s: "
                               << navion::test::read_file(dir.path() / "first.log");
  ASSERT_LT(before.size(), 4u) << "the sweep ended before it was killed";
  std::this_thread::sleep_for(std::chrono::seconds(1));  // run.json times have 1-s steps

  const auto r = run_command(sweep_command(dir.path(), grid, 2, "golden"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("(" + std::to_string(before.size()) + " kept from before)"),
            std::string::npos)
      << r.output;
  const std::map<std::string, std::string> after = complete_runs();
  EXPECT_EQ(after.size(), 4u);
  for (const auto& [path, started] : before) {
    ASSERT_TRUE(after.count(path)) << path;
    EXPECT_EQ(after.at(path), started) << path << " was run again";
  }
  const nlohmann::json t = read_json(dir.path() / "sweep" / "results.json");
  ASSERT_EQ(t["runs"].size(), 4u);
  for (const auto& row : t["runs"]) EXPECT_EQ(row["status"], "complete") << row.dump(2);
}

TEST(SweepLocal, FailedRunIsReportedAndNotFatal) {
  ScratchDir dir("sweep_failed");
  const std::string grid = write(dir.path() / "grid.yaml", "runs:\n  - {be.horizon: 10}\n");
  // A folder that is no sequence: its run fails, the other one completes.
  fs::create_directories(dir.path() / "not-a-sequence");
  const auto r = run_command(kNavion + " sweep --vfe golden --grid " + grid + " --out " +
                             (dir.path() / "sweep").string() + " --datasets synth:easy:1:1 " +
                             (dir.path() / "not-a-sequence").string());
  EXPECT_EQ(r.status, 1) << r.output;
  const nlohmann::json t = read_json(dir.path() / "sweep" / "results.json");
  ASSERT_EQ(t["runs"].size(), 2u) << t.dump(2);
  EXPECT_EQ(t["runs"][0]["status"], "complete");
  EXPECT_EQ(t["runs"][1]["status"], "failed");
  EXPECT_NE(t["runs"][1]["error"].get<std::string>().find("mav0"), std::string::npos)
      << t["runs"][1].dump(2);
  EXPECT_TRUE(t["runs"][1]["normalized_error_pct"].is_null());
}

TEST(SweepLocal, BadGridIsAnErrorNamingTheLine) {
  ScratchDir dir("sweep_bad");
  const std::string grid = write(dir.path() / "grid.yaml", "grid:\n  ft.levels: [0]\n");
  const auto r = run_command(kNavion + " sweep --grid " + grid + " --out " +
                             (dir.path() / "sweep").string() + " --datasets synth:easy:1:1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("grid.yaml:2: field 'ft.levels': '0' is out of range [1, 6]"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "sweep" / "runs")) << "nothing runs on a bad grid";
}

}  // namespace
