#include "struct_param_split.h"

#include <vector>

#include <llvm/BinaryFormat/Dwarf.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/DataLayout.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

uint64_t uniformSize(llvm::Type* t, const llvm::DataLayout& dl) {
  while (auto* at = llvm::dyn_cast<llvm::ArrayType>(t)) t = at->getElementType();
  if (auto* st = llvm::dyn_cast<llvm::StructType>(t)) {
    uint64_t size = 0;
    for (llvm::Type* e : st->elements()) {
      uint64_t s = uniformSize(e, dl);
      if (s == 0 || (size && s != size)) return 0;
      size = s;
    }
    return size;
  }
  return dl.getTypeAllocSize(t);
}

// The member name at `offset` of the parameter's pointee, from debug info.
std::string memberName(llvm::Argument* arg, uint64_t offset) {
  const llvm::DISubprogram* sp = arg->getParent()->getSubprogram();
  if (!sp) return {};
  for (const llvm::DINode* node : sp->getRetainedNodes()) {
    auto* var = llvm::dyn_cast<llvm::DILocalVariable>(node);
    if (!var || var->getArg() != arg->getArgNo() + 1) continue;
    const llvm::DIType* t = var->getType();
    while (auto* d = llvm::dyn_cast_or_null<llvm::DIDerivedType>(t))
      t = d->getBaseType();  // pointer, const, typedef
    auto* ct = llvm::dyn_cast_or_null<llvm::DICompositeType>(t);
    if (!ct) return {};
    for (const llvm::DINode* e : ct->getElements()) {
      auto* m = llvm::dyn_cast<llvm::DIDerivedType>(e);
      if (m && m->getTag() == llvm::dwarf::DW_TAG_member && !m->isStaticMember() &&
          m->getOffsetInBits() == offset * 8 && !m->getName().empty())
        return m->getName().str();
    }
  }
  return {};
}

}  // namespace

// The struct type the parameter points to, from debug info, when no GEP
// names it (the copy of a whole global struct into it, split per field by
// navion-split-global-structs and folded into offsets by instcombine).
llvm::StructType* parameterStruct(llvm::Argument* arg) {
  const llvm::DISubprogram* sp = arg->getParent()->getSubprogram();
  if (!sp) return nullptr;
  for (const llvm::DINode* node : sp->getRetainedNodes()) {
    auto* var = llvm::dyn_cast<llvm::DILocalVariable>(node);
    if (!var || var->getArg() != arg->getArgNo() + 1) continue;
    const llvm::DIType* t = var->getType();
    while (auto* d = llvm::dyn_cast_or_null<llvm::DIDerivedType>(t)) t = d->getBaseType();
    auto* ct = llvm::dyn_cast_or_null<llvm::DICompositeType>(t);
    if (!ct || ct->getName().empty()) return nullptr;
    std::string qualified = ct->getName().str();
    for (const llvm::DIScope* sc = ct->getScope(); sc; sc = sc->getScope()) {
      if (llvm::isa<llvm::DIFile>(sc) || llvm::isa<llvm::DICompileUnit>(sc)) break;
      if (!sc->getName().empty()) qualified = sc->getName().str() + "::" + qualified;
    }
    const llvm::DataLayout& dl = arg->getParent()->getParent()->getDataLayout();
    for (const char* kind : {"struct.", "class."}) {
      auto* st = llvm::StructType::getTypeByName(arg->getContext(), kind + qualified);
      if (st && !st->isOpaque() && dl.getTypeAllocSize(st) * 8 >= ct->getSizeInBits()) return st;
    }
    // A template's instance ("preint<double>" in the debug info) has an IR
    // name without its arguments ("struct.ns::preint", or "...preint.0" for a
    // second instance): the struct the parameter's field accesses index, of
    // the debug type's size.
    for (const llvm::User* u : arg->users())
      if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(u))
        if (auto* st = llvm::dyn_cast<llvm::StructType>(gep->getSourceElementType()))
          if (!st->isOpaque() && dl.getTypeAllocSize(st) * 8 == ct->getSizeInBits()) return st;
    return nullptr;
  }
  return nullptr;
}

