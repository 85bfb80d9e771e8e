// div-by-constant: a / 8, a % 8 (and b / 16u, which instcombine already made
// a shift) leave no divider; c / 3 keeps its sdiv.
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
  EXPECT_EQ(countOpcode(top, llvm::Instruction::SDiv), 1) << "only c / 3 stays a division";
  EXPECT_EQ(countOpcode(top, llvm::Instruction::SRem), 0);
  EXPECT_EQ(countOpcode(top, llvm::Instruction::UDiv), 0);
  // bias = (x >>s 31) >>u 29 for each, and (x + bias) >>s 3 for the quotient.
  EXPECT_EQ(countOpcode(top, llvm::Instruction::AShr) - ashr, 3);
}

}  // namespace
}  // namespace rtlgen::passtest
