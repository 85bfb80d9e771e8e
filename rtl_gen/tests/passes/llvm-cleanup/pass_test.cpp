// llvm-cleanup: after memory lowering the address arithmetic of the old
// loads and stores is dead (accesses carry a word index): no getelementptr
// and no alloca is left, and the instruction count drops.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(LlvmCleanupPass, DeadAddressArithmeticRemoved) {
  auto f = stateBefore("llvm-cleanup", "arrays.cpp", "arrays");
  const llvm::Function& top = *f->state.top;
  ASSERT_GT(countOpcode(top, llvm::Instruction::GetElementPtr), 0);
  const int before = countInstructions(top);
  const int accesses = countCalls(top, "navion.load") + countCalls(top, "navion.store");
  runAlone(*f, "llvm-cleanup");
  EXPECT_EQ(countOpcode(top, llvm::Instruction::GetElementPtr), 0) << "getelementptr left";
  EXPECT_EQ(countOpcode(top, llvm::Instruction::Alloca), 0) << "alloca left";
  EXPECT_LT(countInstructions(top), before);
  EXPECT_EQ(countCalls(top, "navion.load") + countCalls(top, "navion.store"), accesses)
      << "memory accesses kept";
}

}  // namespace
}  // namespace rtlgen::passtest
