#include "div_by_constant.h"

#include <vector>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/Support/KnownBits.h>

namespace rtlgen {
namespace {

// floor(x / d) for an unsigned x of `bits` significant bits (the rest zero)
// and a constant d > 1, not a power of two: with L = ceil(log2 d) and
// m = ceil(2^(bits+L) / d) < 2^(bits+1), m * d - 2^(bits+L) < d <= 2^L, so
// x * m / 2^(bits+L) and x / d have the same floor for every x < 2^bits.
llvm::Value* unsignedQuotient(llvm::IRBuilder<>& b, llvm::Value* x, const llvm::APInt& d,
                              unsigned bits) {
  const unsigned w = x->getType()->getIntegerBitWidth();
  const unsigned l = d.ceilLogBase2();
  const unsigned wide = 2 * bits + 1;
  llvm::APInt m = llvm::APInt::getOneBitSet(bits + l + 1, bits + l);
  llvm::APInt q, r;
  llvm::APInt::udivrem(m, d.zext(bits + l + 1), q, r);
  if (!r.isZero()) ++q;  // ceil
  llvm::Type* t = llvm::Type::getIntNTy(b.getContext(), std::max(wide, w));
  llvm::Value* xw = b.CreateZExt(x, t);
  llvm::Value* p = b.CreateMul(
      xw, llvm::ConstantInt::get(t, q.zextOrTrunc(t->getIntegerBitWidth())), "", /*HasNUW=*/true);
  return b.CreateTrunc(b.CreateLShr(p, llvm::ConstantInt::get(t, bits + l)), x->getType());
}

// Bits of `x` that may be set, from its known leading zeros (at least 1).
unsigned significantBits(llvm::Value* x, const llvm::DataLayout& dl) {
  const unsigned w = x->getType()->getIntegerBitWidth();
  const unsigned lz = llvm::computeKnownBits(x, dl).countMinLeadingZeros();
  return std::max(1u, w - std::min(lz, w));
}

}  // namespace

int lowerDivisionsByConstants(llvm::Function& top) {
  std::vector<llvm::BinaryOperator*> work;
  for (llvm::Instruction& inst : llvm::instructions(top)) {
    auto* bo = llvm::dyn_cast<llvm::BinaryOperator>(&inst);
    if (!bo || !bo->getType()->isIntegerTy() || bo->getType()->getIntegerBitWidth() > 64) continue;
    auto op = bo->getOpcode();
    if (op != llvm::Instruction::SDiv && op != llvm::Instruction::UDiv &&
        op != llvm::Instruction::SRem && op != llvm::Instruction::URem)
      continue;
    auto* c = llvm::dyn_cast<llvm::ConstantInt>(bo->getOperand(1));
    if (!c || c->isZero()) continue;
    const bool isSigned = op == llvm::Instruction::SDiv || op == llvm::Instruction::SRem;
    const llvm::APInt d = isSigned ? c->getValue().abs() : c->getValue();
    if (d.isPowerOf2() || (isSigned && c->getValue().isMinSignedValue())) continue;
    work.push_back(bo);
  }
  const llvm::DataLayout& dl = top.getParent()->getDataLayout();
  for (llvm::BinaryOperator* bo : work) {
    llvm::IRBuilder<> b(bo);
    llvm::Value* x = bo->getOperand(0);
    llvm::Type* t = bo->getType();
    const llvm::APInt c = llvm::cast<llvm::ConstantInt>(bo->getOperand(1))->getValue();
    const auto op = bo->getOpcode();
    llvm::Value* r = nullptr;
    if (op == llvm::Instruction::UDiv || op == llvm::Instruction::URem) {
      llvm::Value* q = unsignedQuotient(b, x, c, significantBits(x, dl));
      r = op == llvm::Instruction::UDiv ? q : b.CreateSub(x, b.CreateMul(q, bo->getOperand(1)));
    } else {
      // C truncates toward zero: the quotient of |x| with the sign of x / c.
      llvm::Value* negative = b.CreateICmpSLT(x, llvm::ConstantInt::get(t, 0));
      llvm::Value* ax = b.CreateSelect(negative, b.CreateNeg(x), x);
      // |x| has the bits x may have (all w of them when x may be negative:
      // |INT_MIN| = 2^(w-1) as an unsigned number).
      llvm::Value* uq = unsignedQuotient(b, ax, c.abs(), significantBits(x, dl));
      llvm::Value* flip = c.isNegative() ? b.CreateNot(negative) : negative;
      llvm::Value* q = b.CreateSelect(flip, b.CreateNeg(uq), uq);
      if (op == llvm::Instruction::SDiv) {
        r = q;
      } else {
        // x % c == x - (x / c) * c, the sign of x.
        r = b.CreateSub(x, b.CreateMul(q, bo->getOperand(1)));
      }
    }
    bo->replaceAllUsesWith(r);
    bo->eraseFromParent();
  }
  return int(work.size());
}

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
