// dead-bit-uses, run through the registry on merged_bits.ll: the add chain
// and %t read the operand that holds their demanded bits; %bm keeps %b.
#include <llvm/IR/Verifier.h>
#include <llvm/Support/raw_ostream.h>

#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

llvm::Value* operandOf(llvm::Function& f, const char* name, unsigned i) {
  for (llvm::BasicBlock& bb : f)
    for (llvm::Instruction& inst : bb)
      if (inst.getName() == name) return inst.getOperand(i);
  return nullptr;
}

TEST(DeadBitUsesPass, UsesReadTheOperandHoldingTheirBits) {
  auto f = irState("dead-bit-uses", "merged_bits.ll", "f");
  llvm::Function& top = *f->state.top;
  ASSERT_EQ(operandOf(top, "a1", 0)->getName(), "m");
  runAlone(*f, "dead-bit-uses");
  std::string bad;
  llvm::raw_string_ostream bs(bad);
  EXPECT_FALSE(llvm::verifyFunction(top, &bs)) << bs.str();
  EXPECT_EQ(operandOf(top, "a1", 0)->getName(), "lo") << "the chain reads the low 24 bits";
  EXPECT_EQ(operandOf(top, "t", 0)->getName(), "hi") << "only the top byte is demanded";
  EXPECT_EQ(operandOf(top, "bm", 0)->getName(), "b") << "bits 8..15 of %k reach the result";
  EXPECT_EQ(countInstructions(top), 19) << "no instruction added or removed";
}

}  // namespace
}  // namespace rtlgen::passtest
