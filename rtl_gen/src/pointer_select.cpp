#include "pointer_select.h"

#include <optional>
#include <vector>

#include <llvm/ADT/SmallPtrSet.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/IR/Dominators.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/Transforms/Utils/BasicBlockUtils.h>
#include <llvm/Transforms/Utils/Local.h>

namespace rtlgen {
namespace {

// The distinct objects (arrays, globals, parameters) `p` may point into.
std::vector<const llvm::Value*> objectsOf(const llvm::Value* p) {
  llvm::SmallVector<const llvm::Value*, 4> objs;
  llvm::getUnderlyingObjects(p, objs, nullptr, 0);
  llvm::SmallPtrSet<const llvm::Value*, 4> seen;
  std::vector<const llvm::Value*> out;
  for (const llvm::Value* o : objs)
    if (seen.insert(o).second) out.push_back(o);
  return out;
}

bool multiArray(const llvm::Value* p) { return objectsOf(p).size() > 1; }

// The access's pointer as GEPs (outermost first) over a select or phi of
// pointers into several arrays.
struct Chain {
  llvm::Instruction* choice = nullptr;  // the select or phi
  std::vector<llvm::GetElementPtrInst*> geps;
};

std::optional<Chain> chainOf(llvm::Value* ptr) {
  Chain c;
  for (llvm::Value* v = ptr;;) {
    if ((llvm::isa<llvm::SelectInst>(v) || llvm::isa<llvm::PHINode>(v)) && multiArray(v)) {
      c.choice = llvm::cast<llvm::Instruction>(v);
      return c;
    }
    auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(v);
    if (!gep) return std::nullopt;
    c.geps.push_back(gep);
    v = gep->getPointerOperand();
  }
}

// The chain's GEPs rebuilt on `base` at the builder's position.
llvm::Value* rebuild(const Chain& c, llvm::Value* base, llvm::IRBuilder<>& b) {
  llvm::Value* v = base;
  for (auto it = c.geps.rbegin(); it != c.geps.rend(); ++it) {
    llvm::GetElementPtrInst* gep = *it;
    std::vector<llvm::Value*> idx(gep->idx_begin(), gep->idx_end());
    v = b.CreateGEP(gep->getSourceElementType(), v, idx, gep->getName(), gep->isInBounds());
  }
  return v;
}

// A copy of the load or store `access` through `ptr` at the builder's position.
llvm::Instruction* copyAccess(llvm::Instruction* access, llvm::Value* ptr, llvm::Value* stored,
                              llvm::IRBuilder<>& b) {
  llvm::Instruction* copy;
  if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(access))
    copy = b.CreateAlignedLoad(ld->getType(), ptr, ld->getAlign(), ld->getName());
  else
    copy = b.CreateAlignedStore(stored, ptr, llvm::cast<llvm::StoreInst>(access)->getAlign());
  copy->setDebugLoc(access->getDebugLoc());
  return copy;
}

// A phi of pointers that all exist before its block -> select on an integer phi.
bool phiToSelect(llvm::PHINode* phi, llvm::DominatorTree& dt) {
  llvm::BasicBlock* bb = phi->getParent();
  std::vector<llvm::Value*> distinct;
  for (llvm::Value* v : phi->incoming_values()) {
    if (auto* i = llvm::dyn_cast<llvm::Instruction>(v);
        i && (i->getParent() == bb || !dt.dominates(i->getParent(), bb)))
      return false;
    if (std::find(distinct.begin(), distinct.end(), v) == distinct.end()) distinct.push_back(v);
  }
  if (distinct.size() < 2) return false;
  llvm::IRBuilder<> b(phi);
  llvm::Type* i32 = b.getInt32Ty();
  llvm::PHINode* which = b.CreatePHI(i32, phi->getNumIncomingValues(), phi->getName() + ".which");
  for (unsigned k = 0; k < phi->getNumIncomingValues(); ++k) {
    const auto at = std::find(distinct.begin(), distinct.end(), phi->getIncomingValue(k));
    which->addIncoming(llvm::ConstantInt::get(i32, uint64_t(at - distinct.begin())),
                       phi->getIncomingBlock(k));
  }
  b.SetInsertPoint(bb->getFirstNonPHI());
  llvm::Value* p = distinct.back();
  for (size_t k = distinct.size() - 1; k-- > 0;)
    p = b.CreateSelect(b.CreateICmpEQ(which, llvm::ConstantInt::get(i32, k)), distinct[k], p,
                       phi->getName());
  phi->replaceAllUsesWith(p);
  phi->eraseFromParent();
  return true;
}

// Splits `access` (a load or store) whose chain ends in a select.
void splitSelect(llvm::Instruction* access, const Chain& c) {
  auto* sel = llvm::cast<llvm::SelectInst>(c.choice);
  auto* ld = llvm::dyn_cast<llvm::LoadInst>(access);
  llvm::Value* stored = ld ? nullptr : llvm::cast<llvm::StoreInst>(access)->getValueOperand();
  bool onChip = true;  // no port: reading both arrays is harmless
  for (const llvm::Value* o : objectsOf(sel)) onChip = onChip && !llvm::isa<llvm::Argument>(o);
  if (ld && onChip) {
    llvm::IRBuilder<> b(access);
    llvm::Value* t = copyAccess(access, rebuild(c, sel->getTrueValue(), b), nullptr, b);
    llvm::Value* f = copyAccess(access, rebuild(c, sel->getFalseValue(), b), nullptr, b);
    llvm::Value* v = b.CreateSelect(sel->getCondition(), t, f, ld->getName());
    access->replaceAllUsesWith(v);
    access->eraseFromParent();
    return;
  }
  llvm::Instruction* thenTerm = nullptr;
  llvm::Instruction* elseTerm = nullptr;
  llvm::SplitBlockAndInsertIfThenElse(sel->getCondition(), access, &thenTerm, &elseTerm);
  llvm::IRBuilder<> tb(thenTerm);
  llvm::Instruction* t = copyAccess(access, rebuild(c, sel->getTrueValue(), tb), stored, tb);
  llvm::IRBuilder<> fb(elseTerm);
  llvm::Instruction* f = copyAccess(access, rebuild(c, sel->getFalseValue(), fb), stored, fb);
  if (ld) {
    llvm::IRBuilder<> b(access);
    llvm::PHINode* phi = b.CreatePHI(ld->getType(), 2, ld->getName());
    phi->addIncoming(t, t->getParent());
    phi->addIncoming(f, f->getParent());
    access->replaceAllUsesWith(phi);
  }
  access->eraseFromParent();
}

// Splits a load whose chain ends in a phi of its own block into loads at the
// end of the predecessors; false when that would move it across a store or
// its GEPs' indices are computed in the block.
bool splitPhi(llvm::LoadInst* ld, const Chain& c) {
  auto* phi = llvm::cast<llvm::PHINode>(c.choice);
  llvm::BasicBlock* bb = phi->getParent();
  if (ld->getParent() != bb || ld->isVolatile()) return false;
  for (llvm::Instruction* i = bb->getFirstNonPHI(); i != ld; i = i->getNextNode())
    if (i->mayWriteToMemory()) return false;
  for (llvm::GetElementPtrInst* gep : c.geps)
    for (llvm::Value* idx : gep->indices())
      if (auto* i = llvm::dyn_cast<llvm::Instruction>(idx); i && i->getParent() == bb) return false;
  llvm::SmallPtrSet<llvm::BasicBlock*, 4> preds;
  for (llvm::BasicBlock* p : phi->blocks()) {
    const llvm::Instruction* term = p->getTerminator();
    if (!preds.insert(p).second ||
        !(llvm::isa<llvm::BranchInst>(term) || llvm::isa<llvm::SwitchInst>(term)))
      return false;
  }
  llvm::IRBuilder<> b(ld);
  llvm::PHINode* values = b.CreatePHI(ld->getType(), phi->getNumIncomingValues(), ld->getName());
  for (unsigned k = 0; k < phi->getNumIncomingValues(); ++k) {
    llvm::BasicBlock* pred = phi->getIncomingBlock(k);
    // A predecessor with other successors gets a block of its own on this edge.
    llvm::BasicBlock* at = pred->getSingleSuccessor() ? pred : llvm::SplitEdge(pred, bb);
    llvm::IRBuilder<> pb(at->getTerminator());
    llvm::Value* v = copyAccess(ld, rebuild(c, phi->getIncomingValue(k), pb), nullptr, pb);
    values->addIncoming(v, at);
  }
  ld->replaceAllUsesWith(values);
  ld->eraseFromParent();
  return true;
}

}  // namespace

