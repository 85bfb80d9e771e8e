#include "pointer_globals.h"

#include <vector>

#include <llvm/ADT/SmallPtrSet.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>
#include <llvm/ADT/MapVector.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

std::string quoted(const llvm::Value* v) {
  const std::string n = sourceName(v);
  return n.empty() ? std::string("an array") : "'" + n + "'";
}

// "file:line" of the declaration of `g`, else of `f`.
std::string declaredAt(const llvm::GlobalVariable& g, const llvm::Function& f) {
  llvm::SmallVector<llvm::DIGlobalVariableExpression*, 1> exprs;
  g.getDebugInfo(exprs);
  if (!exprs.empty() && exprs.front()->getVariable()->getLine() != 0) {
    const llvm::DIGlobalVariable* v = exprs.front()->getVariable();
    return v->getFilename().str() + ":" + std::to_string(v->getLine());
  }
  return locationOf(&f);
}

// The loads and stores of `g`, when they are all its uses and all in `f`.
bool onlyLoadsAndStores(llvm::GlobalVariable& g, llvm::Function& f,
                        std::vector<llvm::LoadInst*>& loads,
                        std::vector<llvm::StoreInst*>& stores) {
  for (llvm::User* u : g.users()) {
    auto* inst = llvm::dyn_cast<llvm::Instruction>(u);
    if (!inst || inst->getFunction() != &f) return false;
    if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst);
        ld && !ld->isVolatile() && ld->getType()->isPointerTy()) {
      loads.push_back(ld);
    } else if (auto* st = llvm::dyn_cast<llvm::StoreInst>(inst);
               st && !st->isVolatile() && st->getPointerOperand() == &g &&
               st->getValueOperand()->getType()->isPointerTy()) {
      stores.push_back(st);
    } else {
      return false;
    }
  }
  return true;
}

// `p - array` in bytes as i64 arithmetic at the builder's position, when p
// is `array` under GEPs (whose operands dominate it); nullptr otherwise.
llvm::Value* byteOffset(llvm::Value* p, llvm::Value* array, llvm::IRBuilder<>& b,
                        const llvm::DataLayout& dl) {
  llvm::Type* i64 = b.getInt64Ty();
  if (p == array) return llvm::ConstantInt::get(i64, 0);
  auto* gep = llvm::dyn_cast<llvm::GEPOperator>(p);
  if (!gep) return nullptr;
  llvm::Value* base = byteOffset(gep->getPointerOperand(), array, b, dl);
  llvm::MapVector<llvm::Value*, llvm::APInt> vars;
  llvm::APInt c(64, 0);
  if (!base || !gep->collectOffset(dl, 64, vars, c)) return nullptr;
  llvm::Value* sum = b.CreateAdd(base, llvm::ConstantInt::get(i64, c));
  for (auto& [v, scale] : vars)
    sum = b.CreateAdd(sum,
                      b.CreateMul(b.CreateSExtOrTrunc(v, i64), llvm::ConstantInt::get(i64, scale)));
  return sum;
}

bool rewrite(llvm::GlobalVariable& g, llvm::Function& f) {
  std::vector<llvm::LoadInst*> loads;
  std::vector<llvm::StoreInst*> stores;
  if (!onlyLoadsAndStores(g, f, loads, stores) || (loads.empty() && stores.empty())) return false;
  const llvm::SmallPtrSet<const llvm::Value*, 8> ownLoads(loads.begin(), loads.end());
  const llvm::Value* array = nullptr;
  std::string arrayAt;
  auto consider = [&](const llvm::Value* p, const std::string& where) {
    llvm::SmallVector<const llvm::Value*, 4> objs;
    llvm::getUnderlyingObjects(p, objs, nullptr, 0);
    for (const llvm::Value* o : objs) {
      if (ownLoads.count(o) || llvm::isa<llvm::ConstantPointerNull>(o)) continue;
      if (!(llvm::isa<llvm::AllocaInst>(o) || llvm::isa<llvm::GlobalVariable>(o) ||
            llvm::isa<llvm::Argument>(o))) {
        fail(where, "the pointer variable '" + sourceName(&g) +
                        "' is given a pointer that cannot be traced back to one array; keep an "
                        "index into the array instead");
      }
      if (array && o != array) {
        fail(where, "the pointer variable '" + sourceName(&g) + "' may point into " +
                        quoted(array) + " (" + arrayAt + ") or " + quoted(o) +
                        "; rtl_gen keeps a pointer variable as an index into one array: use an "
                        "index variable instead");
      }
      if (!array) {
        array = o;
        arrayAt = where;
      }
    }
  };
  if (g.hasInitializer()) consider(g.getInitializer(), declaredAt(g, f));
  for (llvm::StoreInst* st : stores) consider(st->getValueOperand(), locationOf(st));
  if (!array) return false;  // only ever null: memory lowering reports the dereference
  if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(array); a && a->getFunction() != &f) return false;

  const llvm::DataLayout& dl = f.getParent()->getDataLayout();
  llvm::Type* i64 = llvm::Type::getInt64Ty(f.getContext());
  int64_t initial = 0;
  if (g.hasInitializer() && !g.getInitializer()->isNullValue()) {
    llvm::APInt off(64, 0);
    const llvm::Value* base =
        g.getInitializer()->stripAndAccumulateConstantOffsets(dl, off, /*AllowNonInbounds=*/true);
    if (base != array) return false;
    initial = off.getSExtValue();
  }
  // 32 bits: an on-chip array is far below 2 GiB (--max-memory-bits).
  llvm::Type* i32 = llvm::Type::getInt32Ty(f.getContext());
  auto* offset =
      new llvm::GlobalVariable(*f.getParent(), i32, false, llvm::GlobalValue::InternalLinkage,
                               llvm::ConstantInt::get(i32, initial, true), g.getName() + ".offset");
  auto* arrayValue = const_cast<llvm::Value*>(array);
  for (llvm::LoadInst* ld : loads) {
    llvm::IRBuilder<> b(ld);
    b.SetCurrentDebugLocation(ld->getDebugLoc());
    llvm::Value* at = b.CreateLoad(i32, offset, g.getName() + ".offset");
    llvm::Value* p = b.CreateInBoundsGEP(b.getInt8Ty(), arrayValue, at, ld->getName());
    ld->replaceAllUsesWith(p);
    ld->eraseFromParent();
  }
  for (llvm::StoreInst* st : stores) {
    llvm::IRBuilder<> b(st);
    b.SetCurrentDebugLocation(st->getDebugLoc());
    llvm::Value* diff = byteOffset(st->getValueOperand(), arrayValue, b, dl);
    if (!diff) {
      diff = b.CreateSub(b.CreatePtrToInt(st->getValueOperand(), i64),
                         b.CreatePtrToInt(arrayValue, i64));
    }
    b.CreateStore(b.CreateTrunc(diff, i32), offset)->setDebugLoc(st->getDebugLoc());
    st->eraseFromParent();
  }
  g.replaceAllUsesWith(llvm::PoisonValue::get(g.getType()));
  g.eraseFromParent();
  return true;
}

}  // namespace

bool lowerPointerGlobals(llvm::Function& f) {
  std::vector<llvm::GlobalVariable*> candidates;
  for (llvm::GlobalVariable& g : f.getParent()->globals())
    if (g.getValueType()->isPointerTy() && !g.isDeclaration() && !g.isConstant())
      candidates.push_back(&g);
  bool changed = false;
  for (llvm::GlobalVariable* g : candidates) changed |= rewrite(*g, f);
  return changed;
}

}  // namespace rtlgen
