#include "global_struct_split.h"

#include <map>
#include <set>
#include <vector>

#include <llvm/Analysis/Utils/Local.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/BinaryFormat/Dwarf.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/DataLayout.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

// The common size of every scalar of `t`, 0 when they differ (then the
// struct is worth splitting).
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

const llvm::DIType* stripDerived(const llvm::DIType* t) {
  while (auto* d = llvm::dyn_cast_or_null<llvm::DIDerivedType>(t)) {
    if (d->getTag() != llvm::dwarf::DW_TAG_typedef &&
        d->getTag() != llvm::dwarf::DW_TAG_const_type &&
        d->getTag() != llvm::dwarf::DW_TAG_volatile_type)
      break;
    t = d->getBaseType();
  }
  return t;
}

// The first instruction among the users of `v` (through constants), for a location.
const llvm::Instruction* someInstruction(const llvm::Value* v, int depth = 0) {
  for (const llvm::User* u : v->users()) {
    if (auto* i = llvm::dyn_cast<llvm::Instruction>(u)) return i;
    if (depth < 8)
      if (const llvm::Instruction* i = someInstruction(u, depth + 1)) return i;
  }
  return nullptr;
}

std::string where(const llvm::Value* v) {
  if (auto* i = llvm::dyn_cast<llvm::Instruction>(v)) return locationOf(i);
  if (const llvm::Instruction* i = someInstruction(v)) return locationOf(i);
  return "<unknown>";
}

class Splitter {
 public:
  Splitter(llvm::GlobalVariable& g, llvm::StructType* st)
      : g_(g), st_(st), dl_(g.getParent()->getDataLayout()), sl_(dl_.getStructLayout(st)) {}

  // Analyses every use; splits wide memory intrinsics and analyses again.
  bool analyse() {
    for (int round = 0; round < 4; ++round) {
      rewrites_.clear();
      spans_.clear();
      merges_.clear();
      splitCopies_.clear();
      why_.clear();
      if (!analyseUses()) return false;
      if (splitCopies_.empty()) return true;
      for (auto& [mi, abs] : splitCopies_) splitCopy(mi, abs);
    }
    return false;
  }

  const std::string& why() const { return why_; }

