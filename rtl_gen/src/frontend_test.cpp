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

TEST(Frontend, ParsesInlineIr) {
  llvm::LLVMContext ctx;
  auto m = parseIrText("define i32 @f(i32 %a) {\n  %b = add i32 %a, 1\n  ret i32 %b\n}\n", ctx);
  EXPECT_TRUE(m->getFunction("f"));
  EXPECT_THROW(parseIrText("define i32 @f(", ctx), CompileError);
}

}  // namespace
}  // namespace rtlgen
