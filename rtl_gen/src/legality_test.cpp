// Rejected constructs are reported as "file:line: error: <sentence>".
#include "legality.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileError;

TEST(Legality, RecursionNamesTheFunctionAndLine) {
  std::string e = compileError(
      "int fact(int n) {\n"
      "  return n <= 1 ? 1 : n * fact(n - 1);\n"
      "}\n"
      "int top(int n) { return fact(n); }\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:2: error: recursion in fact is not synthesizable"),
            std::string::npos)
      << e;
}

TEST(Legality, FunctionPointer) {
  std::string e = compileError(
      "int a(int x) { return x + 1; }\nint b(int x) { return x - 1; }\n"
      "int top(int s, int x) {\n  int (*f)(int) = s ? a : b;\n  volatile int k = 0; (void)k;\n"
      "  return f(x);\n}\n",
      "top");
  EXPECT_NE(e.find(": error: "), std::string::npos) << e;
  EXPECT_NE(e.find("function pointer"), std::string::npos) << e;
}

TEST(Legality, HeapAllocation) {
  std::string e = compileError(
      "int top(int n) {\n  int* p = new int[8];\n  p[n & 7] = n;\n  int r = p[0];\n  delete[] p;\n "
      " return r;\n}\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:2: error: heap allocation"), std::string::npos) << e;
}

TEST(Legality, FloatArithmeticIsRejectedInFavourOfDouble) {
  std::string e = compileError("float top(float a, float b) {\n  return a * b + 1.0f;\n}\n", "top");
  EXPECT_NE(e.find("snippet.cpp:2: error: floating-point arithmetic on float"), std::string::npos)
      << e;
  EXPECT_NE(e.find("compute in double"), std::string::npos) << e;
}

TEST(Legality, FusedMultiplyAddIsRejected) {
  std::string e = compileError(
      "#include <cmath>\ndouble top(double a, double b, double c) {\n  return std::fma(a, b, "
      "c);\n}\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:3: error: a fused multiply-add (fma) has no operator"),
            std::string::npos)
      << e;
}

TEST(Legality, ExternalCall) {
  std::string e = compileError(
      "#include <cstdio>\nint top(int n) {\n  std::printf(\"%d\", n);\n  return n;\n}\n", "top");
  EXPECT_NE(e.find("snippet.cpp:3: error: the call to 'printf'"), std::string::npos) << e;
}

TEST(Legality, VariableLengthArray) {
  std::string e = compileError(
      "int top(int n, const int* in) {\n  int buf[n];\n  for (int i = 0; i < n; ++i) buf[i] = "
      "in[i];\n"
      "  int s = 0;\n  for (int i = n - 1; i >= 0; --i) s = s * 3 + buf[i];\n  return s;\n}\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:2: error: a variable-length array"), std::string::npos) << e;
}

TEST(Legality, ExceptionsAreRejectedByTheFrontEnd) {
  std::string e = compileError("int top(int n) {\n  if (n < 0) throw 1;\n  return n;\n}\n", "top");
  EXPECT_NE(e.find("snippet.cpp:2"), std::string::npos) << e;
  EXPECT_NE(e.find("error"), std::string::npos) << e;
}

TEST(Legality, PointerIntoTwoArraysIsSplitPerArray) {
  EXPECT_EQ(
      compileError(
          "int top(int s, int* a, int* b, int i) {\n  int* p = s ? a : b;\n  return p[i];\n}\n",
          "top"),
      "");
}

TEST(Legality, PointerChangingArrayAcrossIterations) {
  std::string e = compileError(
      "int top(int n, int* a, int* b) {\n  int* p = a;\n  int s = 0;\n  for (int i = 0; i < n; "
      "++i) {\n    s += p[(i * 3) & 7];\n    p = (s & 1) ? b : a;\n  }\n  return s;\n}\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:6: error: this pointer may point into 'a' or 'b'"),
            std::string::npos)
      << e;
}

TEST(Legality, MissingTop) {
  std::string e = compileError("int f(int n) { return n; }\n", "top");
  EXPECT_NE(e.find("the top function 'top' is not defined"), std::string::npos) << e;
}

TEST(Legality, AcceptsInlinedHelpers) {
  EXPECT_EQ(
      compileError(
          "static int twice(int x) { return 2 * x; }\nint top(int n) { return twice(n) + 1; }\n",
          "top"),
      "");
}

}  // namespace
}  // namespace rtlgen
