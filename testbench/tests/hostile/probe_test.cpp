// The hostile-input probe suite: every generated case (config loader,
// evaluation, dataset reader, command line) runs `navion` as a child process
// with a time limit; the outcome must be the expected one: exit status,
// message naming the problem, bounded output, and files that are there when
// "wrote" says so. Prints per family (one test each) the inputs tried, ok and by outcome.
// Label unit: it also runs in the ASan + UBSan build, where a sanitizer
// report is an outcome of its own.
#include <gtest/gtest.h>

#include <cstdio>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "../test_util.h"
#include "probe.h"

namespace {

using namespace navion::probe;

constexpr double kTimeoutS = 30;  // per case; the slowest take about 1 s under ASan

// Runs one family's cases and prints its row of the table: inputs tried, ok
// and by outcome.
void run_family(std::vector<Case> (*generate)(const std::filesystem::path&)) {
  navion::test::ScratchDir dir("hostile");
  const std::vector<Case> cases = generate(dir.path());
  ASSERT_FALSE(cases.empty());
  std::array<int, kOutcomes> n{};
  double slowest = 0;
  std::string slowest_name;
  for (const Case& c : cases) {
    const Result r = run(NAVION_CLI, c, kTimeoutS);
    ++n[static_cast<std::size_t>(r.outcome)];
    if (r.seconds > slowest) slowest = r.seconds, slowest_name = c.name;
    EXPECT_EQ(r.outcome, Outcome::kOk)
        << c.family << ": " << c.name << ": " << to_string(r.outcome) << " (" << r.detail
        << ")\n  navion " << (c.args.empty() ? "" : c.args[0]) << " ... -> exit " << r.exit_code
        << "\n  output: " << r.output.substr(0, 600);
  }
  std::printf("\n%-8s %5s", "family", "tried");
  for (int o = 0; o < kOutcomes; ++o) std::printf(" | %s", to_string(static_cast<Outcome>(o)));
  std::printf("\n%-8s %5zu", cases.front().family.c_str(), cases.size());
  for (int o = 0; o < kOutcomes; ++o)
    std::printf(" | %*d", static_cast<int>(std::string(to_string(static_cast<Outcome>(o))).size()),
                n[static_cast<std::size_t>(o)]);
  std::printf("\nslowest case %.2f s (%s)\n", slowest, slowest_name.c_str());
}

TEST(HostileProbe, ConfigKeys) { run_family(&config_key_cases); }
TEST(HostileProbe, ConfigFiles) { run_family(&config_file_cases); }
TEST(HostileProbe, Evaluation) { run_family(&eval_cases); }
TEST(HostileProbe, Datasets) { run_family(&dataset_cases); }
TEST(HostileProbe, CommandLines) { run_family(&cli_cases); }

}  // namespace
