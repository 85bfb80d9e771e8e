// The emitted module: interface ports and their widths, literals, units.
#include "verilog_emitter.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileError;
using testing::compileSnippet;

bool has(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(VerilogEmitter, Literals) {
  EXPECT_EQ(verilogLiteral(llvm::APInt(1, 1)), "1'b1");
  EXPECT_EQ(verilogLiteral(llvm::APInt(13, -1, true)), "13'h1fff");
  EXPECT_EQ(verilogLiteral(llvm::APInt(130, 5)), "130'h5");
}

TEST(VerilogEmitter, PortsFollowTheSignature) {
  auto c = compileSnippet(
      "unsigned short top(const unsigned char* in, int* out, unsigned _BitInt(13) k, bool f) {\n"
      "  out[k] = in[k] + f; return (unsigned short)(in[0] * 3); }\n",
      "top");
  const std::string& v = c->result.verilog.text;
  EXPECT_TRUE(has(v, "module m ("));
  EXPECT_TRUE(has(v, "input  wire start"));
  EXPECT_TRUE(has(v, "output wire done"));
  EXPECT_TRUE(has(v, "output wire idle"));
  EXPECT_TRUE(has(v, "input  wire [12:0] k"));
  EXPECT_TRUE(has(v, "input  wire f"));
  EXPECT_TRUE(has(v, "output wire [15:0] return_value"));
  EXPECT_TRUE(has(v, "output reg  [31:0] in_addr"));
  EXPECT_TRUE(has(v, "input  wire [7:0] in_rdata"));
  EXPECT_FALSE(has(v, "in_wdata"));  // read-only parameter
  EXPECT_TRUE(has(v, "output reg  [31:0] out_wdata"));
  EXPECT_FALSE(has(v, "out_rdata"));  // write-only parameter
  const ModuleInterface& itf = c->result.verilog.interface;
  ASSERT_EQ(itf.scalars.size(), 2u);
  EXPECT_EQ(itf.scalars[0].width, 13u);
  EXPECT_EQ(itf.scalars[1].width, 1u);
  EXPECT_EQ(itf.returnWidth, 16u);
  EXPECT_EQ(itf.memoryPorts.size(), 2u);
}

TEST(VerilogEmitter, InstantiatesLibraryUnits) {
  auto c = compileSnippet("long top(long a, long b) { return a * b + a / b; }\n", "top");
  const std::vector<std::string>& libs = c->result.verilog.libraryModules;
  EXPECT_NE(std::find(libs.begin(), libs.end(), "navion_mul"), libs.end());
  EXPECT_NE(std::find(libs.begin(), libs.end(), "navion_div"), libs.end());
  EXPECT_TRUE(has(c->result.verilog.text, "navion_div #(.W(64), .SIGNED(1))"));
}

TEST(VerilogEmitter, CountsStatesOfTheFsm) {
  auto c = compileSnippet("int top(int a) { return a + 1; }\n", "top");
  // idle, one state for the body, done
  EXPECT_EQ(c->result.verilog.stats.states, 3);
}

// One caller array passed as two array parameters of a sub-module would put
// both of the callee's ports on the array's single port in the same states.
TEST(VerilogEmitter, OneArrayAsTwoSubmoduleParametersIsAnErrorAtTheCall) {
  const std::string e = compileError(
      "__attribute__((noinline, annotate(\"navion.no_inline\"))) void add1(const int in[8], "
      "int out[8]) {\n"
      "  for (int i = 0; i < 8; ++i) out[i] = in[i] + 1;\n}\n"
      "void top(int a[8], int b[8]) {\n  add1(a, b);\n  add1(b, b);\n}\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:6: error: the call to add1 passes one array as parameters 1 and "
                   "2"),
            std::string::npos)
      << e;
}

// A sub-module's double result comes back as its 64 bits on return_value.
TEST(VerilogEmitter, SubmoduleReturnsADouble) {
  auto c = compileSnippet(
      "__attribute__((noinline, annotate(\"navion.no_inline\"))) double half(double x) {\n"
      "  return x * 0.5;\n}\n"
      "double top_half(double a, double* out) {\n  *out = half(a) + 1.0;\n  return 0.0;\n}\n"
      "void top(double a, double* out) { top_half(a, out); }\n",
      "top");
  const std::string& v = c->result.verilog.text;
  EXPECT_NE(v.find("wire [63:0] call_half_ret;"), std::string::npos) << v;
  EXPECT_NE(v.find(".return_value(call_half_ret)"), std::string::npos) << v;
}

// Each module is compiled from its own copy of the IR: a written global used
// by a sub-module and by its caller would be two memories.
TEST(VerilogEmitter, AWrittenGlobalOfASubmoduleAndItsCallerIsAnError) {
  const std::string e = compileError(
      "static int g_count[4];\n"
      "__attribute__((noinline, annotate(\"navion.no_inline\"))) int bump(int i) {\n"
      "  g_count[i & 3] += 1;\n  return g_count[i & 3];\n}\n"
      "int top(int i) {\n  if (i < 0) { g_count[0] = 0; return 0; }\n  return bump(i);\n}\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:3: error: the global 'g_count' is used by the NAVION_NO_INLINE "
                   "function bump and by its caller top"),
            std::string::npos)
      << e;
  // A table only read is copied into the module that reads it.
  EXPECT_EQ(compileError("static const int k_t[4] = {1, 2, 3, 4};\n"
                         "__attribute__((noinline, annotate(\"navion.no_inline\"))) int get(int "
                         "i) {\n  return k_t[i & 3];\n}\n"
                         "int top(int i) { return get(i) + k_t[(i + 1) & 3]; }\n",
                         "top"),
            "");
}

}  // namespace
}  // namespace rtlgen
