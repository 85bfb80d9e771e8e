// Uses of or/xor/add that demand only bits one operand leaves zero read the
// other operand; uses that demand more keep the merged value.
#include "dead_bit_uses.h"

#include <gtest/gtest.h>

#include <llvm/IRReader/IRReader.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/SourceMgr.h>
#include <llvm/Support/raw_ostream.h>

namespace rtlgen {
namespace {

// The input (rtl_gen/tests/passes/dead-bit-uses/merged_bits.ll): %m merges
// the top byte of %old with the low 24 bits of %x; a chain of eight adds is
// cut to 24 bits; %t reads the top byte of %m; %b is cut to 16 bits.
const char* const kIrFile = RTL_GEN_PASS_INPUTS "/dead-bit-uses/merged_bits.ll";

llvm::Instruction* named(llvm::Function& f, const char* name) {
  for (llvm::BasicBlock& bb : f)
    for (llvm::Instruction& i : bb)
      if (i.getName() == name) return &i;
  return nullptr;
}

TEST(DeadBitUses, RedirectsOnlyUsesThatDemandNoBitOfTheOtherOperand) {
  llvm::LLVMContext ctx;
  llvm::SMDiagnostic err;
  std::unique_ptr<llvm::Module> m = llvm::parseIRFile(kIrFile, err, ctx);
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
