#include "frontend.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <llvm/IR/Module.h>

#include "test_support.h"

namespace rtlgen {
namespace {

TEST(Frontend, CommandHasTheHlsFlags) {
  FrontendOptions o;
  o.includeDirs = {"/x"};
  std::vector<std::string> cmd = clangCommand(o, "k.cpp", "k.bc", "");
  for (const char* flag :
       {"-fno-vectorize", "-fno-slp-vectorize", "-fno-unroll-loops", "-fno-builtin",
        "-fno-jump-tables", "-fno-exceptions", "-fno-rtti", "-disable-llvm-passes", "-g",
        "-fstandalone-debug", "-DNAVION_SYNTHESIS=1", "-I/x"}) {
    EXPECT_NE(std::find(cmd.begin(), cmd.end(), flag), cmd.end()) << flag;
  }
}

TEST(Frontend, ProducesIrWithDebugLocations) {
  llvm::LLVMContext ctx;
  FrontendOptions o;
  o.sources = {testing::writeSnippet("int top(int a) { return a + 1; }\n")};
  std::unique_ptr<llvm::Module> m = compileToIr(o, ctx);
  ASSERT_TRUE(m);
  llvm::Function* f = m->getFunction("_Z3topi");
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->getSubprogram());
}

TEST(Frontend, ClangErrorsKeepTheirLocation) {
  llvm::LLVMContext ctx;
  FrontendOptions o;
  o.sources = {testing::writeSnippet("int top(int a) {\n  return a +;\n}\n")};
  try {
    compileToIr(o, ctx);
    FAIL() << "no error";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("snippet.cpp:2:"), std::string::npos) << e.what();
  }
}

TEST(Frontend, CSourcesCompileAsC17) {
  llvm::LLVMContext ctx;
  FrontendOptions o;
  // A K&R definition, a repeated tentative definition and `register`: C, not C++.
  o.sources = {testing::writeSnippet(
      "int g;\nint g;\nint top(a, b) int a; int b; { register int r = a + b + g; return r; }\n",
      "k_and_r.c")};
  std::unique_ptr<llvm::Module> m = compileToIr(o, ctx);
  EXPECT_TRUE(m->getFunction("top")) << "an unmangled C function";
  const std::vector<std::string> cmd = clangCommand(o, "k.c", "k.bc", "");
  EXPECT_NE(std::find(cmd.begin(), cmd.end(), "-std=c17"), cmd.end());
  EXPECT_EQ(std::find(cmd.begin(), cmd.end(), "-std=c++20"), cmd.end());
}

TEST(Frontend, ClangArgumentsReachClangBeforeTheOutput) {
  llvm::LLVMContext ctx;
  FrontendOptions o;
  o.extraArgs = {"-DSCALE=3", "-Werror=unused-variable"};
  o.sources = {testing::writeSnippet("int top(int a) { return a * SCALE; }\n", "scaled.cpp")};
  EXPECT_TRUE(compileToIr(o, ctx)->getFunction("_Z3topi"));
  const std::vector<std::string> cmd = clangCommand(o, "k.cpp", "k.bc", "");
  const auto arg = std::find(cmd.begin(), cmd.end(), "-DSCALE=3");
  const auto output = std::find(cmd.begin(), cmd.end(), "-o");
  ASSERT_NE(arg, cmd.end());
  EXPECT_LT(arg, output) << "the output options come last";
  o.sources = {testing::writeSnippet("int top(int a) { int unused; return a; }\n", "unused.cpp")};
  EXPECT_THROW(compileToIr(o, ctx), CompileError) << "-Werror=unused-variable was not passed";
}

TEST(Frontend, ParsesInlineIr) {
  llvm::LLVMContext ctx;
  auto m = parseIrText("define i32 @f(i32 %a) {\n  %b = add i32 %a, 1\n  ret i32 %b\n}\n", ctx);
  EXPECT_TRUE(m->getFunction("f"));
  EXPECT_THROW(parseIrText("define i32 @f(", ctx), CompileError);
}

}  // namespace
}  // namespace rtlgen