  // Creates the field globals and rewrites the first-level uses; returns the
  // new globals.
  std::vector<llvm::GlobalVariable*> rewrite() {
    std::set<unsigned> used;
    for (const Rewrite& r : rewrites_) used.insert(r.field);
    for (const Span& sp : spans_)
      for (unsigned f = 0; f < st_->getNumElements(); ++f)
        if (sl_->getElementOffset(f) >= sp.abs && fieldEnd(f) <= sp.abs + sp.bytes) used.insert(f);
    std::map<unsigned, llvm::GlobalVariable*> fields;
    for (unsigned f : used) fields[f] = makeField(f);
    llvm::Type* i8 = llvm::Type::getInt8Ty(g_.getContext());
    for (const Rewrite& r : rewrites_) {
      llvm::GlobalVariable* fg = fields.at(r.field);
      const uint64_t start = sl_->getElementOffset(r.field);
      llvm::User* u = r.use->getUser();
      if (r.kind == Rewrite::Direct) {
        // Field 0 at offset 0: the same address.
        if (auto* c = llvm::dyn_cast<llvm::Constant>(u); c && !llvm::isa<llvm::GlobalValue>(c)) {
          c->handleOperandChange(&g_, fg);
        } else {
          r.use->set(fg);
        }
        continue;
      }
      auto* gep = llvm::cast<llvm::GEPOperator>(u);
      llvm::Constant* cbase = fg;
      if (r.kind == Rewrite::FieldIndex) {
        std::vector<llvm::Value*> rest = {llvm::ConstantInt::get(gep->getOperand(1)->getType(), 0)};
        for (unsigned i = 3; i < gep->getNumOperands(); ++i) rest.push_back(gep->getOperand(i));
        llvm::Type* ft = st_->getElementType(r.field);
        if (auto* ce = llvm::dyn_cast<llvm::ConstantExpr>(gep)) {
          std::vector<llvm::Constant*> crest;
          for (llvm::Value* v : rest) crest.push_back(llvm::cast<llvm::Constant>(v));
          llvm::Constant* nc = crest.size() == 1 ? cbase
                                                 : llvm::ConstantExpr::getGetElementPtr(
                                                       ft, cbase, crest, gep->isInBounds());
          ce->replaceAllUsesWith(nc);
        } else {
          auto* gi = llvm::cast<llvm::GetElementPtrInst>(gep);
          llvm::IRBuilder<> b(gi);
          llvm::Value* np = rest.size() == 1 ? fg : b.CreateGEP(ft, fg, rest, "", gi->isInBounds());
          np->takeName(gi);
          gi->replaceAllUsesWith(np);
          gi->eraseFromParent();
        }
        continue;
      }
      if (r.kind == Rewrite::ConstOffset) {
        const uint64_t rel = r.abs - start;
        llvm::Constant* nc =
            rel == 0 ? cbase
                     : llvm::ConstantExpr::getInBoundsGetElementPtr(
                           i8, cbase,
                           llvm::ConstantInt::get(llvm::Type::getInt64Ty(g_.getContext()), rel));
        if (auto* ce = llvm::dyn_cast<llvm::ConstantExpr>(gep)) {
          ce->replaceAllUsesWith(nc);
        } else {
          auto* gi = llvm::cast<llvm::GetElementPtrInst>(gep);
          gi->replaceAllUsesWith(nc);
          gi->eraseFromParent();
        }
        continue;
      }
      // Run-time indices into a field after the first: its byte offset, rebased.
      auto* gi = llvm::cast<llvm::GetElementPtrInst>(gep);
      if (start == 0) {
        gi->setOperand(0, fg);
        continue;
      }
      llvm::IRBuilder<> b(gi);
      llvm::Value* off = llvm::emitGEPOffset(&b, dl_, gi);
      off = b.CreateSub(off, llvm::ConstantInt::get(off->getType(), start));
      llvm::Value* np = b.CreateInBoundsGEP(i8, fg, off);
      np->takeName(gi);
      gi->replaceAllUsesWith(np);
      gi->eraseFromParent();
    }
    rewriteSpans(fields);
    g_.removeDeadConstantUsers();
    std::vector<llvm::GlobalVariable*> out;
    for (auto& [f, fg] : fields) out.push_back(fg);
    return out;
  }

 private:
  struct Ref {
    int field = 0;      // kMulti: a merge of pointers into several fields
    bool exact = true;  // abs is the byte offset in the global
    int64_t abs = 0;
  };
  static constexpr int kMulti = -1;

  struct Span {
    llvm::CallBase* call;
    int entry;     // the navion.fields entry it came from, -1: argument `arg`
    unsigned arg;  // (entry -1) the argument
    uint64_t abs;  // first byte in the global
    uint64_t bytes;
  };

  struct Rewrite {
    enum Kind { Direct, FieldIndex, ConstOffset, Rebase } kind;
    llvm::Use* use;
    unsigned field;
    uint64_t abs;
  };

  bool block(const llvm::Value* at, const std::string& sentence) {
    if (why_.empty()) why_ = where(at) + ": " + sentence;
    return false;
  }

  uint64_t fieldEnd(unsigned f) const {
    return sl_->getElementOffset(f) + dl_.getTypeAllocSize(st_->getElementType(f));
  }

  std::string fieldName(unsigned f) const {
    if (const llvm::DIType* t = stripDerived(globalType()))
      if (auto* ct = llvm::dyn_cast<llvm::DICompositeType>(t))
        for (const llvm::DINode* e : ct->getElements())
          if (auto* m = llvm::dyn_cast<llvm::DIDerivedType>(e);
              m && m->getTag() == llvm::dwarf::DW_TAG_member && !m->isStaticMember() &&
              m->getOffsetInBits() == sl_->getElementOffset(f) * 8 && !m->getName().empty())
            return m->getName().str();
    return "f" + std::to_string(sl_->getElementOffset(f));
  }

  const llvm::DIType* fieldType(unsigned f) const {
    if (const llvm::DIType* t = stripDerived(globalType()))
      if (auto* ct = llvm::dyn_cast<llvm::DICompositeType>(t))
        for (const llvm::DINode* e : ct->getElements())
          if (auto* m = llvm::dyn_cast<llvm::DIDerivedType>(e);
              m && m->getTag() == llvm::dwarf::DW_TAG_member && !m->isStaticMember() &&
              m->getOffsetInBits() == sl_->getElementOffset(f) * 8)
            return m->getBaseType();
    return nullptr;
  }

