// Uses of or/xor/add that demand only bits one operand leaves zero read the
// other operand; uses that demand more keep the merged value.
#include "dead_bit_uses.h"

#include <gtest/gtest.h>

#include <llvm/AsmParser/Parser.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/raw_ostream.h>

namespace rtlgen {
namespace {

// %m merges the top byte of %old with the low 24 bits of %x; a chain of
// eight adds (deeper than instcombine looks) is cut to 24 bits; %t reads the
// top byte of %m (where %lo is zero); %b adds a value whose low 8 bits are
// zero and is cut to 16 bits, which the upper 8 of those 16 reach.
const char* kIr = R"(
define i32 @f(i32 %old, i32 %x, i32 %y) {
  %hi = and i32 %old, -16777216
  %lo = and i32 %x, 16777215
  %m = or i32 %hi, %lo
  %a1 = add nuw nsw i32 %m, %y
  %a2 = add i32 %a1, %y
  %a3 = add i32 %a2, %x
  %a4 = add i32 %a3, %y
  %a5 = add i32 %a4, %x
  %a6 = add i32 %a5, %y
  %a7 = add i32 %a6, %x
  %a8 = add i32 %a7, %y
  %r = and i32 %a8, 16777215
  %t = lshr i32 %m, 24
  %k = and i32 %old, -256
  %b = add i32 %k, %x
  %bm = and i32 %b, 65535
  %s1 = add i32 %r, %t
  %s2 = xor i32 %s1, %bm
  ret i32 %s2
}
)";

llvm::Instruction* named(llvm::Function& f, const char* name) {
  for (llvm::BasicBlock& bb : f)
    for (llvm::Instruction& i : bb)
      if (i.getName() == name) return &i;
  return nullptr;
}

TEST(DeadBitUses, RedirectsOnlyUsesThatDemandNoBitOfTheOtherOperand) {
  llvm::LLVMContext ctx;
  llvm::SMDiagnostic err;
  std::unique_ptr<llvm::Module> m = llvm::parseAssemblyString(kIr, err, ctx);
  ASSERT_TRUE(m) << err.getMessage().str();
  llvm::Function& f = *m->getFunction("f");
  EXPECT_EQ(bypassDeadBitUses(f), 2);
  std::string bad;
  llvm::raw_string_ostream bs(bad);
  EXPECT_FALSE(llvm::verifyFunction(f, &bs)) << bs.str();
  auto* a1 = llvm::cast<llvm::BinaryOperator>(named(f, "a1"));
  EXPECT_EQ(a1->getOperand(0), named(f, "lo")) << "the chain reads the low 24 bits directly";
  EXPECT_FALSE(a1->hasNoUnsignedWrap());
  EXPECT_FALSE(a1->hasNoSignedWrap());
  EXPECT_EQ(named(f, "t")->getOperand(0), named(f, "hi")) << "only the top byte is demanded";
  EXPECT_EQ(named(f, "bm")->getOperand(0), named(f, "b")) << "bits 8..15 of %k reach the result";
  EXPECT_EQ(named(f, "b")->getOperand(0), named(f, "k"));
}

}  // namespace
}  // namespace rtlgen
