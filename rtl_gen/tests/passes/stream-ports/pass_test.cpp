// stream-ports: the navion::stream parameters of a function, their
// direction, width and elements per call (when static), and the errors for a
// stream read and written by one function and for a stream declared outside
// a dataflow region.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(StreamPortsPass, DirectionWidthAndStaticCounts) {
  auto f = stateBefore("stream-ports", "stream_params.cpp", "stream_params");
  runAlone(*f, "stream-ports");
  ASSERT_TRUE(f->state.has(kFactStreams));
  const std::vector<StreamPort>& p = f->state.result.streams;
  ASSERT_EQ(p.size(), 2u) << "the unused stream parameter has no port";
  EXPECT_EQ(p[0].sourceName, "in");
  EXPECT_EQ(p[0].argIndex, 0);
  EXPECT_EQ(p[0].dir, StreamDir::In);
  EXPECT_EQ(p[0].bits, 16u);
  ASSERT_TRUE(p[0].count.has_value());
  EXPECT_EQ(*p[0].count, 16u);
  EXPECT_NE(p[0].location.find("stream_params.cpp:12"), std::string::npos) << p[0].location;
  EXPECT_EQ(p[1].sourceName, "out");
  EXPECT_EQ(p[1].dir, StreamDir::Out);
  EXPECT_EQ(p[1].bits, 32u);
  EXPECT_FALSE(p[1].count.has_value()) << "a conditional write has no static count";
}

void expectError(const std::string& top, const std::string& text) {
  auto f = stateBefore("stream-ports", "stream_params.cpp", top);
  try {
    runAlone(*f, "stream-ports");
    FAIL() << top << " was accepted";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(StreamPortsPass, RejectsAStreamReadAndWrittenByOneFunction) {
  expectError("stream_both",
              "stream_params.cpp:18: error: stream_both both reads and writes stream 's'");
}

TEST(StreamPortsPass, RejectsALocalStreamOutsideADataflowRegion) {
  expectError("stream_local",
              "stream_params.cpp:22: error: a navion::stream declared in stream_local");
}

}  // namespace
}  // namespace rtlgen::passtest
