// inlining-prep: establishes the top function; every other defined function
// is marked always_inline, the top is not.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(InliningPrepPass, TopFoundOthersAlwaysInline) {
  auto f = load("inlining-prep", "calls.cpp", "calls");
  runAlone(*f, "inlining-prep");
  ASSERT_NE(f->state.top, nullptr);
  EXPECT_TRUE(f->state.has(kFactTop));
  EXPECT_EQ(sourceName(f->state.top), "calls");
  EXPECT_FALSE(f->state.top->hasFnAttribute(llvm::Attribute::AlwaysInline));
  int defined = 0, inlined = 0;
  for (llvm::Function& fn : *f->module) {
    if (fn.isDeclaration() || &fn == f->state.top) continue;
    ++defined;
    inlined += fn.hasFnAttribute(llvm::Attribute::AlwaysInline);
  }
  EXPECT_EQ(defined, 2) << "square and sum_of_squares";
  EXPECT_EQ(inlined, defined) << "helpers marked always_inline";
}

TEST(InliningPrepPass, MissingTopIsAnError) {
  auto f = load("inlining-prep", "calls.cpp", "no_such_kernel");
  try {
    runAlone(*f, "inlining-prep");
    FAIL() << "no error for a missing top";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_kernel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rtlgen::passtest
