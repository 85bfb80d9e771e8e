// C++ signatures of tops, spelled for the generated rtl:: declarations.
#include "signature.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace rtlgen {
namespace {

TEST(Signature, SplitsTopLevelCommasOnly) {
  std::vector<std::string> p = splitParameterList("(unsigned char const (*) [8], foo<1, 2>*, int)");
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0], "unsigned char const (*) [8]");
  EXPECT_EQ(p[1], "foo<1, 2>*");
  EXPECT_EQ(p[2], "int");
  EXPECT_TRUE(splitParameterList("()").empty());
}

TEST(Signature, FromMangledNameAndDebugInfo) {
  auto c = testing::compileSnippet(
      "#include <cstdint>\nnamespace ns { struct Q { int v; }; }\n"
      "uint32_t top(const uint8_t img[4][8], ns::Q* q, unsigned _BitInt(24) w) { q->v = img[1][2]; "
      "return uint32_t(w); }\n",
      "top");
  const CppSignature& s = c->result.signature;
  EXPECT_EQ(s.name, "top");
  EXPECT_EQ(s.returnType, "uint32_t");
  ASSERT_EQ(s.params.size(), 3u);
  EXPECT_EQ(s.params[0].type, "navion::rtl::id<unsigned char const (*) [8]>");
  EXPECT_EQ(s.params[0].name, "img");
  EXPECT_EQ(s.params[1].type, "navion::rtl::id<ns::Q*>");
  EXPECT_EQ(s.params[2].type, "navion::rtl::id<unsigned _BitInt(24)>");
  ASSERT_FALSE(s.includes.empty());
  EXPECT_EQ(s.includes[0], "#include <cstdint>");
}

TEST(Signature, ExternCFromDebugInfo) {
  auto c = testing::compileSnippet(
      "#include <cstdint>\nextern \"C\" int16_t top(const int16_t* a, int n) { return a[n]; }\n",
      "top");
  const CppSignature& s = c->result.signature;
  EXPECT_EQ(s.returnType, "int16_t");
  ASSERT_EQ(s.params.size(), 2u);
  EXPECT_EQ(s.params[0].type, "navion::rtl::id<int16_t const>*");
  EXPECT_EQ(s.params[1].type, "int");
}

}  // namespace
}  // namespace rtlgen
