// div-by-constant: a / 8, a % 8 (and b / 16u, which instcombine already made
// a shift) become shifts; c / 3 a multiply-high: no divider is left.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(DivByConstantPass, PowersOfTwoBecomeShifts) {
  auto f = stateBefore("div-by-constant", "div.cpp", "div");
  const llvm::Function& top = *f->state.top;
  ASSERT_EQ(countOpcode(top, llvm::Instruction::SDiv), 2) << "a / 8 and c / 3 before";
  ASSERT_EQ(countOpcode(top, llvm::Instruction::SRem), 1);
  const int ashr = countOpcode(top, llvm::Instruction::AShr);
  runAlone(*f, "div-by-constant");
  EXPECT_EQ(countOpcode(top, llvm::Instruction::SDiv), 0) << "c / 3 is a multiply now";
  EXPECT_EQ(countOpcode(top, llvm::Instruction::SRem), 0);
  EXPECT_EQ(countOpcode(top, llvm::Instruction::UDiv), 0);
  // bias = (x >>s 31) >>u 29 for each, and (x + bias) >>s 3 for the quotient.
  EXPECT_EQ(countOpcode(top, llvm::Instruction::AShr) - ashr, 3);
  // |c| * ceil(2^33 / 3) in 65 bits (c may be negative: 32 significant bits).
  int wide = 0;
  for (const llvm::BasicBlock& bb : top)
    for (const llvm::Instruction& i : bb)
      wide += i.getOpcode() == llvm::Instruction::Mul && i.getType()->getIntegerBitWidth() == 65;
  EXPECT_EQ(wide, 1) << "the 65-bit multiply-high of c / 3";
}

}  // namespace
}  // namespace rtlgen::passtest
