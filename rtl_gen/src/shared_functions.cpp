#include "shared_functions.h"

#include <map>
#include <set>

#include <llvm/Analysis/LoopInfo.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Dominators.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/GlobalVariable.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>

#include "hierarchy.h"
#include "kernel_exit.h"
#include "modulo_scheduler.h"

namespace rtlgen {

namespace {

bool kept(const llvm::Function& f, const std::set<const llvm::Function*>& noInline) {
  return noInline.count(&f) || f.hasFnAttribute(kKeepSharedAttr);
}

// Whether `v` (an operand, looked into through constant expressions) is a
// mutable global.
bool reachesMutableGlobal(const llvm::Value* v, std::set<const llvm::Value*>& seen) {
  if (!seen.insert(v).second) return false;
  if (const auto* g = llvm::dyn_cast<llvm::GlobalVariable>(v)) return !g->isConstant();
  if (const auto* ce = llvm::dyn_cast<llvm::ConstantExpr>(v))
    for (const llvm::Use& u : ce->operands())
      if (reachesMutableGlobal(u.get(), seen)) return true;
  return false;
}

class Analysis {
 public:
  Analysis(llvm::Module& module) : noInline_(noInlineFunctions(module)) {}

  // Whether a call of c is inlined (c is defined and not kept).
  bool inlined(const llvm::Function& c) const { return !c.isDeclaration() && !kept(c, noInline_); }

  // The callees of f that are inlined into it.
  std::vector<llvm::Function*> inlinedCallees(llvm::Function& f) const {
    std::vector<llvm::Function*> out;
    for (llvm::Instruction& inst : llvm::instructions(f))
      if (auto* call = llvm::dyn_cast<llvm::CallBase>(&inst))
        if (llvm::Function* c = call->getCalledFunction(); c && inlined(*c)) out.push_back(c);
    return out;
  }

  // f's instructions and those of everything inlined into it (each callee
  // once; a cycle counts nothing more, legality rejects recursion).
  unsigned size(llvm::Function& f) {
    std::set<llvm::Function*> seen;
    return sizeOf(f, seen);
  }

  // Whether f and everything inlined into it keep to what a sub-module called
  // outside a dataflow region takes.
  bool qualifies(llvm::Function& f) {
    if (f.isVarArg() || f.hasFnAttribute(llvm::Attribute::AlwaysInline) || isDataflowRegion(f))
      return false;
    if (!f.getReturnType()->isVoidTy() && !f.getReturnType()->isIntegerTy()) return false;
    for (const llvm::Argument& a : f.args())
      if (!a.getType()->isIntegerTy()) return false;
    std::set<llvm::Function*> seen;
    return bodyQualifies(f, seen);
  }

 private:
  unsigned sizeOf(llvm::Function& f, std::set<llvm::Function*>& seen) {
    if (!seen.insert(&f).second) return 0;
    unsigned n = 0;
    for (llvm::Instruction& inst : llvm::instructions(f))
      if (!llvm::isa<llvm::DbgInfoIntrinsic>(inst)) ++n;
    for (llvm::Function* c : inlinedCallees(f)) n += sizeOf(*c, seen);
    return n;
  }

  bool bodyQualifies(llvm::Function& f, std::set<llvm::Function*>& seen) {
    if (!seen.insert(&f).second) return true;
    std::set<const llvm::Value*> globalsSeen;
    for (llvm::Instruction& inst : llvm::instructions(f)) {
      for (const llvm::Use& u : inst.operands())
        if (reachesMutableGlobal(u.get(), globalsSeen)) return false;
      auto* call = llvm::dyn_cast<llvm::CallBase>(&inst);
      if (!call) continue;
      if (kernelExitKind(*call) != KernelExitKind::None) return false;
      llvm::Function* c = call->getCalledFunction();
      if (!c) return false;
      if (isRtlGenBuiltin(*c)) return false;
      if (!c->isDeclaration() && !kept(*c, noInline_) && !bodyQualifies(*c, seen)) return false;
    }
    return true;
  }

  std::set<const llvm::Function*> noInline_;
};

}  // namespace

std::vector<llvm::Function*> keepSharedFunctions(llvm::Module& module, llvm::Function& top,
                                                 unsigned minSize) {
  std::vector<llvm::Function*> out;
  if (minSize == 0 || isDataflowRegion(top)) return out;
  Analysis an(module);
  // Call sites in the functions the top reaches through inlined calls; a
  // call inside a loop marked NAVION_PIPELINE stays inlined (a sub-module's
  // call would keep the loop from being pipelined).
  std::map<llvm::Function*, unsigned> sites;
  std::set<llvm::Function*> inPipelinedLoop;
  std::set<llvm::Function*> reached;
  std::vector<llvm::Function*> stack = {&top};
  while (!stack.empty()) {
    llvm::Function* f = stack.back();
    stack.pop_back();
    if (!reached.insert(f).second) continue;
    llvm::DominatorTree dt(*f);
    llvm::LoopInfo loops(dt);
    for (llvm::Instruction& inst : llvm::instructions(*f)) {
      auto* call = llvm::dyn_cast<llvm::CallBase>(&inst);
      llvm::Function* c = call ? call->getCalledFunction() : nullptr;
      if (!c || !an.inlined(*c)) continue;
      ++sites[c];
      stack.push_back(c);
      for (const llvm::Loop* l = loops.getLoopFor(inst.getParent()); l; l = l->getParentLoop())
        if (pipelineRequest(l).value_or(0) > 0) inPipelinedLoop.insert(c);
    }
  }
  for (llvm::Function& f : module) {
    auto it = sites.find(&f);
    if (it == sites.end() || it->second < 2 || &f == &top || inPipelinedLoop.count(&f)) continue;
    if (an.size(f) < minSize || !an.qualifies(f)) continue;
    out.push_back(&f);
  }
  for (llvm::Function* f : out) f->addFnAttr(kKeepSharedAttr);
  return out;
}

}  // namespace rtlgen
