// The emitted module: interface ports and their widths, literals, units.
#include "verilog_emitter.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace rtlgen {
namespace {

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

}  // namespace
}  // namespace rtlgen
