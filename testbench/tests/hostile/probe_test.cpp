// The hostile-input probe suite: every generated case (config loader,
// evaluation, dataset reader, command line) runs `navion` as a child process
// with a time limit; the outcome must be the expected one: exit status,
// message naming the problem, bounded output, and files that are there when
// "wrote" says so. Prints the table of inputs tried, ok and by outcome.
// Label unit: it also runs in the ASan + UBSan build, where a sanitizer
// report is an outcome of its own.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>

#include "../test_util.h"
#include "probe.h"

namespace {

using namespace navion::probe;

constexpr double kTimeoutS = 30;  // per case; the slowest take about 1 s under ASan

TEST(HostileProbe, EveryCaseHasItsExpectedOutcome) {
  navion::test::ScratchDir dir("hostile");
  std::vector<Case> cases;
  for (auto* family : {&config_cases, &eval_cases, &dataset_cases, &cli_cases}) {
    auto more = (*family)(dir.path());
    cases.insert(cases.end(), std::make_move_iterator(more.begin()),
                 std::make_move_iterator(more.end()));
  }
  std::map<std::string, std::array<int, kOutcomes>> table;
  std::array<int, kOutcomes> total{};
  double slowest = 0;
  std::string slowest_name;
  for (const Case& c : cases) {
    const Result r = run(NAVION_CLI, c, kTimeoutS);
    ++table[c.family][static_cast<int>(r.outcome)];
    ++total[static_cast<int>(r.outcome)];
    if (r.seconds > slowest) slowest = r.seconds, slowest_name = c.family + ": " + c.name;
    EXPECT_EQ(r.outcome, Outcome::kOk)
        << c.family << ": " << c.name << ": " << to_string(r.outcome) << " (" << r.detail
        << ")\n  navion " << (c.args.empty() ? "" : c.args[0]) << " ... -> exit " << r.exit_code
        << "\n  output: " << r.output.substr(0, 600);
  }
  std::printf("\n%-10s %6s", "family", "tried");
  for (int o = 0; o < kOutcomes; ++o) std::printf(" %s |", to_string(static_cast<Outcome>(o)));
  std::printf("\n");
  const auto row = [](const std::string& name, const std::array<int, kOutcomes>& n) {
    int sum = 0;
    for (int v : n) sum += v;
    std::printf("%-10s %6d", name.c_str(), sum);
    for (int o = 0; o < kOutcomes; ++o)
      std::printf(" %*d |",
                  static_cast<int>(std::string(to_string(static_cast<Outcome>(o))).size()),
                  n[static_cast<std::size_t>(o)]);
    std::printf("\n");
  };
  for (const auto& [family, n] : table) row(family, n);
  row("all", total);
  std::printf("slowest case %.2f s (%s)\n", slowest, slowest_name.c_str());
}

}  // namespace
