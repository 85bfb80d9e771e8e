// mul-by-constant: a * 10 = (a << 1) + (a << 3), b * 7 = (b << 3) - b; a * b
// stays a multiplier. With --keep-const-mul nothing changes.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(MulByConstantPass, ConstantMultipliesBecomeShiftsAndAdds) {
  auto f = stateBefore("mul-by-constant", "mul.cpp", "mul");
  const llvm::Function& top = *f->state.top;
  ASSERT_EQ(countOpcode(top, llvm::Instruction::Mul), 3);
  runAlone(*f, "mul-by-constant");
  EXPECT_EQ(countOpcode(top, llvm::Instruction::Mul), 1) << "multipliers left (a * b)";
  EXPECT_EQ(countOpcode(top, llvm::Instruction::Shl), 3) << "shifts: a << 1, a << 3, b << 3";
}

TEST(MulByConstantPass, KeepConstMulLeavesMultipliers) {
  KernelOptions o;
  o.lowerConstantMultiplies = false;
  auto f = stateBefore("mul-by-constant", "mul.cpp", "mul", o);
  runAlone(*f, "mul-by-constant");
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Mul), 3);
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Shl), 0);
}

}  // namespace
}  // namespace rtlgen::passtest
