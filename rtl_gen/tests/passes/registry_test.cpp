// The pass registry: unique names, the default pipeline made of registered
// passes whose required facts earlier passes establish, a test directory
// for every pass (rtl_gen/tests/passes/<name>/pass_test.cpp and an input
// file), and the errors of a list that cannot run.
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "pass_registry.h"

namespace rtlgen {
namespace {

namespace fs = std::filesystem;

TEST(PassRegistry, NamesUniqueAndDescribed) {
  std::set<std::string> names;
  for (const Pass& p : passRegistry()) {
    EXPECT_TRUE(names.insert(p.name).second) << "pass '" << p.name << "' registered twice";
    EXPECT_GT(std::string(p.description).size(), 10u) << p.name;
    EXPECT_NE(p.run, nullptr) << p.name;
    EXPECT_TRUE(p.transformsIr || p.print) << p.name << ": --print-after would print nothing";
  }
}

// The default pipeline and the dataflow region's (dataflow_region.h): each
// pass finds the facts it needs, each list reaches the outputs, and every
// registered pass is in one of them.
TEST(PassRegistry, PipelinesRunEveryPassInOrderOfFacts) {
  std::set<std::string> used;
  for (const auto* list : {&defaultPipeline(), &dataflowPipeline()}) {
    std::set<std::string> facts = {kFactLlvmIr};
    for (const std::string& name : *list) {
      const Pass* p = findPass(name);
      ASSERT_NE(p, nullptr) << "a pipeline names '" << name << "', which is not registered";
      for (const std::string& need : p->needs)
        EXPECT_TRUE(facts.count(need))
            << "'" << name << "' needs '" << need << "' before any pass gives it";
      facts.insert(p->gives.begin(), p->gives.end());
      used.insert(name);
    }
    for (const char* out : {kFactVerilog, kFactWrapper, kFactQor})
      EXPECT_TRUE(facts.count(out)) << out;
  }
  for (const Pass& p : passRegistry())
    EXPECT_TRUE(used.count(p.name)) << "'" << p.name << "' is in no pipeline";
}

TEST(PassRegistry, EveryPassHasATestAndAnInput) {
  for (const Pass& p : passRegistry()) {
    const fs::path dir = fs::path(RTL_GEN_PASS_INPUTS) / p.name;
    EXPECT_TRUE(fs::exists(dir / "pass_test.cpp"))
        << "no test for pass '" << p.name << "': " << dir / "pass_test.cpp";
    int inputs = 0;
    if (fs::is_directory(dir))
      for (const auto& e : fs::directory_iterator(dir))
        inputs += e.path().filename() != "pass_test.cpp" &&
                  (e.path().extension() == ".ll" || e.path().extension() == ".cpp");
    EXPECT_GT(inputs, 0) << "no .ll or .cpp input in " << dir;
  }
  // And no test directory for a pass that is not registered.
  for (const auto& e : fs::directory_iterator(RTL_GEN_PASS_INPUTS))
    if (e.is_directory())
      EXPECT_NE(findPass(e.path().filename().string()), nullptr)
          << "test directory of no pass: " << e.path();
}

TEST(PassRegistry, MissingFactNamesThePassAndTheFact) {
  KernelOptions o;
  CompileState s;
  s.options = &o;
  s.facts = {kFactLlvmIr};
  try {
    runPass(*findPass("schedule"), s);
    FAIL() << "schedule ran without a CDFG";
  } catch (const PipelineError& e) {
    EXPECT_EQ(std::string(e.what()),
              "rtl_gen: error: pass 'schedule' requires 'cdfg', which no earlier pass established "
              "(run 'cdfg' before it)");
  }
}

TEST(PassRegistry, PassListParsing) {
  EXPECT_EQ(parsePassList("inlining-prep,llvm-pipeline"),
            std::vector<std::string>({"inlining-prep", "llvm-pipeline"}));
  try {
    parsePassList("inlining-prep,no-such-pass");
    FAIL() << "an unknown pass was accepted";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown pass 'no-such-pass'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parsePassList(","), PipelineError);
}

}  // namespace
}  // namespace rtlgen
