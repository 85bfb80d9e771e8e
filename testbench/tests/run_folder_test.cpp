// The output folder of `navion run` (run.json): killed at random points it
// never looks complete; an earlier run's files never mix with a new run's; a
// write failure (file size limit, as a full disk) exits non-zero, marks the
// run failed and prints no "wrote"; SIGINT or SIGTERM marks it interrupted.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include <csignal>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "navion/run/run_folder.h"
#include "navion/synth/generator.h"
#include "test_util.h"

namespace {

// The cache folder navion run gives a generated sequence (name without the version).
std::string cached(const std::string& name) {
  return "synth" + std::to_string(navion::synth::kGeneratorVersion) + "-" + name;
}

namespace fs = std::filesystem;
using navion::test::run_command;
using navion::test::ScratchDir;

std::string navion() { return NAVION_CLI; }

// Starts `navion run ...` with output discarded; returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    std::vector<char*> argv;
    static std::string prog = navion();
    argv.push_back(prog.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(prog.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(navion::test::read_file(p), nullptr, false);
}

// What a folder says about itself: "complete" only if run.json says so,
// every listed file exists and metrics.json parses with the mode of the
// command run.json records (a mix of two runs' files shows there).
std::string check_folder(const fs::path& out) {
  if (!fs::exists(out / "run.json")) return "no run.json";
  const nlohmann::json r = read_json(out / "run.json");
  if (r.is_discarded()) return "BAD: run.json is not valid JSON";
  const std::string status = r.value("status", "");
  if (status != "complete") return status;
  for (const auto& f : r.at("files"))
    if (!fs::exists(out / f.get<std::string>())) return "BAD: complete but lacks " + f.dump();
  const nlohmann::json m = read_json(out / "metrics.json");
  if (m.is_discarded()) return "BAD: complete but metrics.json is not valid JSON";
  bool mono = false;
  for (const auto& a : r.at("command")) mono |= a.get<std::string>() == "--mono";
  if (m.value("mode", "") != (mono ? "mono" : "stereo"))
    return "BAD: complete but metrics.json is of a " + m.value("mode", "?") + " run";
  return "complete";
}

long long run_pid(const fs::path& out) {
  const nlohmann::json r = read_json(out / "run.json");
  return r.is_discarded() ? -1 : r.value("pid", -1LL);
}

TEST(RunFolder, KilledRunNeverLooksComplete) {
  ScratchDir dir("run-kill");
  const std::string cache = (dir.path() / "cache").string();
  const fs::path out = dir.path() / "out";
  const auto base = [&](bool mono) {
    std::vector<std::string> a = {"run", "--duration", "1",         "--cache",
                                  cache, "--out",      out.string()};
    if (mono) a.emplace_back("--mono");
    return a;
  };
  // A full run (generates the cached sequence) and a timed one.
  ASSERT_EQ(run_command(navion() + " run --duration 1 --cache " + cache + " --out " + out.string())
                .status,
            0);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(
      run_command(navion() + " run --mono --duration 1 --cache " + cache + " --out " + out.string())
          .status,
      0);
  const double full_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(check_folder(out), "complete");

  const char* env = std::getenv("NAVION_KILL_SEED");
  const unsigned seed =
      env ? static_cast<unsigned>(std::strtoul(env, nullptr, 10)) : std::random_device{}();
  std::printf("kill seed %u (NAVION_KILL_SEED=%u reproduces), full run %.0f ms\n", seed, seed,
              full_ms);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> when(0.0, 1.1 * full_ms);
  constexpr int kKills = 60;
  int complete = 0, in_progress = 0, untouched = 0;
  for (int k = 0; k < kKills; ++k) {
    // Alternate modes, so a folder mixing two runs' files shows in metrics.json.
    const bool mono = k % 2 == 0;
    const double ms = when(rng);
    const pid_t pid = spawn(base(mono));
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(ms * 1000)));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const std::string state = check_folder(out);
    EXPECT_EQ(state.rfind("BAD", 0), std::string::npos)
        << "kill " << k << " after " << ms << " ms (seed " << seed << "): " << state;
    EXPECT_TRUE(state == "complete" || state == "in_progress")
        << "kill " << k << " after " << ms << " ms: " << state;
    if (run_pid(out) != pid)
      ++untouched;  // killed before it touched the folder: the earlier run's state stands
    else if (state == "complete")
      ++complete;  // killed after marking the run complete
    else
      ++in_progress;
  }
  std::printf(
      "%d kills: %d before the run touched the folder, %d in progress, %d after it was "
      "complete\n",
      kKills, untouched, in_progress, complete);
  EXPECT_GT(in_progress, kKills / 3) << "most kills should land inside the run";
}

