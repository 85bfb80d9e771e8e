// signature: the return type and the three parameters, their names from the
// debug info and types from the mangled name.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(SignaturePass, ReturnTypeAndParameters) {
  auto f = stateBefore("signature", "sig.cpp", "sig");
  runAlone(*f, "signature");
  const CppSignature& s = f->state.result.signature;
  EXPECT_EQ(s.name, "sig");
  EXPECT_EQ(s.returnType, "int64_t");
  ASSERT_EQ(s.params.size(), 3u);
  EXPECT_EQ(s.params[0].name, "gain");
  EXPECT_EQ(s.params[1].name, "samples");
  EXPECT_EQ(s.params[2].name, "out");
  EXPECT_NE(s.params[0].type.find("int"), std::string::npos) << s.params[0].type;
  EXPECT_NE(s.params[1].type.find("short const*"), std::string::npos) << s.params[1].type;
  EXPECT_NE(s.params[2].type.find("int (&) [8]"), std::string::npos) << s.params[2].type;
}

}  // namespace
}  // namespace rtlgen::passtest
