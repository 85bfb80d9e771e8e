// verilog: the module has the kernel's ports at their widths (two 16-bit
// inputs, a 32-bit return value) and the schedule's states plus idle and done.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(VerilogPass, PortsAndStates) {
  KernelOptions o;
  o.name = "adder_m";
  auto f = stateBefore("verilog", "adder.cpp", "adder", o);
  runAlone(*f, "verilog");
  const VerilogModule& v = f->state.result.verilog;
  EXPECT_NE(v.text.find("module adder_m ("), std::string::npos);
  EXPECT_NE(v.text.find("input  wire [15:0] a,"), std::string::npos);
  EXPECT_NE(v.text.find("input  wire [15:0] b,"), std::string::npos);
  EXPECT_NE(v.text.find("output wire [31:0] return_value"), std::string::npos);
  EXPECT_EQ(v.stats.states, f->state.result.schedule.totalStates() + 2);
  EXPECT_EQ(v.interface.states, v.stats.states);
  EXPECT_EQ(v.interface.scalars.size(), 2u);
  EXPECT_EQ(v.interface.returnWidth, 32u);
  EXPECT_EQ(v.stats.multipliers, 0);
  EXPECT_NE(v.text.find("endmodule"), std::string::npos);
}

}  // namespace
}  // namespace rtlgen::passtest