TEST(RunFolder, EarlierRunFilesDoNotSurviveAndForeignFoldersNeedForce) {
  ScratchDir dir("run-folder");
  const std::string cache = (dir.path() / "cache").string();
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(run_command(navion() + " run --duration 1 --cache " + cache + " --out " + out.string())
                .status,
            0);
  ASSERT_TRUE(fs::exists(out / "plot.png"));
  const std::string evaluated_plot = navion::test::read_file(out / "plot.png");
  // The same sequence without ground truth: no evaluation, the plot shows the
  // estimate alone; the earlier run's evaluated plot.png must not survive.
  const fs::path nogt = dir.path() / "nogt";
  fs::copy(fs::path(cache) / cached("easy-1s-seed1"), nogt, fs::copy_options::recursive);
  fs::remove_all(nogt / "mav0" / "state_groundtruth_estimate0");
  const auto r =
      run_command(navion() + " run --dataset " + nogt.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(out / "plot.png")) << r.output;
  EXPECT_NE(navion::test::read_file(out / "plot.png"), evaluated_plot)
      << "the earlier run's plot.png survived";
  EXPECT_NE(r.output.find("plot.png"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "plot_tracking.png")) << "the earlier run's plot_tracking.png";
  EXPECT_EQ(check_folder(out), "complete");
  EXPECT_FALSE(read_json(out / "metrics.json").contains("ate_rmse_m"));

  // A folder with other files and no run.json: refused, then --force.
  const fs::path foreign = dir.path() / "foreign";
  fs::create_directories(foreign);
  navion::test::write_file(foreign / "notes.txt", "mine\n");
  const std::string cmd =
      navion() + " run --duration 1 --cache " + cache + " --out " + foreign.string();
  const auto refused = run_command(cmd);
  EXPECT_NE(refused.status, 0);
  EXPECT_NE(refused.output.find("holds no run.json"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(foreign / "run.json"));
  ASSERT_EQ(run_command(cmd + " --force").status, 0);
  EXPECT_EQ(check_folder(foreign), "complete");
  EXPECT_EQ(navion::test::read_file(foreign / "notes.txt"), "mine\n");
}

// bash: SIGXFSZ ignored and a 16 KiB file size limit, so writing the plot
// (~150 KiB) fails with EFBIG as a full disk fails with ENOSPC.
std::string limited(const std::string& cmd) {
  return "bash -c \"trap '' XFSZ; ulimit -f 16; exec " + cmd + "\"";
}

TEST(RunFolder, WriteFailureExitsNonZeroAndSaysNoWrote) {
  ScratchDir dir("run-full");
  const std::string cache = (dir.path() / "cache").string();
  ASSERT_EQ(run_command(navion() + " run --duration 1 --cache " + cache + " --out " +
                        (dir.path() / "warm").string())
                .status,
            0);
  const fs::path out = dir.path() / "out";
  const auto r = run_command(
      limited(navion() + " run --duration 1 --cache " + cache + " --out " + out.string()));
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_EQ(check_folder(out), "failed");

  // navion eval: metrics.json, aligned_est.tum and plot.png, the plot fails.
  const std::string gt = (fs::path(cache) / cached("easy-1s-seed1") / "mav0" /
                          "state_groundtruth_estimate0" / "data.csv")
                             .string();
  const fs::path eout = dir.path() / "eval";
  const auto e = run_command(limited(navion() + " eval --est " + (dir.path() / "warm").string() +
                                     "/keyframes.tum --gt " + gt + " --out " + eout.string()));
  EXPECT_NE(e.status, 0) << e.output;
  EXPECT_EQ(e.output.find("wrote"), std::string::npos) << e.output;
  for (const auto& f : fs::directory_iterator(eout))
    EXPECT_NE(f.path().filename().string().front(), '.') << "temporary file left: " << f.path();
}

// SIGINT and SIGTERM during a run: the run stops after the frame it is in
// (or the synthetic frame it is generating), run.json says "interrupted"
// with the signal and where, no result file is left, and the exit status is
// 128 + signal.
TEST(RunFolder, SignalledRunStopsCleanlyAndSaysInterrupted) {
  ScratchDir dir("run-signal");
  const std::string cache = (dir.path() / "cache").string();
  // Signals `navion run` once it holds its folder (marked before the sequence
  // is generated and run); returns run.json's error.
  const auto interrupt = [&](int sig, const std::string& name, int after_ms) {
    const fs::path out = dir.path() / name;
    const pid_t pid = spawn({"run", "--duration", "3", "--cache", cache, "--out", out.string()});
    EXPECT_GT(pid, 0);
    const auto t0 = std::chrono::steady_clock::now();
    while (run_pid(out) != pid && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(run_pid(out), pid) << "the run never marked its folder";
    std::this_thread::sleep_for(std::chrono::milliseconds(after_ms));
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status)) << name << ": ended by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << name;
    const nlohmann::json r = read_json(out / "run.json");
    EXPECT_FALSE(r.is_discarded()) << name;
    EXPECT_EQ(r.value("status", ""), "interrupted") << name;
    for (const std::string& f : navion::run::RunFolder::output_files())
      EXPECT_FALSE(fs::exists(out / f)) << name << ": " << f << " left by an interrupted run";
    return r.value("error", "");
  };
  // While the sequence is generated (60 frames take seconds): not cached.
  const std::string during_gen = interrupt(SIGINT, "gen", 20);
  EXPECT_NE(during_gen.find("SIGINT while generating"), std::string::npos) << during_gen;
  ASSERT_EQ(run_command(navion() + " run --duration 3 --cache " + cache + " --out " +
                        (dir.path() / "full").string())
                .status,
            0);
  // In the frame loop of the cached sequence.
  const std::string during_run = interrupt(SIGTERM, "run", 300);
  EXPECT_NE(during_run.find("SIGTERM after "), std::string::npos) << during_run;
  EXPECT_NE(during_run.find(" of 60 frames"), std::string::npos) << during_run;
}

}  // namespace
