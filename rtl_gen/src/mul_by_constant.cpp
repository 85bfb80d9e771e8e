#include "mul_by_constant.h"

#include <vector>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>

namespace rtlgen {
namespace {

// Non-adjacent form of c modulo 2^W: (shift, +1 or -1) per non-zero digit.
std::vector<std::pair<unsigned, int>> naf(const llvm::APInt& c) {
  const unsigned w = c.getBitWidth();
  llvm::APInt k = c.zext(w + 2);
  std::vector<std::pair<unsigned, int>> digits;
  for (unsigned i = 0; !k.isZero() && i < w; ++i) {
    if (k[0]) {
      int d = k[1] ? -1 : 1;  // k mod 4 == 3 -> -1, == 1 -> +1
      if (d > 0)
        k -= 1;
      else
        k += 1;
      digits.push_back({i, d});
    }
    k.lshrInPlace(1);
  }
  return digits;  // digits at or above W vanish modulo 2^W
}

llvm::Value* balancedSum(llvm::IRBuilder<>& b, std::vector<llvm::Value*> terms) {
  while (terms.size() > 1) {
    std::vector<llvm::Value*> next;
    for (size_t i = 0; i + 1 < terms.size(); i += 2)
      next.push_back(b.CreateAdd(terms[i], terms[i + 1], "cmul.sum"));
    if (terms.size() % 2) next.push_back(terms.back());
    terms.swap(next);
  }
  return terms.front();
}

}  // namespace

int lowerMultipliesByConstants(llvm::Function& top, unsigned maxTerms) {
  std::vector<llvm::BinaryOperator*> work;
  for (llvm::Instruction& inst : llvm::instructions(top))
    if (auto* bo = llvm::dyn_cast<llvm::BinaryOperator>(&inst);
        bo && bo->getOpcode() == llvm::Instruction::Mul && bo->getType()->isIntegerTy() &&
        (llvm::isa<llvm::ConstantInt>(bo->getOperand(0)) ||
         llvm::isa<llvm::ConstantInt>(bo->getOperand(1))))
      work.push_back(bo);
  int count = 0;
  for (llvm::BinaryOperator* mul : work) {
    const bool constFirst = llvm::isa<llvm::ConstantInt>(mul->getOperand(0));
    llvm::Value* x = mul->getOperand(constFirst ? 1 : 0);
    const llvm::APInt& c =
        llvm::cast<llvm::ConstantInt>(mul->getOperand(constFirst ? 0 : 1))->getValue();
    if (llvm::isa<llvm::Constant>(x)) continue;
    std::vector<std::pair<unsigned, int>> digits = naf(c);
    if (digits.empty() || digits.size() > maxTerms) continue;
    llvm::IRBuilder<> b(mul);
    std::vector<llvm::Value*> pos, neg;
    for (auto [shift, d] : digits) {
      llvm::Value* t = shift ? b.CreateShl(x, shift, "cmul.t") : x;
      (d > 0 ? pos : neg).push_back(t);
    }
    llvm::Value* r = nullptr;
    if (pos.empty())
      r = b.CreateNeg(balancedSum(b, neg), "cmul");
    else if (neg.empty())
      r = balancedSum(b, pos);
    else
      r = b.CreateSub(balancedSum(b, pos), balancedSum(b, neg), "cmul");
    if (auto* ri = llvm::dyn_cast<llvm::Instruction>(r)) ri->setDebugLoc(mul->getDebugLoc());
    r->takeName(mul);
    mul->replaceAllUsesWith(r);
    mul->eraseFromParent();
    ++count;
  }
  return count;
}

}  // namespace rtlgen
