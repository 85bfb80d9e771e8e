// Loop flattening: which nests are flattened, the reasons for the others,
// and the marker's error message.
#include "loop_flatten.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileError;
using testing::compileSnippet;

const char* kMarker = "extern \"C\" void navion_loop_flatten_marker();\n";

TEST(LoopFlatten, ConstantInnerBoundIsFlattened) {
  auto c = compileSnippet(
      std::string(kMarker) +
          "int top(const short* a, int rows) {\n  int s = 0;\n  navion_loop_flatten_marker();\n"
          "  for (int r = 0; r < rows; ++r)\n    for (int c = 0; c < 8; ++c) s += a[r * 8 + c] ^ "
          "r;\n"
          "  return s;\n}\n",
      "top");
  ASSERT_EQ(c->result.flattened.size(), 1u);
  const FlattenNote& n = c->result.flattened[0];
  EXPECT_TRUE(n.flattened) << n.reason;
  EXPECT_EQ(n.innerTripCount, 8);
  EXPECT_NE(n.location.find("snippet.cpp:5"), std::string::npos) << n.location;  // the outer for
  EXPECT_NE(c->result.optimizedIr.find("flat.latch"), std::string::npos);
  EXPECT_NE(flattenNoteText(n).find("flattened with its inner loop (8 iterations per row)"),
            std::string::npos);
}

TEST(LoopFlatten, UnmarkedNestIsLeftAlone) {
  auto c = compileSnippet(
      "int top(const short* a, int rows) {\n  int s = 0;\n"
      "  for (int r = 0; r < rows; ++r)\n    for (int c = 0; c < 8; ++c) s += a[r * 8 + c];\n"
      "  return s;\n}\n",
      "top");
  EXPECT_TRUE(c->result.flattened.empty());
  EXPECT_EQ(c->result.optimizedIr.find("flat.latch"), std::string::npos);
}

TEST(LoopFlatten, ThreeDeepNestSaysWhy) {
  auto c = compileSnippet(
      std::string(kMarker) +
          "int top(const short* a, int n) {\n  int s = 0;\n  navion_loop_flatten_marker();\n"
          "  for (int r = 0; r < n; ++r)\n    for (int c = 0; c < 4; ++c)\n"
          "      for (int k = 0; k < n; ++k) s += a[k] * (r + c);\n  return s;\n}\n",
      "top");
  ASSERT_EQ(c->result.flattened.size(), 1u);
  EXPECT_FALSE(c->result.flattened[0].flattened);
  EXPECT_NE(c->result.flattened[0].reason.find("contains another loop"), std::string::npos)
      << c->result.flattened[0].reason;
}

TEST(LoopFlatten, TwoInnerLoopsSayWhy) {
  auto c = compileSnippet(
      std::string(kMarker) +
          "void top(const short* a, short* b, int n) {\n  navion_loop_flatten_marker();\n"
          "  for (int r = 0; r < n; ++r) {\n    for (int c = 0; c < 4; ++c) b[r * 8 + c] = a[c];\n"
          "    for (int c = 4; c < 8; ++c) b[r * 8 + c] = a[c] + 1;\n  }\n}\n",
      "top");
  ASSERT_EQ(c->result.flattened.size(), 1u);
  EXPECT_FALSE(c->result.flattened[0].flattened);
  EXPECT_NE(c->result.flattened[0].reason.find("2 loops one after the other"), std::string::npos)
      << c->result.flattened[0].reason;
}

TEST(LoopFlatten, MarkerWithoutALoopIsAnError) {
  const std::string e =
      compileError(std::string(kMarker) +
                       "int top(int a) {\n  navion_loop_flatten_marker();\n  return a + 1;\n}\n",
                   "top");
  EXPECT_NE(e.find("snippet.cpp:3: error: NAVION_FLATTEN is not followed by a loop"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace rtlgen
