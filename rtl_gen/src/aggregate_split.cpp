#include "aggregate_split.h"

#include <map>
#include <vector>

#include <llvm/IR/Constants.h>
#include <llvm/IR/DataLayout.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>

namespace rtlgen {
namespace {

// How one direct use of the struct's address is rewritten.
struct FieldUse {
  llvm::Use* use = nullptr;
  unsigned field = 0;
  bool structGep = false;  // a GEP (0, field, rest...) through the struct type
  int64_t byteOffset = 0;  // otherwise: the use's constant byte offset from the struct's start
};

// The field containing byte `off` of `st`, or -1.
int fieldAt(const llvm::StructLayout* sl, const llvm::StructType* st, const llvm::DataLayout& dl,
            uint64_t off) {
  if (off >= sl->getSizeInBytes()) return -1;
  unsigned i = sl->getElementContainingOffset(off);
  if (off >= sl->getElementOffset(i) + dl.getTypeAllocSize(st->getElementType(i)))
    return -1;  // padding
  return int(i);
}

bool classify(llvm::Use& u, llvm::StructType* st, const llvm::DataLayout& dl,
              std::vector<FieldUse>& out, std::vector<llvm::Instruction*>& markers) {
  const llvm::StructLayout* sl = dl.getStructLayout(st);
  auto* user = llvm::dyn_cast<llvm::Instruction>(u.getUser());
  if (!user) return false;
  if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(user)) {
    if (ii->isLifetimeStartOrEnd() || llvm::isa<llvm::DbgInfoIntrinsic>(ii)) {
      markers.push_back(ii);
      return true;
    }
    return false;
  }
  if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(user)) {
    if (gep->getPointerOperand() != u.get()) return false;
    if (gep->getSourceElementType() == st && gep->getNumIndices() >= 2) {
      auto* i0 = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(1));
      auto* i1 = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(2));
      if (!i0 || !i1 || !i0->isZero()) return false;
      out.push_back({&u, unsigned(i1->getZExtValue()), true, 0});
      return true;
    }
    // Any other GEP: its constant prefix (up to the first run-time index)
    // must fall into one field, and a run-time index is only accepted where
    // that prefix is the start of field 0 (the array field the GEP walks).
    llvm::APInt off(64, 0);
    if (gep->accumulateConstantOffset(dl, off)) {
      if (off.isNegative()) return false;
      int f = fieldAt(sl, st, dl, off.getZExtValue());
      if (f < 0) return false;
      out.push_back({&u, unsigned(f), false, off.getSExtValue()});
      return true;
    }
    llvm::Type* src = gep->getSourceElementType();
    auto* first = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(1));
    uint64_t f0 = dl.getTypeAllocSize(st->getElementType(0));
    // gep [N x T], p, 0, %i  or  gep T, p, %i  walking field 0 only.
    bool walksField0 =
        (src->isArrayTy() && first && first->isZero() && dl.getTypeAllocSize(src) <= f0) ||
        (!src->isAggregateType() && gep->getNumIndices() == 1 && dl.getTypeAllocSize(src) <= f0 &&
         st->getElementType(0)->isArrayTy());
    if (!walksField0) return false;
    out.push_back({&u, 0, false, 0});
    return true;
  }
  if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(user)) {
    if (ld->isVolatile()) return false;
    out.push_back({&u, unsigned(std::max(0, fieldAt(sl, st, dl, 0))), false, 0});
    return true;
  }
  if (auto* stI = llvm::dyn_cast<llvm::StoreInst>(user)) {
    if (stI->isVolatile() || stI->getPointerOperand() != u.get()) return false;
    out.push_back({&u, unsigned(std::max(0, fieldAt(sl, st, dl, 0))), false, 0});
    return true;
  }
  return false;
}

