// fp-lowering: every double operation becomes a call of the binary64
// library: two multiplies, two adds (a - 0.5 is an add of -0.5), one divide.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(FpLoweringPass, DoubleOperationsBecomeUnitCalls) {
  auto f = stateBefore("fp-lowering", "fp.cpp", "fp");
  const llvm::Function& top = *f->state.top;
  ASSERT_EQ(countOpcode(top, llvm::Instruction::FMul), 2);
  runAlone(*f, "fp-lowering");
  for (unsigned op : {llvm::Instruction::FAdd, llvm::Instruction::FSub, llvm::Instruction::FMul,
                      llvm::Instruction::FDiv})
    EXPECT_EQ(countOpcode(top, op), 0)
        << "floating-point instructions left: " << llvm::Instruction::getOpcodeName(op);
  EXPECT_EQ(countCalls(top, "navion.fp64.mul"), 2);
  EXPECT_EQ(countCalls(top, "navion.fp64.add"), 2);
  EXPECT_EQ(countCalls(top, "navion.fp64.div"), 1);
  EXPECT_TRUE(top.getReturnType()->isDoubleTy()) << "the interface keeps its double";
}

}  // namespace
}  // namespace rtlgen::passtest
