// signature: the return type and the three parameters, their names from the
// debug info and types from the mangled name; the wrapper's includes are the
// headers the sources include and clang read (no .c file, nothing under a
// false #if) and the header declaring a type of the signature.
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

TEST(SignaturePass, IncludesHeadersNotAProgramsSources) {
  auto f = stateBefore("signature", "program_top.c", "program_top");
  runAlone(*f, "signature");
  const CppSignature& s = f->state.result.signature;
  EXPECT_TRUE(s.cLinkage) << "a C function";
  std::string all;
  for (const std::string& inc : s.includes) all += inc + "\n";
  EXPECT_NE(all.find("#include <stdint.h>"), std::string::npos) << all;
  EXPECT_EQ(all.find("program.c"), std::string::npos) << "a program's source (with main):\n" << all;
  EXPECT_EQ(all.find("missing.h"), std::string::npos) << "an include under #if 0:\n" << all;
  EXPECT_NE(all.find("program/program_types.h\""), std::string::npos) << all;
  EXPECT_NE(all.find("program/point.h\""), std::string::npos)
      << "the header declaring struct point:\n"
      << all;
}

}  // namespace
}  // namespace rtlgen::passtest
