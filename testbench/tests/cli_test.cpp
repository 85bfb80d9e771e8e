// The `navion` program end to end: synth writes a sequence, info reads it, eval of the
// ground truth against itself gives zero error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "navion/eval/trajectory.h"
#include "test_util.h"

namespace {

int run(const std::string& args) {
  const std::string cmd = std::string(NAVION_CLI) + " " + args;
  std::printf("$ %s\n", cmd.c_str());
  std::fflush(stdout);
  return std::system(cmd.c_str());
}

TEST(NavionCli, SynthInfoEvalOfGroundTruthIsZero) {
  navion::test::ScratchDir dir("cli");
  const std::string seq = (dir.path() / "seq").string();
  ASSERT_EQ(run("synth --duration 2 --seed 5 --out " + seq), 0);
  ASSERT_EQ(run("info --check-images " + seq), 0);
  const std::string gt = seq + "/mav0/state_groundtruth_estimate0/data.csv";
  const std::string out = (dir.path() / "eval").string();
  ASSERT_EQ(run("eval --est " + gt + " --gt " + gt + " --out " + out), 0);
  const nlohmann::json m = nlohmann::json::parse(std::ifstream(out + "/metrics.json"));
  EXPECT_EQ(m.at("ate_rmse_m").get<double>(), 0.0);
  EXPECT_EQ(m.at("normalized_error_pct").get<double>(), 0.0);
  EXPECT_GT(m.at("path_length_m").get<double>(), 0.5);
  EXPECT_EQ(m.at("matched_poses").get<int>(), 401);
  EXPECT_EQ(navion::eval::read_trajectory(out + "/aligned_est.tum").size(), 401u);
  EXPECT_FALSE(cv::imread(out + "/plot.png").empty());
  // The aligned TUM output evaluates against the EuRoC ground truth, with sim3 too.
  ASSERT_EQ(
      run("eval --align sim3 --est " + out + "/aligned_est.tum --gt " + gt + " --out " + out + "2"),
      0);
  const nlohmann::json m2 = nlohmann::json::parse(std::ifstream(out + "2/metrics.json"));
  EXPECT_LT(m2.at("ate_rmse_m").get<double>(), 1e-9);
}

TEST(NavionCli, RejectsBadArguments) {
  navion::test::ScratchDir dir("cli_bad");
  EXPECT_NE(run("synth --preset hard --out " + (dir.path() / "x").string()), 0);
  EXPECT_NE(run("synth --duration -1 --out " + (dir.path() / "x").string()), 0);
  EXPECT_NE(run("synth"), 0);
  EXPECT_NE(run("info " + (dir.path() / "nothing").string()), 0);
  navion::test::write_file(dir.path() / "e.tum", "1 0 0 0 0 0 0 1\n2 0 0 nan 0 0 0 1\n");
  EXPECT_NE(run("eval --est " + (dir.path() / "e.tum").string() + " --gt " +
                (dir.path() / "e.tum").string()),
            0);
}

// An unknown subcommand is named with the list; out-of-range or malformed
// numbers are refused before anything runs, with the range (no 309-digit
// bound, no silent wrap of -1 to 2^64 - 1). Nothing is written.
TEST(NavionCli, UnknownSubcommandAndBadNumbersAreNamed) {
  navion::test::ScratchDir dir("cli-bad");
  const std::string out = (dir.path() / "o").string();
  const std::string file = NAVION_CLI;  // any existing file: the option check comes first
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"frobnicate",
       "unknown subcommand 'frobnicate' (subcommands: adapt, chip-report, config, cycles, eval, "
       "info"},
      {"run --seed -1 --out " + out, "--seed: '-1' is not an integer in [0, 18446744073709551615]"},
      {"run --seed 1e23 --out " + out, "--seed: '1e23' is not an integer"},
      {"run --seed 18446744073709551616 --out " + out, "--seed: '18446744073709551616' is not"},
      {"run --duration -1 --out " + out, "--duration: '-1' is outside [0.05, 86400] s"},
      {"run --duration nan --out " + out, "--duration: 'nan' is not a number in [0.05, 86400] s"},
      {"synth --duration 1e300 --out " + out, "--duration: '1e300' is outside [0.05, 86400] s"},
      {"synth --seed -5 --out " + out, "--seed: '-5' is not an integer"},
      {"eval --est " + file + " --gt " + file + " --max-dt -1",
       "--max-dt: '-1' is outside [0, 3600] s"},
      {"eval --est " + file + " --gt " + file + " --max-gap inf",
       "--max-gap: 'inf' is not a number in [0, 3600] s"},
  };
  for (const Case& c : cases) {
    const auto r = navion::test::run_command(std::string(NAVION_CLI) + " " + c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_NE(r.output.find(c.expect), std::string::npos)
        << c.args << " -> '" << r.output << "', expected '" << c.expect << "'";
    EXPECT_LT(r.output.size(), 400u) << c.args << " -> '" << r.output << "'";
  }
  EXPECT_FALSE(std::filesystem::exists(out)) << "a refused command wrote " << out;
}

}  // namespace
