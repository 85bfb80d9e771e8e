// verify: the lowered IR passes the verifier and its text is kept (for
// --emit-ir); an instruction used before its definition is an internal
// error naming the top.
#include <llvm/IR/IRBuilder.h>

#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(VerifyPass, KeepsTheLoweredIr) {
  auto f = stateBefore("verify", "loop.cpp", "loop");
  runAlone(*f, "verify");
  EXPECT_TRUE(f->state.has(kFactVerified));
  const std::string& ir = f->state.result.optimizedIr;
  EXPECT_NE(ir.find("define dso_local noundef signext i16 @_Z4loopPKssi("), std::string::npos)
      << ir.substr(0, 200);
  EXPECT_NE(ir.find("@navion.load.i16"), std::string::npos) << "the lowered memory access";
}

TEST(VerifyPass, InvalidIrIsAnInternalError) {
  auto f = stateBefore("verify", "loop.cpp", "loop");
  // An add in the entry block reading the return value of the last block:
  // a use that its definition does not dominate.
  llvm::Function& top = *f->state.top;
  llvm::Instruction* last = nullptr;
  for (llvm::Instruction& i : top.back())
    if (!i.isTerminator() && !i.getType()->isVoidTy()) last = &i;
  ASSERT_NE(last, nullptr);
  llvm::IRBuilder<> b(top.getEntryBlock().getTerminator());
  b.CreateAdd(last, last, "bad");
  try {
    runAlone(*f, "verify");
    FAIL() << "the verifier accepted a use before its definition";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("error: internal: the lowered IR of loop is invalid"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rtlgen::passtest
