#include "alloca_loads.h"

#include <vector>

#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>

namespace rtlgen {
namespace {

// A local object or a global (possibly at a constant offset), so a load of it is always safe.
bool isLocalObject(const llvm::Value* v) {
  v = v->stripInBoundsConstantOffsets();
  return llvm::isa<llvm::AllocaInst>(v) || llvm::isa<llvm::GlobalVariable>(v);
}

bool onlyPlainLoads(const llvm::Instruction* p) {
  if (p->use_empty()) return false;
  for (const llvm::User* u : p->users()) {
    auto* ld = llvm::dyn_cast<llvm::LoadInst>(u);
    if (!ld || ld->isVolatile() || ld->getPointerOperand() != p) return false;
  }
  return true;
}

// No instruction between the start of the load's block and the load writes memory.
bool noWriteBefore(llvm::LoadInst* ld) {
  for (llvm::Instruction& i : *ld->getParent()) {
    if (&i == ld) return true;
    if (llvm::isa<llvm::DbgInfoIntrinsic>(i)) continue;
    if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(&i); ii && ii->isLifetimeStartOrEnd())
      continue;
    if (i.mayWriteToMemory()) return false;
  }
  return false;
}

bool rewritePhi(llvm::PHINode* phi) {
  if (!phi->getType()->isPointerTy() || !onlyPlainLoads(phi)) return false;
  for (llvm::Value* in : phi->incoming_values())
    if (!isLocalObject(in)) return false;
  std::vector<llvm::LoadInst*> loads;
  for (llvm::User* u : phi->users()) loads.push_back(llvm::cast<llvm::LoadInst>(u));
  for (llvm::LoadInst* ld : loads)
    if (ld->getParent() != phi->getParent() || !noWriteBefore(ld)) return false;
  for (llvm::LoadInst* ld : loads) {
    llvm::IRBuilder<> pb(phi);
    llvm::PHINode* merged = pb.CreatePHI(ld->getType(), phi->getNumIncomingValues(), ld->getName());
    for (unsigned i = 0; i < phi->getNumIncomingValues(); ++i) {
      llvm::BasicBlock* pred = phi->getIncomingBlock(i);
      llvm::IRBuilder<> b(pred->getTerminator());
      b.SetCurrentDebugLocation(ld->getDebugLoc());
      llvm::LoadInst* v =
          b.CreateAlignedLoad(ld->getType(), phi->getIncomingValue(i), ld->getAlign());
      v->copyMetadata(*ld);
      merged->addIncoming(v, pred);
    }
    ld->replaceAllUsesWith(merged);
    ld->eraseFromParent();
  }
  phi->eraseFromParent();
  return true;
}

bool rewriteSelect(llvm::SelectInst* sel) {
  if (!sel->getType()->isPointerTy() || !onlyPlainLoads(sel)) return false;
  if (!isLocalObject(sel->getTrueValue()) || !isLocalObject(sel->getFalseValue())) return false;
  std::vector<llvm::LoadInst*> loads;
  for (llvm::User* u : sel->users()) loads.push_back(llvm::cast<llvm::LoadInst>(u));
  for (llvm::LoadInst* ld : loads) {
    llvm::IRBuilder<> b(ld);
    llvm::LoadInst* t = b.CreateAlignedLoad(ld->getType(), sel->getTrueValue(), ld->getAlign());
    llvm::LoadInst* f = b.CreateAlignedLoad(ld->getType(), sel->getFalseValue(), ld->getAlign());
    t->copyMetadata(*ld);
    f->copyMetadata(*ld);
    llvm::Value* v = b.CreateSelect(sel->getCondition(), t, f);
    v->takeName(ld);
    ld->replaceAllUsesWith(v);
    ld->eraseFromParent();
  }
  sel->eraseFromParent();
  return true;
}

}  // namespace

bool speculateAllocaLoads(llvm::Function& f) {
  bool changed = false;
  for (bool again = true; again;) {
    again = false;
    std::vector<llvm::Instruction*> work;
    for (llvm::BasicBlock& bb : f)
      for (llvm::Instruction& i : bb)
        if ((llvm::isa<llvm::PHINode>(i) || llvm::isa<llvm::SelectInst>(i)) &&
            i.getType()->isPointerTy())
          work.push_back(&i);
    for (llvm::Instruction* i : work) {
      bool done = llvm::isa<llvm::PHINode>(i) ? rewritePhi(llvm::cast<llvm::PHINode>(i))
                                              : rewriteSelect(llvm::cast<llvm::SelectInst>(i));
      again |= done;
      changed |= done;
    }
  }
  return changed;
}

}  // namespace rtlgen