  const llvm::DIGlobalVariable* debugVariable() const {
    llvm::SmallVector<llvm::DIGlobalVariableExpression*, 1> exprs;
    g_.getDebugInfo(exprs);
    return exprs.empty() ? nullptr : exprs.front()->getVariable();
  }

  const llvm::DIType* globalType() const {
    const llvm::DIGlobalVariable* v = debugVariable();
    return v ? v->getType() : nullptr;
  }

  std::string displayName() const {
    const llvm::DIGlobalVariable* v = debugVariable();
    return v && !v->getName().empty() ? v->getName().str() : g_.getName().str();
  }

  // The field holding byte `abs`, or -1 outside the struct or in padding.
  int fieldAt(int64_t abs) const {
    if (abs < 0 || uint64_t(abs) >= sl_->getSizeInBytes()) return -1;
    unsigned f = sl_->getElementContainingOffset(uint64_t(abs));
    return uint64_t(abs) < fieldEnd(f) ? int(f) : -1;
  }

  bool inside(unsigned f, int64_t lo, uint64_t bytes) const {
    return lo >= int64_t(sl_->getElementOffset(f)) && uint64_t(lo) + bytes <= fieldEnd(f);
  }

  // A walk `gep T, p, %i` from byte `lo` stays in field f when T is the
  // field's type or the element type of one of its array levels (pointer
  // arithmetic on an array); a walk with another type (the struct's bytes
  // through a char pointer) may reach anywhere.
  bool walksField(unsigned f, llvm::Type* t) const {
    for (llvm::Type* ft = st_->getElementType(f);; ft = ft->getArrayElementType()) {
      if (ft == t) return true;
      if (!ft->isArrayTy()) return false;
    }
  }

  // The byte region a GEP with run-time indices may reach from `abs`: the
  // constant prefix's offset and the size of the type its first run-time
  // index steps over.
  bool variableRegion(llvm::GEPOperator* gep, int64_t abs, int64_t& lo, uint64_t& bytes) const {
    lo = abs;
    llvm::Type* cur = gep->getSourceElementType();
    unsigned i = 1;
    // Index 0 steps over whole source elements.
    if (!llvm::isa<llvm::ConstantInt>(gep->getOperand(1))) {
      bytes = dl_.getTypeAllocSize(cur);
      return true;
    }
    lo += llvm::cast<llvm::ConstantInt>(gep->getOperand(1))->getSExtValue() *
          int64_t(dl_.getTypeAllocSize(cur));
    for (i = 2; i < gep->getNumOperands(); ++i) {
      llvm::Value* idx = gep->getOperand(i);
      if (auto* s = llvm::dyn_cast<llvm::StructType>(cur)) {
        unsigned k = unsigned(llvm::cast<llvm::ConstantInt>(idx)->getZExtValue());
        lo += int64_t(dl_.getStructLayout(s)->getElementOffset(k));
        cur = s->getElementType(k);
        continue;
      }
      llvm::Type* elem = cur->isArrayTy() ? cur->getArrayElementType() : nullptr;
      if (!elem) return false;
      if (!llvm::isa<llvm::ConstantInt>(idx)) {
        bytes = dl_.getTypeAllocSize(cur);
        return true;
      }
      lo +=
          llvm::cast<llvm::ConstantInt>(idx)->getSExtValue() * int64_t(dl_.getTypeAllocSize(elem));
      cur = elem;
    }
    return false;
  }

