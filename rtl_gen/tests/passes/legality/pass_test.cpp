// legality: a variable-length array is rejected with the snippet's file and
// line; plain integer code passes unchanged.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(LegalityPass, VariableLengthArrayNamesFileAndLine) {
  auto f = stateBefore("legality", "vla.cpp", "vla");
  try {
    runAlone(*f, "legality");
    FAIL() << "a variable-length array passed legality";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("vla.cpp:6: error: a variable-length array in vla"),
              std::string::npos)
        << e.what();
  }
}

TEST(LegalityPass, IntegerKernelPasses) {
  auto f = stateBefore("legality", "ok.cpp", "ok");
  const int before = countInstructions(*f->state.top);
  EXPECT_NO_THROW(runAlone(*f, "legality"));
  EXPECT_EQ(countInstructions(*f->state.top), before);
}

}  // namespace
}  // namespace rtlgen::passtest