bool splitMultiArrayAccesses(llvm::Function& f) {
  bool changed = false;
  for (bool again = true; again;) {
    again = false;
    llvm::DominatorTree dt(f);
    for (llvm::Instruction& inst : llvm::instructions(f)) {
      auto* phi = llvm::dyn_cast<llvm::PHINode>(&inst);
      if (phi && phi->getType()->isPointerTy() && multiArray(phi) && phiToSelect(phi, dt)) {
        again = changed = true;
        break;
      }
    }
    if (again) continue;
    for (llvm::Instruction& inst : llvm::instructions(f)) {
      llvm::Value* ptr = nullptr;
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(&inst)) ptr = ld->getPointerOperand();
      if (auto* st = llvm::dyn_cast<llvm::StoreInst>(&inst)) ptr = st->getPointerOperand();
      if (!ptr) continue;
      std::optional<Chain> c = chainOf(ptr);
      if (!c) continue;
      if (llvm::isa<llvm::SelectInst>(c->choice)) {
        splitSelect(&inst, *c);
      } else if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(&inst); !ld || !splitPhi(ld, *c)) {
        continue;
      }
      llvm::RecursivelyDeleteTriviallyDeadInstructions(ptr);
      again = changed = true;
      break;
    }
  }
  return changed;
}

}  // namespace rtlgen
