#include "div_by_constant.h"

#include <vector>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>

namespace rtlgen {

int lowerDivisionsByPowersOfTwo(llvm::Function& top) {
  std::vector<llvm::BinaryOperator*> work;
  for (llvm::Instruction& inst : llvm::instructions(top)) {
    auto* bo = llvm::dyn_cast<llvm::BinaryOperator>(&inst);
    if (!bo || !bo->getType()->isIntegerTy()) continue;
    auto op = bo->getOpcode();
    if (op != llvm::Instruction::SDiv && op != llvm::Instruction::UDiv &&
        op != llvm::Instruction::SRem && op != llvm::Instruction::URem)
      continue;
    auto* c = llvm::dyn_cast<llvm::ConstantInt>(bo->getOperand(1));
    if (!c || !c->getValue().isPowerOf2()) continue;
    bool isSigned = op == llvm::Instruction::SDiv || op == llvm::Instruction::SRem;
    if (isSigned && c->getValue().isNegative())
      continue;  // 2^(W-1) is negative as a signed divisor
    work.push_back(bo);
  }
  for (llvm::BinaryOperator* bo : work) {
    llvm::IRBuilder<> b(bo);
    llvm::Value* x = bo->getOperand(0);
    llvm::Type* t = bo->getType();
    const unsigned w = t->getIntegerBitWidth();
    const unsigned k = llvm::cast<llvm::ConstantInt>(bo->getOperand(1))->getValue().logBase2();
    llvm::Value* r = nullptr;
    switch (bo->getOpcode()) {
      case llvm::Instruction::UDiv:
        r = k ? b.CreateLShr(x, llvm::ConstantInt::get(t, k)) : x;
        break;
      case llvm::Instruction::URem:
        r = b.CreateAnd(x, llvm::ConstantInt::get(t, llvm::APInt::getLowBitsSet(w, k)));
        break;
      default: {
        if (k == 0) {
          r = bo->getOpcode() == llvm::Instruction::SDiv ? x : llvm::ConstantInt::get(t, 0);
          break;
        }
        llvm::Value* sign = b.CreateAShr(x, llvm::ConstantInt::get(t, w - 1));
        llvm::Value* bias = b.CreateLShr(sign, llvm::ConstantInt::get(t, w - k));
        llvm::Value* biased = b.CreateAdd(x, bias);
        if (bo->getOpcode() == llvm::Instruction::SDiv) {
          r = b.CreateAShr(biased, llvm::ConstantInt::get(t, k));
        } else {
          r = b.CreateSub(x, b.CreateAnd(biased, llvm::ConstantInt::get(
                                                     t, llvm::APInt::getHighBitsSet(w, w - k))));
        }
      }
    }
    bo->replaceAllUsesWith(r);
    bo->eraseFromParent();
  }
  return int(work.size());
}

}  // namespace rtlgen