namespace {

struct ArgUse {
  llvm::Instruction* user;
  unsigned field;
  int64_t rel;  // constant-offset uses: bytes from the field's start; -1: a struct GEP; -2: walks
                // field 0
};

// Splits the struct `ptr` points to (at byte `baseOff` of parameter `arg`)
// into per-field bases; true when it did.
bool splitPointer(llvm::Function& top, llvm::Value* ptr, llvm::Argument* arg, uint64_t baseOff,
                  const std::string& prefix, std::map<const llvm::Value*, FieldBase>& bases) {
  const llvm::DataLayout& dl = top.getParent()->getDataLayout();
  llvm::StructType* st = nullptr;
  for (llvm::User* u : ptr->users()) {
    auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(u);
    if (!gep || gep->getPointerOperand() != ptr || gep->getNumIndices() < 2) continue;
    auto* s = llvm::dyn_cast<llvm::StructType>(gep->getSourceElementType());
    if (!s) continue;
    if (st && st != s) {
      st = nullptr;
      break;
    }
    st = s;
  }
  if (!st && ptr == arg) st = parameterStruct(arg);
  if (!st || st->isOpaque() || uniformSize(st, dl) != 0) return false;
  const llvm::StructLayout* sl = dl.getStructLayout(st);
  std::vector<ArgUse> uses;
  std::vector<llvm::GetElementPtrInst*> padding;  // addresses in padding, only stored to
  std::map<unsigned, bool> touched;
  bool ok = true;
  for (llvm::User* u : ptr->users()) {
    auto* inst = llvm::dyn_cast<llvm::Instruction>(u);
    if (!inst) {
      ok = false;
      break;
    }
    if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(inst);
        gep && gep->getPointerOperand() == ptr) {
      if (gep->getSourceElementType() == st && gep->getNumIndices() >= 2) {
        auto* i0 = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(1));
        auto* i1 = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(2));
        if (!i0 || !i1 || !i0->isZero()) {
          ok = false;
          break;
        }
        uses.push_back({gep, unsigned(i1->getZExtValue()), -1});
        touched[unsigned(i1->getZExtValue())] = true;
        continue;
      }
      llvm::APInt off(64, 0);
      llvm::Type* src = gep->getSourceElementType();
      auto* first = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(1));
      uint64_t f0 = dl.getTypeAllocSize(st->getElementType(0));
      // gep [N x T], p, 0, %i or gep T, p, %i (a decayed pointer to field 0's elements)
      bool walksField0 =
          (src->isArrayTy() && first && first->isZero() && dl.getTypeAllocSize(src) <= f0) ||
          (gep->getNumIndices() == 1 && st->getElementType(0)->isArrayTy() &&
           (!src->isAggregateType() || st->getElementType(0)->getArrayElementType() == src) &&
           dl.getTypeAllocSize(src) <= f0);
      if (!gep->hasAllConstantIndices() && walksField0) {
        // gep [N x T], p, 0, %i: walks field 0 (its leading struct index folded away)
        uses.push_back({gep, 0, -2});
        touched[0] = true;
        continue;
      }
      if (!gep->accumulateConstantOffset(dl, off) || off.isNegative() ||
          off.getZExtValue() >= sl->getSizeInBytes()) {
        ok = false;
        break;
      }
      unsigned f = sl->getElementContainingOffset(off.getZExtValue());
      uint64_t fieldEnd = sl->getElementOffset(f) + dl.getTypeAllocSize(st->getElementType(f));
      if (off.getZExtValue() >= fieldEnd) {
        // Padding (a whole-struct copy split by SROA writes it too): stores
        // that stay in it are dropped; anything else there is not a field.
        const uint64_t padEnd =
            f + 1 < st->getNumElements() ? sl->getElementOffset(f + 1) : sl->getSizeInBytes();
        for (llvm::User* uu : gep->users()) {
          auto* s = llvm::dyn_cast<llvm::StoreInst>(uu);
          if (!s || s->getPointerOperand() != gep ||
              off.getZExtValue() + dl.getTypeStoreSize(s->getValueOperand()->getType()) > padEnd)
            ok = false;
        }
        if (!ok) break;
        padding.push_back(gep);
        continue;
      }
      for (llvm::User* uu : gep->users()) {  // loads and stores through it stay inside the field
        llvm::Type* t = nullptr;
        if (auto* l = llvm::dyn_cast<llvm::LoadInst>(uu)) t = l->getType();
        if (auto* s = llvm::dyn_cast<llvm::StoreInst>(uu)) t = s->getValueOperand()->getType();
        if (t && off.getZExtValue() + dl.getTypeStoreSize(t) > fieldEnd) ok = false;
      }
      if (!ok) break;
      uses.push_back({gep, f, int64_t(off.getZExtValue() - sl->getElementOffset(f))});
      touched[f] = true;
      continue;
    }
    uint64_t field0 = dl.getTypeAllocSize(st->getElementType(0));
    if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst);
        ld && dl.getTypeStoreSize(ld->getType()) <= field0) {
      uses.push_back({ld, 0, 0});
      touched[0] = true;
      continue;
    }
    if (auto* s = llvm::dyn_cast<llvm::StoreInst>(inst);
        s && s->getPointerOperand() == ptr &&
        dl.getTypeStoreSize(s->getValueOperand()->getType()) <= field0) {
      uses.push_back({s, 0, 0});
      touched[0] = true;
      continue;
    }
    ok = false;
    break;
  }
  if (!ok || touched.size() < 2) return false;
  for (llvm::GetElementPtrInst* gep : padding) {
    for (llvm::User* uu : llvm::make_early_inc_range(gep->users()))
      llvm::cast<llvm::Instruction>(uu)->eraseFromParent();
    gep->eraseFromParent();
  }
  std::map<unsigned, llvm::Value*> fieldBase;
  llvm::IRBuilder<> eb(&*top.getEntryBlock().getFirstInsertionPt());
  if (auto* pi = llvm::dyn_cast<llvm::Instruction>(ptr)) eb.SetInsertPoint(pi->getNextNode());
  llvm::Type* i8 = llvm::Type::getInt8Ty(top.getContext());
  for (auto& [f, unused] : touched) {
    uint64_t off = sl->getElementOffset(f);
    std::string member = ptr == arg ? memberName(arg, off) : std::string();
    std::string name =
        prefix + "_" + (member.empty() ? "f" + std::to_string(baseOff + off) : member);
    auto* base = llvm::cast<llvm::Instruction>(eb.CreateConstInBoundsGEP1_64(i8, ptr, off, name));
    fieldBase[f] = base;
    bases[base] = {arg, baseOff + off, name};
  }
  for (const ArgUse& u : uses) {
    llvm::Value* base = fieldBase.at(u.field);
    if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(u.user); gep && u.rel == -2) {
      gep->setOperand(0, base);  // the same address, now from field 0's base
    } else if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(u.user)) {
      llvm::IRBuilder<> b(gep);
      llvm::Value* np;
      if (u.rel == -1) {
        std::vector<llvm::Value*> rest = {llvm::ConstantInt::get(gep->getOperand(1)->getType(), 0)};
        for (unsigned i = 3; i < gep->getNumOperands(); ++i) rest.push_back(gep->getOperand(i));
        np = rest.size() == 1
                 ? base
                 : b.CreateGEP(st->getElementType(u.field), base, rest, "", gep->isInBounds());
      } else {
        np = u.rel == 0 ? base : b.CreateConstInBoundsGEP1_64(i8, base, uint64_t(u.rel));
      }
      np->takeName(gep);
      gep->replaceAllUsesWith(np);
      gep->eraseFromParent();
    } else if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(u.user)) {
      ld->setOperand(ld->getPointerOperandIndex(), base);
    } else if (auto* s = llvm::dyn_cast<llvm::StoreInst>(u.user)) {
      s->setOperand(s->getPointerOperandIndex(), base);
    }
  }
  // A field that is itself a struct of mixed fields: one port per its fields.
  for (auto& [f, base] : fieldBase) {
    if (!llvm::isa<llvm::StructType>(st->getElementType(f))) continue;
    const FieldBase fb = bases.at(base);
    if (splitPointer(top, base, arg, fb.offset, fb.name, bases)) bases.erase(base);
  }
  return true;
}

}  // namespace

std::map<const llvm::Value*, FieldBase> splitStructParams(llvm::Function& top) {
  std::map<const llvm::Value*, FieldBase> bases;
  for (llvm::Argument& arg : top.args()) {
    if (!arg.getType()->isPointerTy() || arg.use_empty()) continue;
    std::string name = sourceName(&arg);
    splitPointer(top, &arg, &arg, 0, name.empty() ? "arg" + std::to_string(arg.getArgNo()) : name,
                 bases);
  }
  return bases;
}

}  // namespace rtlgen
