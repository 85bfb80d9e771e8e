// navion adapt on a short sequence with a loose target: it finds a cheaper
// configuration than the maximum, and the error it reports is the mean of
// the errors of `navion run`s with those parameters on the same seeds.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "../../tests/json_util.h"
#include "../../tests/test_util.h"

namespace {

namespace fs = std::filesystem;
using navion::test::read_json;
using navion::test::run_command;

const std::string kNavion = NAVION_CLI;

TEST(Adapt, LooseTargetFindsACheaperConfigurationWithTheErrorOfItsRuns) {
  navion::test::ScratchDir dir("adapt");
  const fs::path out = dir.path() / "adapt";
  // 1-s sequences (20 frames) err by several per cent: 100 % is loose.
  const auto r = run_command(kNavion +
                             " adapt --dataset synth:easy:1:1 --target-error 100 --seeds 2 "
                             "--jobs 2 --search keyframe.max_features=200,50 --out " +
                             out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = read_json(out / "adapt.json");
  ASSERT_TRUE(j["feasible"].get<bool>()) << j.dump(2);
  const double max_cost = j["maximum"]["cost_cycles_per_frame"];
  const double cost = j["chosen"]["cost_cycles_per_frame"];
  EXPECT_EQ(j["maximum"]["parameters"]["keyframe.max_features"], "200");
  EXPECT_EQ(j["chosen"]["parameters"]["keyframe.max_features"], "50") << j.dump(2);
  EXPECT_LT(cost, max_cost);
  EXPECT_NEAR(j["saving_pct"].get<double>(), 100.0 * (1.0 - cost / max_cost), 1e-9);
  EXPECT_NE(r.output.find("saving:"), std::string::npos) << r.output;

  // The chosen parameters in navion runs of their own on the two seeds'
  // sequences (those adapt generated), with the configuration it wrote.
  double sum = 0, cycles = 0;
  for (const char* seq : {"easy-1s-seed1", "easy-1s-seed2"}) {
    const fs::path run = dir.path() / seq;
    const auto c =
        run_command(kNavion + " run --vfe csim --dataset " + (out / "data" / seq).string() +
                    " --config " + (out / "adapted.yaml").string() + " --out " + run.string());
    ASSERT_EQ(c.status, 0) << c.output;
    const nlohmann::json m = read_json(run / "metrics.json");
    sum += m["normalized_error_pct"].get<double>();
    cycles += m["cycle_model"]["per_frame"].get<double>();
  }
  EXPECT_DOUBLE_EQ(j["chosen"]["error_pct"].get<double>(), sum / 2) << j["chosen"].dump(2);
  EXPECT_DOUBLE_EQ(cost, cycles / 2);
}

TEST(Adapt, UnreachableTargetChoosesNothing) {
  navion::test::ScratchDir dir("adapt_miss");
  const fs::path out = dir.path() / "adapt";
  const auto r = run_command(kNavion +
                             " adapt --dataset synth:easy:1:1 --target-error 0.000001 --seeds 1 "
                             "--search keyframe.max_features=200,50 --out " +
                             out.string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("misses the target"), std::string::npos) << r.output;
  const nlohmann::json j = read_json(out / "adapt.json");
  EXPECT_FALSE(j["feasible"].get<bool>());
  EXPECT_FALSE(fs::exists(out / "adapted.yaml"));
}

}  // namespace
