// exit(), _Exit, quick_exit and abort() in a kernel: operations that set the
// exit_kind / exit_status ports; kernels without them have no such ports.
#include "kernel_exit.h"

#include <gtest/gtest.h>

#include <string>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileError;
using testing::compileSnippet;

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(KernelExit, EachCallSetsTheKindAndStatus) {
  auto c = compileSnippet(
      "#include <cstdlib>\n"
      "int top(int a, int b) {\n"
      "  if (a == 1) std::exit(b);\n"
      "  if (a == 2) std::_Exit(7);\n"
      "  if (a == 3) std::quick_exit(-1);\n"
      "  if (a == 4) std::abort();\n"
      "  return a + b;\n}\n",
      "top");
  const VerilogModule& v = c->result.verilog;
  EXPECT_TRUE(v.interface.exits);
  EXPECT_NE(v.text.find("output wire [1:0] exit_kind"), std::string::npos) << v.text;
  EXPECT_NE(v.text.find("output wire [31:0] exit_status"), std::string::npos);
  EXPECT_EQ(countOf(v.text, "exit_kind_q <= 2'd1;"), 3) << v.text;
  EXPECT_EQ(countOf(v.text, "exit_kind_q <= 2'd2;"), 1);
  EXPECT_EQ(countOf(v.text, "exit_kind_q <= 2'd0;"), 1) << "cleared at start";
  EXPECT_NE(v.text.find("exit_status_q <= b_q;"), std::string::npos) << "a run-time status";
  EXPECT_NE(v.text.find("exit_status_q <= 32'hffffffff;"), std::string::npos);
  EXPECT_NE(c->result.wrapper.source.find("throw navion::kernel_exit"), std::string::npos);
  EXPECT_NE(c->result.wrapper.header.find("navion/kernel_exit.h"), std::string::npos);
}

TEST(KernelExit, KernelsWithoutExitHaveNoPorts) {
  auto c = compileSnippet("int top(int a) { return a + 1; }\n", "top");
  EXPECT_FALSE(c->result.verilog.interface.exits);
  EXPECT_EQ(c->result.verilog.text.find("exit_kind"), std::string::npos);
  EXPECT_EQ(c->result.wrapper.source.find("kernel_exit"), std::string::npos);
}

TEST(KernelExit, ASubmoduleThatMayExitIsAnErrorAtItsCall) {
  const std::string e = compileError(
      "#include <cstdlib>\n"
      "__attribute__((noinline, annotate(\"navion.no_inline\"))) int check(int a) {\n"
      "  if (a < 0) std::exit(3);\n  return a;\n}\n"
      "int top(int a) {\n  return check(a) + 1;\n}\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:7: error: the call to check may end the kernel on exit() or "
                   "abort()"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace rtlgen