  bool analyseUses() {
    g_.removeDeadConstantUsers();
    std::vector<llvm::Use*> uses;
    for (llvm::Use& u : g_.uses()) uses.push_back(&u);
    for (llvm::Use* u : uses) {
      llvm::User* user = u->getUser();
      if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(user); gep && u->getOperandNo() == 0) {
        if (!firstGep(gep, u)) return false;
        continue;
      }
      if (llvm::isa<llvm::Constant>(user) && !llvm::isa<llvm::ConstantExpr>(user))
        return block(user, "'" + displayName() + "' is used in the initializer of another global");
      rewrites_.push_back({Rewrite::Direct, u, 0, 0});
      if (!visitUse(*u, Ref{0, true, 0})) return false;
    }
    return true;
  }

  bool firstGep(llvm::GEPOperator* gep, llvm::Use* u) {
    if (gep->getSourceElementType() == st_ && gep->getNumIndices() >= 2) {
      auto* i0 = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(1));
      auto* i1 = llvm::dyn_cast<llvm::ConstantInt>(gep->getOperand(2));
      if (i0 && i1 && i0->isZero()) {
        unsigned f = unsigned(i1->getZExtValue());
        llvm::APInt off(64, 0);
        const bool constant = gep->accumulateConstantOffset(dl_, off);
        rewrites_.push_back({Rewrite::FieldIndex, u, f, 0});
        if (constant) {
          if (!inside(f, off.getSExtValue(), 0) || uint64_t(off.getSExtValue()) > fieldEnd(f))
            return block(
                gep, "an address leaves field '" + fieldName(f) + "' of '" + displayName() + "'");
          return visitUsers(gep, Ref{int(f), true, off.getSExtValue()});
        }
        int64_t lo = 0;
        uint64_t bytes = 0;
        if (!variableRegion(gep, 0, lo, bytes) || !inside(f, lo, bytes))
          return block(
              gep, "an index of '" + displayName() + "' may leave field '" + fieldName(f) + "'");
        return visitUsers(gep, Ref{int(f), false, 0});
      }
    }
    llvm::APInt off(64, 0);
    if (gep->accumulateConstantOffset(dl_, off)) {
      const int f = fieldAt(off.getSExtValue());
      if (f < 0)
        return block(gep, "an address at byte " + std::to_string(off.getSExtValue()) + " of '" +
                              displayName() + "' is in no field");
      rewrites_.push_back({Rewrite::ConstOffset, u, unsigned(f), uint64_t(off.getSExtValue())});
      return visitUsers(gep, Ref{f, true, off.getSExtValue()});
    }
    int64_t lo = 0;
    uint64_t bytes = 0;
    int f = variableRegion(gep, 0, lo, bytes) ? fieldAt(lo) : -1;
    if (f >= 0 && !llvm::isa<llvm::ConstantInt>(gep->getOperand(1)) &&
        !walksField(unsigned(f), gep->getSourceElementType()))
      f = -1;
    if (f < 0 || !inside(unsigned(f), lo, bytes) || !llvm::isa<llvm::GetElementPtrInst>(gep))
      return block(gep, "a run-time index of '" + displayName() + "' may reach several fields");
    rewrites_.push_back({Rewrite::Rebase, u, unsigned(f), 0});
    return visitUsers(gep, Ref{f, false, 0});
  }

  bool visitUsers(llvm::Value* v, Ref r) {
    for (llvm::Use& u : v->uses())
      if (!visitUse(u, r)) return false;
    return true;
  }

  bool visitUse(llvm::Use& use, Ref r) {
    llvm::User* user = use.getUser();
    llvm::Value* v = use.get();
    const std::string fname = r.field == kMulti ? std::string("several fields")
                                                : "field '" + fieldName(unsigned(r.field)) + "'";
    if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(user)) {
      if (use.getOperandNo() != 0)
        return block(user, "an address of '" + displayName() + "' is used as an index");
      if (r.field == kMulti || !r.exact) {
        if (gep->getSourceElementType() == st_)
          return block(user, "a pointer to one of several fields of '" + displayName() +
                                 "' is indexed as the whole struct");
        return visitUsers(gep, Ref{r.field, false, 0});
      }
      llvm::APInt off(64, 0);
      if (gep->accumulateConstantOffset(dl_, off)) {
        const int64_t abs = r.abs + off.getSExtValue();
        const unsigned f = unsigned(r.field);
        if (abs < int64_t(sl_->getElementOffset(f)) || uint64_t(abs) > fieldEnd(f))
          return block(user, "an address leaves " + fname + " of '" + displayName() + "'");
        return visitUsers(gep, Ref{r.field, true, abs});
      }
      int64_t lo = 0;
      uint64_t bytes = 0;
      if (!variableRegion(gep, r.abs, lo, bytes) || !inside(unsigned(r.field), lo, bytes) ||
          (!llvm::isa<llvm::ConstantInt>(gep->getOperand(1)) &&
           !walksField(unsigned(r.field), gep->getSourceElementType())))
        return block(user, "a run-time index may leave " + fname + " of '" + displayName() + "'");
      return visitUsers(gep, Ref{r.field, false, 0});
    }
    if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(user)) {
      if (r.exact && !inside(unsigned(r.field), r.abs, dl_.getTypeStoreSize(ld->getType())))
        return block(user, "a load reads across " + fname + " of '" + displayName() + "'");
      return true;
    }
    if (auto* st = llvm::dyn_cast<llvm::StoreInst>(user)) {
      if (st->getValueOperand() == v)
        return block(user, "an address of '" + displayName() + "' is stored in memory");
      if (r.exact &&
          !inside(unsigned(r.field), r.abs, dl_.getTypeStoreSize(st->getValueOperand()->getType())))
        return block(user, "a store writes across " + fname + " of '" + displayName() + "'");
      return true;
    }
    if (llvm::isa<llvm::PHINode>(user) || llvm::isa<llvm::SelectInst>(user)) {
      if (auto* sel = llvm::dyn_cast<llvm::SelectInst>(user); sel && sel->getCondition() == v)
        return block(user, "an address of '" + displayName() + "' is used as a condition");
      auto [it, inserted] = merges_.insert({user, Ref{r.field, false, 0}});
      if (!inserted) {
        if (it->second.field == r.field || it->second.field == kMulti) return true;
        it->second.field = kMulti;
      }
      return visitUsers(user, it->second);
    }
    if (llvm::isa<llvm::ICmpInst>(user)) return true;
    if (auto* mi = llvm::dyn_cast<llvm::MemIntrinsic>(user)) {
      auto* len = llvm::dyn_cast<llvm::ConstantInt>(mi->getLength());
      if (!r.exact || r.field == kMulti) return true;
      if (!len) return true;  // a run-time length stays in its field, as C requires
      if (inside(unsigned(r.field), r.abs, len->getZExtValue())) return true;
      if (mi->isVolatile())
        return block(user, "a volatile copy spans several fields of '" + displayName() + "'");
      splitCopies_.insert({mi, r.abs});
      return true;
    }
    if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(user)) {
      if (llvm::isa<llvm::DbgInfoIntrinsic>(ii) || ii->isLifetimeStartOrEnd() ||
          ii->getIntrinsicID() == llvm::Intrinsic::var_annotation ||
          ii->getIntrinsicID() == llvm::Intrinsic::ptr_annotation)
        return true;
      return block(user, "an address of '" + displayName() + "' reaches the intrinsic " +
                             ii->getCalledFunction()->getName().str());
    }
    if (auto* call = llvm::dyn_cast<llvm::CallBase>(user)) {
      llvm::Function* callee = call->getCalledFunction();
      if (call->isBundleOperand(&use)) {
        // An entry of a navion.fields bundle (an earlier level's split).
        const llvm::OperandBundleUse bu = call->getOperandBundleForOperand(use.getOperandNo());
        const unsigned k =
            use.getOperandNo() - call->getBundleOpInfoForOperand(use.getOperandNo()).Begin;
        if (bu.getTagName() != kFieldsBundle || k % kFieldsEntry != kFieldsEntry - 1 || !r.exact ||
            r.field == kMulti)
          return block(user, "an address of '" + displayName() + "' reaches an operand bundle");
        const unsigned e = k / kFieldsEntry;
        const uint64_t bytes =
            llvm::cast<llvm::ConstantInt>(bu.Inputs[e * kFieldsEntry + 2])->getZExtValue();
        if (inside(unsigned(r.field), r.abs, bytes)) return true;
        return addSpan(call, int(e), 0, r.abs, bytes);
      }
      if (!callee || !call->isArgOperand(&use))
        return block(user, "an address of '" + displayName() + "' reaches an indirect call");
      if (!r.exact || r.field == kMulti) return true;
      const unsigned a = call->getArgOperandNo(&use);
      uint64_t bytes = callee->getParamDereferenceableBytes(a);
      if (const llvm::DISubprogram* sp = callee->getSubprogram()) {
        if (auto* ty = sp->getType(); ty && ty->getTypeArray().size() > a + 1) {
          const llvm::DIType* pt = stripDerived(ty->getTypeArray()[a + 1]);
          if (auto* d = llvm::dyn_cast_or_null<llvm::DIDerivedType>(pt);
              d && (d->getTag() == llvm::dwarf::DW_TAG_pointer_type ||
                    d->getTag() == llvm::dwarf::DW_TAG_reference_type ||
                    d->getTag() == llvm::dwarf::DW_TAG_rvalue_reference_type))
            if (const llvm::DIType* pointee = stripDerived(d->getBaseType());
                pointee && llvm::isa<llvm::DICompositeType>(pointee))
              bytes = std::max<uint64_t>(bytes, pointee->getSizeInBits() / 8);
        }
      }
      if (bytes && !inside(unsigned(r.field), r.abs, bytes) && isSubmodule(*callee))
        return addSpan(call, -1, a, r.abs, bytes);
      if (bytes && !inside(unsigned(r.field), r.abs, bytes))
        return block(user, "the call to " + sourceName(callee) + " takes a pointer to " +
                               std::to_string(bytes) + " bytes of '" + displayName() +
                               "', more than " + fname + "; pass the fields it uses instead");
      return true;
    }
    if (llvm::isa<llvm::ReturnInst>(user))
      return block(user, "an address of '" + displayName() + "' is returned");
    if (llvm::isa<llvm::PtrToIntInst>(user) ||
        (llvm::isa<llvm::ConstantExpr>(user) &&
         llvm::cast<llvm::ConstantExpr>(user)->getOpcode() == llvm::Instruction::PtrToInt))
      return block(user, "an address of '" + displayName() + "' is converted to an integer");
    return block(user,
                 "an address of '" + displayName() + "' is used in a way rtl_gen does not follow");
  }

  static bool isSubmodule(const llvm::Function& f) {
    return !f.isDeclaration() && f.hasFnAttribute(llvm::Attribute::NoInline);
  }

  // A sub-module call's pointer to bytes [abs, abs + bytes) of the global,
  // over several fields: the argument `arg` (entry -1) or bundle entry
  // `entry`. The span must start at a field and end at one (or at the
  // struct's end, past its padding).
  bool addSpan(llvm::CallBase* call, int entry, unsigned arg, int64_t abs, uint64_t bytes) {
    const int first = fieldAt(abs);
    if (first < 0 || uint64_t(abs) != sl_->getElementOffset(unsigned(first)))
      return block(call, "the call to " + sourceName(call->getCalledFunction()) +
                             " takes a pointer into the middle of a field of '" + displayName() +
                             "'");
    const uint64_t end = uint64_t(abs) + bytes;
    for (unsigned f = unsigned(first); f < st_->getNumElements(); ++f) {
      if (sl_->getElementOffset(f) >= end) break;
      if (fieldEnd(f) > end)
        return block(call, "the call to " + sourceName(call->getCalledFunction()) +
                               " takes a pointer to part of field '" + fieldName(f) + "' of '" +
                               displayName() + "'");
    }
    if (end > sl_->getSizeInBytes())
      return block(call, "the call to " + sourceName(call->getCalledFunction()) +
                             " takes a pointer past the end of '" + displayName() + "'");
    spans_.push_back({call, entry, arg, uint64_t(abs), bytes});
    return true;
  }

  // The calls' spans: one navion.fields entry per field they cover, the
  // arguments they came from null.
  void rewriteSpans(const std::map<unsigned, llvm::GlobalVariable*>& fields) {
    std::map<llvm::CallBase*, std::vector<const Span*>> byCall;
    for (const Span& sp : spans_) byCall[sp.call].push_back(&sp);
    llvm::LLVMContext& ctx = g_.getContext();
    llvm::Type* i32 = llvm::Type::getInt32Ty(ctx);
    llvm::Type* i64 = llvm::Type::getInt64Ty(ctx);
    for (auto& [call, spans] : byCall) {
      std::vector<llvm::Value*> old;
      llvm::SmallVector<llvm::OperandBundleDef, 2> bundles;
      for (unsigned i = 0; i < call->getNumOperandBundles(); ++i) {
        llvm::OperandBundleUse bu = call->getOperandBundleAt(i);
        if (bu.getTagName() == kFieldsBundle)
          old.assign(bu.Inputs.begin(), bu.Inputs.end());
        else
          bundles.emplace_back(bu);
      }
      std::set<int> replaced;
      std::vector<llvm::Value*> inputs;
      auto add = [&](uint64_t arg, uint64_t off, uint64_t bytes, llvm::Value* p) {
        inputs.insert(inputs.end(),
                      {llvm::ConstantInt::get(i32, arg), llvm::ConstantInt::get(i64, off),
                       llvm::ConstantInt::get(i64, bytes), p});
      };
      for (const Span* sp : spans) {
        uint64_t arg = sp->arg, base = 0;
        if (sp->entry >= 0) {
          replaced.insert(sp->entry);
          arg =
              llvm::cast<llvm::ConstantInt>(old[size_t(sp->entry) * kFieldsEntry])->getZExtValue();
          base = llvm::cast<llvm::ConstantInt>(old[size_t(sp->entry) * kFieldsEntry + 1])
                     ->getZExtValue();
        } else {
          call->setArgOperand(sp->arg, llvm::ConstantPointerNull::get(llvm::cast<llvm::PointerType>(
                                           call->getArgOperand(sp->arg)->getType())));
        }
        for (auto& [f, fg] : fields) {
          const uint64_t start = sl_->getElementOffset(f);
          if (start < sp->abs || fieldEnd(f) > sp->abs + sp->bytes) continue;
          add(arg, base + start - sp->abs, dl_.getTypeAllocSize(st_->getElementType(f)), fg);
        }
      }
      for (size_t e = 0; e * kFieldsEntry < old.size(); ++e)
        if (!replaced.count(int(e)))
          inputs.insert(inputs.end(), old.begin() + long(e * kFieldsEntry),
                        old.begin() + long((e + 1) * kFieldsEntry));
      bundles.emplace_back(kFieldsBundle, inputs);
      llvm::CallBase* nc = llvm::CallBase::Create(call, bundles, call);
      nc->takeName(call);
      call->replaceAllUsesWith(nc);
      call->eraseFromParent();
    }
  }

  // One copy of `mi` per field it covers; `abs` is the byte of the global
  // its global-side pointer points at.
  void splitCopy(llvm::MemIntrinsic* mi, int64_t abs) {
    auto* xfer = llvm::dyn_cast<llvm::MemTransferInst>(mi);
    const uint64_t len = llvm::cast<llvm::ConstantInt>(mi->getLength())->getZExtValue();
    const bool globalIsDest = llvm::getUnderlyingObject(mi->getDest(), 0) == &g_;
    llvm::Value* other = globalIsDest ? (xfer ? xfer->getSource() : nullptr) : mi->getDest();
    llvm::IRBuilder<> b(mi);
    llvm::LLVMContext& ctx = g_.getContext();
    llvm::Type* i8 = llvm::Type::getInt8Ty(ctx);
    llvm::Type* i64 = llvm::Type::getInt64Ty(ctx);
    const llvm::Align dAlign = mi->getDestAlign().valueOrOne();
    const llvm::Align sAlign = xfer ? xfer->getSourceAlign().valueOrOne() : llvm::Align(1);
    for (unsigned f = 0; f < st_->getNumElements(); ++f) {
      const int64_t lo = std::max<int64_t>(abs, int64_t(sl_->getElementOffset(f)));
      const int64_t hi = std::min<int64_t>(abs + int64_t(len), int64_t(fieldEnd(f)));
      if (lo >= hi) continue;
      const uint64_t delta = uint64_t(lo - abs);
      llvm::Value* gp =
          llvm::ConstantExpr::getInBoundsGetElementPtr(i8, &g_, llvm::ConstantInt::get(i64, lo));
      // The other side at the field's place, indexed in the field's elements
      // where they divide the distance, so that the copy moves whole
      // elements (navion-lower-mem-intrinsics reads the element size from it).
      llvm::Value* op = other;
      if (other && abs == 0 && len == sl_->getSizeInBytes()) {
        // A copy of the whole struct: the other side is one too, and its
        // fields are reached as the struct's (a struct parameter is then
        // split into one port per field, struct_param_split.h).
        op = b.CreateStructGEP(st_, other, f);
      } else if (other && delta) {
        llvm::Type* et = st_->getElementType(f);
        while (et->isArrayTy()) et = et->getArrayElementType();
        const uint64_t es = dl_.getTypeAllocSize(et);
        op = es && delta % es == 0 ? b.CreateInBoundsGEP(et, other, b.getInt64(delta / es))
                                   : b.CreateInBoundsGEP(i8, other, b.getInt64(delta));
      }
      llvm::Value* dst = globalIsDest ? gp : op;
      llvm::Value* n = b.getInt64(uint64_t(hi - lo));
      if (auto* ms = llvm::dyn_cast<llvm::MemSetInst>(mi)) {
        b.CreateMemSet(dst, ms->getValue(), n, llvm::commonAlignment(dAlign, delta));
      } else {
        llvm::Value* src = globalIsDest ? op : gp;
        if (llvm::isa<llvm::MemMoveInst>(mi))
          b.CreateMemMove(dst, llvm::commonAlignment(dAlign, delta), src,
                          llvm::commonAlignment(sAlign, delta), n);
        else
          b.CreateMemCpy(dst, llvm::commonAlignment(dAlign, delta), src,
                         llvm::commonAlignment(sAlign, delta), n);
      }
    }
    mi->eraseFromParent();
  }

  llvm::GlobalVariable* makeField(unsigned f) {
    llvm::Type* ft = st_->getElementType(f);
    llvm::Constant* init = nullptr;
    if (g_.hasInitializer()) init = g_.getInitializer()->getAggregateElement(f);
    if (!init) init = llvm::Constant::getNullValue(ft);
    const std::string member = fieldName(f);
    auto* fg = new llvm::GlobalVariable(*g_.getParent(), ft, g_.isConstant(),
                                        llvm::GlobalValue::InternalLinkage, init,
                                        g_.getName() + "." + member, &g_);
    fg->setAlignment(llvm::commonAlignment(g_.getAlign().valueOrOne(), sl_->getElementOffset(f)));
    fg->setUnnamedAddr(g_.getUnnamedAddr());
    if (const llvm::DIGlobalVariable* v = debugVariable()) {
      llvm::LLVMContext& ctx = g_.getContext();
      auto* dv = llvm::DIGlobalVariable::getDistinct(
          ctx, v->getScope(), displayName() + "_" + member, "", v->getFile(), v->getLine(),
          const_cast<llvm::DIType*>(fieldType(f)), true, true, nullptr, nullptr, 0, nullptr);
      fg->addDebugInfo(
          llvm::DIGlobalVariableExpression::get(ctx, dv, llvm::DIExpression::get(ctx, {})));
    }
    return fg;
  }

  llvm::GlobalVariable& g_;
  llvm::StructType* st_;
  const llvm::DataLayout& dl_;
  const llvm::StructLayout* sl_;
  std::vector<Rewrite> rewrites_;
  std::vector<Span> spans_;
  std::map<llvm::User*, Ref> merges_;
  std::map<llvm::MemIntrinsic*, int64_t> splitCopies_;
  std::string why_;
};

