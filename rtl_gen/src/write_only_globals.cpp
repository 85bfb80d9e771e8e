#include "write_only_globals.h"

#include <vector>

#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>

namespace rtlgen {
namespace {

// Collects the stores through `p` (and GEPs of it); false when `p` is used
// in any other way (loaded, passed, compared, stored as a value).
bool onlyStoredThrough(llvm::Value* p, const llvm::Function& top,
                       std::vector<llvm::Instruction*>& dead) {
  for (llvm::User* u : p->users()) {
    if (auto* st = llvm::dyn_cast<llvm::StoreInst>(u)) {
      if (st->getPointerOperand() != p || st->isVolatile() || st->getFunction() != &top)
        return false;
      dead.push_back(st);
    } else if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(u)) {
      if (auto* inst = llvm::dyn_cast<llvm::Instruction>(gep); inst && inst->getFunction() != &top)
        return false;
      if (!onlyStoredThrough(gep, top, dead)) return false;
      if (auto* inst = llvm::dyn_cast<llvm::Instruction>(gep)) dead.push_back(inst);
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

int removeWriteOnlyGlobals(llvm::Function& top) {
  std::vector<llvm::GlobalVariable*> globals;
  for (llvm::GlobalVariable& g : top.getParent()->globals())
    if (!g.isConstant() && !g.isDeclaration() && !g.use_empty() && !g.getName().startswith("llvm."))
      globals.push_back(&g);
  int removed = 0;
  for (llvm::GlobalVariable* g : globals) {
    std::vector<llvm::Instruction*> dead;
    if (!onlyStoredThrough(g, top, dead)) continue;
    // Users before their operands: stores first, then the GEPs inside out.
    for (llvm::Instruction* i : dead) i->eraseFromParent();
    g->removeDeadConstantUsers();
    if (g->use_empty()) ++removed;
  }
  return removed;
}

}  // namespace rtlgen
