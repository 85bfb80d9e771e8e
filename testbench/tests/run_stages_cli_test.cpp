// `navion run` stage selection on the command line: wrong stages, values and
// forms are refused before any work, with a message naming what is wrong
// and a non-zero exit status; the selection is checked before a sequence is
// generated or read.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include "navion/stages/registry.h"

#include "test_util.h"

namespace {

using Result = navion::test::CommandResult;

Result navion(const std::string& args) {
  return navion::test::run_command(std::string(NAVION_CLI) + " " + args);
}

class RunStagesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    cache_ = std::filesystem::temp_directory_path() /
             ("navion_run_stages_cli_" + std::to_string(::getpid()));
  }
  void TearDown() override {
    EXPECT_FALSE(std::filesystem::exists(cache_)) << "no sequence is generated for a bad selection";
    std::filesystem::remove_all(cache_);
  }
  std::string common() const {
    return "run --duration 1 --cache " + cache_.string() + " --out " + cache_.string() + "-out";
  }
  std::filesystem::path cache_;
};

TEST_F(RunStagesCli, UnknownStageValueOrFormIsRefused) {
  const Result a = navion(common() + " --stage xx=csim");
  EXPECT_NE(a.status, 0);
  EXPECT_NE(a.output.find("unknown stage 'xx'"), std::string::npos) << a.output;
  const Result b = navion(common() + " --stage ft=fpga");
  EXPECT_NE(b.status, 0);
  EXPECT_NE(b.output.find("stage 'ft': unknown implementation 'fpga'"), std::string::npos)
      << b.output;
  const Result c = navion(common() + " --stage ftcsim");
  EXPECT_NE(c.status, 0);
  EXPECT_NE(c.output.find("STAGE=IMPLEMENTATION"), std::string::npos) << c.output;
  const Result d = navion(common() + " --vfe fpga");
  EXPECT_NE(d.status, 0);
  EXPECT_NE(d.output.find("--vfe"), std::string::npos) << d.output;
  // be=rtl runs (minutes of Verilated simulation) when its models are built
  // in; without them it is refused with how to build them.
  if (!navion::stages::available("be", "rtl")) {
    const Result e = navion(common() + " --stage be=rtl");
    EXPECT_NE(e.status, 0);
    EXPECT_NE(
        e.output.find(
            "stage be=rtl: this navion was built without the BE tops' RTL models; reconfigure "
            "with -DNAVION_BE_WINDOW_RTL=ON"),
        std::string::npos)
        << e.output;
  }
}

TEST_F(RunStagesCli, RtlWithoutTheModelsSaysHowToBuildThem) {
  if (navion::stages::available("ft", "rtl")) GTEST_SKIP() << "this build has the RTL stages";
  const Result r = navion(common() + " --vfe rtl");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("reconfigure with -DNAVION_RTL_STAGES=ON"), std::string::npos)
      << r.output;
}

}  // namespace
