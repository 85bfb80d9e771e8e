#include "dead_bit_uses.h"

#include <vector>

#include <llvm/Analysis/AssumptionCache.h>
#include <llvm/Analysis/DemandedBits.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/IR/Dominators.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/KnownBits.h>

namespace rtlgen {

int bypassDeadBitUses(llvm::Function& top) {
  llvm::DominatorTree dt(top);
  llvm::AssumptionCache ac(top);
  llvm::DemandedBits db(top, ac, dt);
  const llvm::DataLayout& dl = top.getParent()->getDataLayout();
  int redirected = 0;
  for (llvm::Instruction& inst : llvm::instructions(top)) {
    auto* bo = llvm::dyn_cast<llvm::BinaryOperator>(&inst);
    if (!bo || !bo->getType()->isIntegerTy()) continue;
    const auto opc = bo->getOpcode();
    if (opc != llvm::Instruction::Or && opc != llvm::Instruction::Xor &&
        opc != llvm::Instruction::Add)
      continue;
    const unsigned w = bo->getType()->getIntegerBitWidth();
    llvm::KnownBits known[2] = {llvm::computeKnownBits(bo->getOperand(0), dl, 0, &ac, bo, &dt),
                                llvm::computeKnownBits(bo->getOperand(1), dl, 0, &ac, bo, &dt)};
    std::vector<llvm::Use*> uses;
    for (llvm::Use& u : bo->uses()) uses.push_back(&u);
    for (llvm::Use* u : uses) {
      auto* user = llvm::dyn_cast<llvm::Instruction>(u->getUser());
      // Users whose operand bits follow from their own demanded bits.
      if (!user || !user->getType()->isIntegerTy() ||
          !(llvm::isa<llvm::BinaryOperator>(user) || llvm::isa<llvm::CastInst>(user) ||
            llvm::isa<llvm::SelectInst>(user)))
        continue;
      llvm::APInt demanded = db.getDemandedBits(u);
      if (demanded.isAllOnes()) continue;
      // An add's low bits depend on every lower bit of both operands.
      if (opc == llvm::Instruction::Add)
        demanded = llvm::APInt::getLowBitsSet(w, demanded.getActiveBits());
      for (int k = 0; k < 2; ++k) {
        if (!demanded.isSubsetOf(known[k].Zero)) continue;
        u->set(bo->getOperand(1 - k));
        user->dropPoisonGeneratingFlags();
        ++redirected;
        break;
      }
    }
  }
  return redirected;
}

}  // namespace rtlgen