bool splitOne(llvm::AllocaInst* a, const llvm::DataLayout& dl) {
  auto* st = llvm::dyn_cast<llvm::StructType>(a->getAllocatedType());
  if (!st || st->isOpaque() || st->getNumElements() < 2 || !a->isStaticAlloca()) return false;
  if (auto* n = llvm::dyn_cast<llvm::ConstantInt>(a->getArraySize()); !n || !n->isOne())
    return false;
  std::vector<FieldUse> uses;
  std::vector<llvm::Instruction*> markers;
  for (llvm::Use& u : a->uses())
    if (!classify(u, st, dl, uses, markers)) return false;
  // Worth it only when fields of different kinds are accessed.
  std::map<unsigned, bool> touched;
  for (const FieldUse& fu : uses) touched[fu.field] = true;
  if (touched.size() < 2) return false;
  // A constant-offset use must stay inside its field: check loads and
  // stores that hang directly off such GEPs.
  const llvm::StructLayout* sl = dl.getStructLayout(st);
  for (const FieldUse& fu : uses) {
    if (fu.structGep) continue;
    auto* user = llvm::cast<llvm::Instruction>(fu.use->getUser());
    uint64_t fieldEnd =
        sl->getElementOffset(fu.field) + dl.getTypeAllocSize(st->getElementType(fu.field));
    for (llvm::User* uu : user->users()) {
      llvm::Type* t = nullptr;
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(uu)) t = ld->getType();
      if (auto* s = llvm::dyn_cast<llvm::StoreInst>(uu); s && s->getPointerOperand() == user)
        t = s->getValueOperand()->getType();
      if (t && uint64_t(fu.byteOffset) + dl.getTypeStoreSize(t) > fieldEnd &&
          llvm::isa<llvm::GetElementPtrInst>(user))
        return false;
    }
    if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(user);
        ld && dl.getTypeStoreSize(ld->getType()) > fieldEnd)
      return false;
    if (auto* s = llvm::dyn_cast<llvm::StoreInst>(user);
        s && dl.getTypeStoreSize(s->getValueOperand()->getType()) > fieldEnd)
      return false;
  }

  std::map<unsigned, llvm::AllocaInst*> fields;
  llvm::IRBuilder<> eb(a);
  for (auto& [f, unused] : touched) {
    llvm::Type* ft = st->getElementType(f);
    auto* na = eb.CreateAlloca(ft, nullptr, a->getName() + "." + std::to_string(f));
    na->setAlignment(llvm::Align(std::max<uint64_t>(dl.getABITypeAlign(ft).value(), 1)));
    fields[f] = na;
  }
  llvm::Type* i8 = llvm::Type::getInt8Ty(a->getContext());
  for (const FieldUse& fu : uses) {
    llvm::AllocaInst* na = fields.at(fu.field);
    auto* user = llvm::cast<llvm::Instruction>(fu.use->getUser());
    if (fu.structGep) {
      auto* gep = llvm::cast<llvm::GetElementPtrInst>(user);
      std::vector<llvm::Value*> rest = {llvm::ConstantInt::get(gep->getOperand(1)->getType(), 0)};
      for (unsigned i = 3; i < gep->getNumOperands(); ++i) rest.push_back(gep->getOperand(i));
      llvm::IRBuilder<> b(gep);
      llvm::Value* np = rest.size() == 1 ? static_cast<llvm::Value*>(na)
                                         : b.CreateGEP(st->getElementType(fu.field), na, rest, "",
                                                       gep->isInBounds());
      np->takeName(gep);
      gep->replaceAllUsesWith(np);
      gep->eraseFromParent();
      continue;
    }
    int64_t rel = fu.byteOffset - int64_t(sl->getElementOffset(fu.field));
    if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(user); gep && fu.byteOffset != 0) {
      llvm::IRBuilder<> b(gep);
      llvm::Value* np = rel == 0 ? static_cast<llvm::Value*>(na)
                                 : b.CreateConstInBoundsGEP1_64(i8, na, uint64_t(rel));
      np->takeName(gep);
      gep->replaceAllUsesWith(np);
      gep->eraseFromParent();
      continue;
    }
    fu.use->set(na);  // offset 0 of field 0: the same address in the field's own object
  }
  for (llvm::Instruction* m : markers) m->eraseFromParent();
  a->eraseFromParent();
  return true;
}

}  // namespace

bool splitAggregateAllocas(llvm::Function& f) {
  const llvm::DataLayout& dl = f.getParent()->getDataLayout();
  std::vector<llvm::AllocaInst*> allocas;
  for (llvm::Instruction& inst : f.getEntryBlock())
    if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(&inst)) allocas.push_back(a);
  bool changed = false;
  for (llvm::AllocaInst* a : allocas) changed |= splitOne(a, dl);
  return changed;
}

}  // namespace rtlgen
