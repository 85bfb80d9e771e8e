// dataflow-region: a NAVION_DATAFLOW top compiled with its processes (the
// processes first, each on its own, then the region as structure): the
// module instantiates each process and a navion_fifo per stream, and the
// checks that need both ends of a stream reject what would deadlock or
// break single-producer/single-consumer, with the file:line of the call.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

KernelResult compileRegion(const std::string& top) {
  auto f = load("dataflow-region", "regions.cpp", top);
  return compileModule(*f->module, f->options);
}

TEST(DataflowRegionPass, ProcessesAndTheirFifo) {
  auto f = load("dataflow-region", "regions.cpp", "region_ok");
  KernelResult r = compileModule(*f->module, f->options);
  EXPECT_TRUE(r.region);
  ASSERT_EQ(r.children.size(), 2u);
  EXPECT_EQ(r.children[0].verilog.interface.moduleName, "m_src");
  EXPECT_EQ(r.children[1].verilog.interface.moduleName, "m_sink");
  EXPECT_EQ(r.regionStats.processes, 2);
  EXPECT_EQ(r.regionStats.fifos, 1);
  EXPECT_EQ(r.regionStats.fifoBits, 2u * 16u);
  const std::string& v = r.verilog.text;
  EXPECT_NE(v.find("module m_src ("), std::string::npos);
  EXPECT_NE(v.find("module m_sink ("), std::string::npos);
  EXPECT_NE(v.find("navion_fifo #(.W(16), .DEPTH(2)) u_fifo_s"), std::string::npos) << v;
  EXPECT_NE(v.find("m_src u_src ("), std::string::npos);
  EXPECT_NE(v.find("m_sink u_sink ("), std::string::npos);
  ASSERT_EQ(r.verilog.interface.memoryPorts.size(), 2u) << "in and out, passed through";
  ASSERT_EQ(r.verilog.interface.leaves.size(), 2u);
  EXPECT_EQ(r.verilog.interface.leaves[0].path, "src");
  ASSERT_EQ(r.verilog.interface.leaves[0].waits.size(), 1u);
  EXPECT_EQ(r.verilog.interface.leaves[0].waits[0].channel, "s");
  EXPECT_FALSE(r.verilog.interface.leaves[0].waits[0].read);
  EXPECT_TRUE(r.facts.count(kFactWrapper));
  // One report: the region's figures and each process's own.
  const std::string report = reportJson(r, f->options, 0);
  EXPECT_NE(report.find("\"processes\": 2"), std::string::npos) << report;
  EXPECT_NE(report.find("\"submodules\""), std::string::npos);
  EXPECT_NE(report.find("\"module\": \"m_src\""), std::string::npos);
  EXPECT_NE(report.find("\"module\": \"m_sink\""), std::string::npos);
}

void expectError(const std::string& top, const std::string& text) {
  try {
    compileRegion(top);
    FAIL() << top << " was accepted";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(DataflowRegionPass, RejectsAReadPastTheEnd) {
  expectError("region_short", "regions.cpp:34: error: sink reads 32 elements of stream 's'");
  expectError("region_short",
              "regions.cpp:32) but src16 writes 16: the read past the end would wait forever");
}

TEST(DataflowRegionPass, RejectsMoreLeftOverThanTheDepth) {
  expectError("region_left_over", "the 24 left over do not fit its depth of 2");
}

TEST(DataflowRegionPass, RejectsTwoReaders) {
  expectError("region_two_readers", "regions.cpp:51: error: stream 's' (declared at");
  expectError("region_two_readers", "has a second reader, sink_1 (the first is sink)");
}

TEST(DataflowRegionPass, RejectsAParameterGivenToTwoProcesses) {
  expectError("region_shared_param",
              "parameter 'in' of the dataflow region region_shared_param is "
              "passed to two processes (src at");
}

TEST(DataflowRegionPass, RejectsAStreamWithNoWriter) {
  expectError("region_no_writer", "is read by sink but written by no process");
}

TEST(DataflowRegionPass, SubmoduleCallRejectsAPointerIntoAnArray) {
  expectError("call_middle", "hands over a pointer into the middle of");
}

}  // namespace
}  // namespace rtlgen::passtest