bool eligible(const llvm::GlobalVariable& g) {
  if (g.isDeclaration() || g.getName().starts_with("llvm.") || g.use_empty()) return false;
  auto* st = llvm::dyn_cast<llvm::StructType>(g.getValueType());
  if (!st || st->isOpaque() || st->getNumElements() < 2) return false;
  return uniformSize(st, g.getParent()->getDataLayout()) == 0;
}

}  // namespace

int splitGlobalStructs(llvm::Module& module) {
  std::vector<llvm::GlobalVariable*> work;
  for (llvm::GlobalVariable& g : module.globals())
    if (eligible(g)) work.push_back(&g);
  int split = 0;
  while (!work.empty()) {
    llvm::GlobalVariable* g = work.back();
    work.pop_back();
    Splitter s(*g, llvm::cast<llvm::StructType>(g->getValueType()));
    if (!s.analyse()) {
      llvm::LLVMContext& ctx = module.getContext();
      g->setMetadata(kSplitBlockedMd, llvm::MDNode::get(ctx, {llvm::MDString::get(ctx, s.why())}));
      continue;
    }
    for (llvm::GlobalVariable* fg : s.rewrite())
      if (eligible(*fg)) work.push_back(fg);
    if (g->use_empty()) g->eraseFromParent();
    ++split;
  }
  return split;
}

std::string splitBlockedReason(const llvm::GlobalVariable& g) {
  if (const llvm::MDNode* md = g.getMetadata(kSplitBlockedMd))
    if (md->getNumOperands() > 0)
      if (auto* s = llvm::dyn_cast<llvm::MDString>(md->getOperand(0))) return s->getString().str();
  return {};
}

}  // namespace rtlgen
