#include "array_partition.h"

#include <map>
#include <optional>
#include <vector>

#include <llvm/Analysis/AssumptionCache.h>
#include <llvm/Analysis/LoopInfo.h>
#include <llvm/Analysis/ScalarEvolution.h>
#include <llvm/Analysis/TargetLibraryInfo.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/IR/Dominators.h>
#include <llvm/Support/KnownBits.h>
#include <llvm/TargetParser/Triple.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/Transforms/Utils/BasicBlockUtils.h>

#include "diagnostics.h"
#include "param_partition.h"

namespace rtlgen {
namespace {

constexpr const char* kMarker = "navion_array_partition_marker";

enum class Kind { Complete = 0, Cyclic = 1, Block = 2 };

struct Request {
  llvm::CallInst* marker = nullptr;
  Kind kind = Kind::Complete;
  uint64_t factor = 0;
};

struct Layout {
  uint64_t banks = 0;
  uint64_t words = 0;  // per bank
  Kind kind = Kind::Complete;
  uint64_t bankOf(uint64_t i) const {
    return kind == Kind::Cyclic ? i % banks : kind == Kind::Block ? i / words : i;
  }
  uint64_t wordOf(uint64_t i) const {
    return kind == Kind::Cyclic ? i / banks : kind == Kind::Block ? i % words : 0;
  }
};

bool isPow2(uint64_t x) { return x && !(x & (x - 1)); }
unsigned log2u(uint64_t x) {
  unsigned k = 0;
  while ((uint64_t(1) << k) < x) ++k;
  return k;
}

std::string kindName(Kind k, uint64_t f) {
  if (k == Kind::Complete) return "complete";
  return std::string(k == Kind::Cyclic ? "cyclic(" : "block(") + std::to_string(f) + ")";
}

// Replaces constant-expression GEPs of a global by instructions, so that every
// access is an instruction of the function.
void expandConstantUses(llvm::GlobalVariable* g) {
  std::vector<llvm::ConstantExpr*> ces;
  for (llvm::User* u : g->users())
    if (auto* ce = llvm::dyn_cast<llvm::ConstantExpr>(u)) ces.push_back(ce);
  for (llvm::ConstantExpr* ce : ces) {
    std::vector<llvm::Use*> uses;
    for (llvm::Use& u : ce->uses()) uses.push_back(&u);
    for (llvm::Use* u : uses) {
      auto* inst = llvm::dyn_cast<llvm::Instruction>(u->getUser());
      if (!inst) continue;
      llvm::Instruction* at = inst;
      if (auto* phi = llvm::dyn_cast<llvm::PHINode>(inst))
        at = phi->getIncomingBlock(*u)->getTerminator();
      llvm::Instruction* ni = ce->getAsInstruction(at);
      u->set(ni);
    }
  }
}

constexpr const char* kAnnotation = "navion.array_partition";

}  // namespace

void encodePartitionMarkers(llvm::Module& module) {
  llvm::Function* marker = module.getFunction(kMarker);
  if (!marker) return;
  llvm::LLVMContext& ctx = module.getContext();
  llvm::Type* ptr = llvm::PointerType::get(ctx, 0);
  llvm::Function* ann =
      llvm::Intrinsic::getDeclaration(&module, llvm::Intrinsic::var_annotation, {ptr, ptr});
  llvm::IRBuilder<> b(ctx);
  llvm::Constant* tag = nullptr;
  std::vector<llvm::CallInst*> calls;
  for (llvm::User* u : marker->users())
    if (auto* call = llvm::dyn_cast<llvm::CallInst>(u)) calls.push_back(call);
  for (llvm::CallInst* call : calls) {
    b.SetInsertPoint(call);
    if (!tag) tag = b.CreateGlobalStringPtr(kAnnotation, "navion.array_partition.tag", 0, &module);
    // The kind and the factor travel as the annotation's line (kind * 2^24 + factor).
    auto* kind = llvm::dyn_cast<llvm::ConstantInt>(call->getArgOperand(1));
    auto* factor = llvm::dyn_cast<llvm::ConstantInt>(call->getArgOperand(2));
    if (!kind || !factor || kind->getZExtValue() > 2 || factor->getZExtValue() >= (1u << 24))
      fail(call,
           "NAVION_ARRAY_PARTITION needs a kind (complete, cyclic, block) and a constant factor "
           "below 2^24");
    uint32_t code = uint32_t(kind->getZExtValue() << 24 | factor->getZExtValue());
    llvm::CallInst* a =
        b.CreateCall(ann, {call->getArgOperand(0), tag, tag, b.getInt32(code),
                           llvm::ConstantPointerNull::get(llvm::PointerType::get(ctx, 0))});
    a->setDebugLoc(call->getDebugLoc());
    call->eraseFromParent();
  }
  if (marker->use_empty()) marker->eraseFromParent();
}

int partitionArrays(llvm::Function& top) {
  std::map<llvm::Value*, Request> requests;
  std::vector<llvm::CallInst*> markers;
  for (llvm::Instruction& inst : llvm::instructions(top))
    if (auto* call = llvm::dyn_cast<llvm::IntrinsicInst>(&inst))
      if (call->getIntrinsicID() == llvm::Intrinsic::var_annotation) {
        auto* gv =
            llvm::dyn_cast<llvm::GlobalVariable>(call->getArgOperand(1)->stripPointerCasts());
        auto* cda = gv && gv->hasInitializer()
                        ? llvm::dyn_cast<llvm::ConstantDataArray>(gv->getInitializer())
                        : nullptr;
        if (cda && cda->isCString() && cda->getAsCString() == kAnnotation) markers.push_back(call);
      }
  for (llvm::CallInst* call : markers) {
    uint64_t code = llvm::cast<llvm::ConstantInt>(call->getArgOperand(3))->getZExtValue();
    auto* kind = llvm::ConstantInt::get(llvm::Type::getInt32Ty(top.getContext()), code >> 24);
    auto* factor =
        llvm::ConstantInt::get(llvm::Type::getInt32Ty(top.getContext()), code & 0xffffff);
    if (!kind || !factor || kind->getZExtValue() > 2)
      fail(call,
           "NAVION_ARRAY_PARTITION needs a kind (complete, cyclic, block) and a constant factor");
    llvm::Value* obj =
        const_cast<llvm::Value*>(llvm::getUnderlyingObject(call->getArgOperand(0), 0));
    Request r{call, Kind(kind->getZExtValue()), factor->getZExtValue()};
    if (r.kind != Kind::Complete && r.factor < 1)
      fail(call, "NAVION_ARRAY_PARTITION: the factor must be at least 1");
    if (requests.count(obj)) fail(call, "this array is partitioned twice");
    if (auto* arg = llvm::dyn_cast<llvm::Argument>(obj)) {
      // A parameter keeps its accesses until memory lowering, which gives
      // each bank its own port (param_partition.h).
      if (!arg->getType()->isPointerTy() || arg->getParent() != &top)
        fail(call,
             "NAVION_ARRAY_PARTITION names a parameter that is not a pointer or array of the top "
             "function");
      if (!recordParamPartition(*arg, int(r.kind), r.factor))
        fail(call, "this parameter is partitioned twice");
      continue;
    }
    if (!llvm::isa<llvm::AllocaInst>(obj) && !llvm::isa<llvm::GlobalVariable>(obj))
      fail(call, "NAVION_ARRAY_PARTITION names something that is not an array rtl_gen can see");
    requests[obj] = r;
  }
  for (llvm::CallInst* call : markers) {
    llvm::Value* arg = call->getArgOperand(0);
    call->eraseFromParent();
    if (auto* ai = llvm::dyn_cast<llvm::Instruction>(arg); ai && ai->use_empty())
      ai->eraseFromParent();
  }

  llvm::LLVMContext& ctx = top.getContext();
  const llvm::DataLayout& dl = top.getParent()->getDataLayout();
  llvm::DominatorTree dt(top);
  llvm::LoopInfo li(dt);
  llvm::TargetLibraryInfoImpl tlii(llvm::Triple(top.getParent()->getTargetTriple()));
  llvm::TargetLibraryInfo tli(tlii);
  llvm::AssumptionCache ac(top);
  llvm::ScalarEvolution se(top, tli, ac, dt, li);
  int count = 0;
  for (auto& [obj, req] : requests) {
    llvm::Type* objType = nullptr;
    std::string name = sourceName(obj);
    if (name.empty()) name = obj->getName().str();
    if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(obj)) objType = a->getAllocatedType();
    if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(obj)) objType = g->getValueType();
    auto* at = llvm::dyn_cast<llvm::ArrayType>(objType);
    if (!at || !(at->getElementType()->isIntegerTy() || at->getElementType()->isDoubleTy()))
      fail(req.marker, "NAVION_ARRAY_PARTITION of '" + name +
                           "': only one-dimensional arrays of integers or doubles are partitioned");
    llvm::Type* elem = at->getElementType();
    const uint64_t D = at->getNumElements();
    const uint64_t esize = dl.getTypeAllocSize(elem);
    Layout lay;
    lay.kind = req.kind;
    if (req.kind == Kind::Complete) {
      lay.banks = D;
      lay.words = 1;
    } else if (req.kind == Kind::Cyclic) {
      lay.banks = std::min(req.factor, D);
      lay.words = (D + lay.banks - 1) / lay.banks;
    } else {
      lay.words = (D + req.factor - 1) / req.factor;
      lay.banks = (D + lay.words - 1) / lay.words;
    }
    const std::string what = "'" + name + "' (" + kindName(req.kind, req.factor) + ")";
    // The banks.
    llvm::ArrayType* bankType = llvm::ArrayType::get(elem, lay.words);
    std::vector<llvm::Value*> banks;
    if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(obj)) {
      for (uint64_t k = 0; k < lay.banks; ++k) {
        auto* na = new llvm::AllocaInst(bankType, a->getAddressSpace(), nullptr, a->getAlign(),
                                        a->getName() + "_p" + std::to_string(k), a);
        na->setDebugLoc(a->getDebugLoc());
        banks.push_back(na);
      }
    } else {
      auto* g = llvm::cast<llvm::GlobalVariable>(obj);
      expandConstantUses(g);
      g->removeDeadConstantUsers();
      for (uint64_t k = 0; k < lay.banks; ++k) {
        llvm::Constant* init = nullptr;
        if (g->hasInitializer()) {
          std::vector<llvm::Constant*> elems;
          for (uint64_t w = 0; w < lay.words; ++w) {
            uint64_t i = req.kind == Kind::Cyclic ? w * lay.banks + k : k * lay.words + w;
            llvm::Constant* e =
                i < D ? g->getInitializer()->getAggregateElement(unsigned(i)) : nullptr;
            elems.push_back(e ? e : llvm::Constant::getNullValue(elem));
          }
          init = llvm::ConstantArray::get(bankType, elems);
        }
        auto* ng = new llvm::GlobalVariable(*top.getParent(), bankType, g->isConstant(),
                                            llvm::GlobalValue::InternalLinkage, init,
                                            g->getName() + "_p" + std::to_string(k));
        ng->setAlignment(g->getAlign());
        banks.push_back(ng);
      }
    }
    // Every access: (pointer user, element index).
    struct Access {
      llvm::Instruction* inst;
      llvm::Value* index;
    };
    std::vector<Access> accesses;
    std::vector<llvm::Instruction*> dead;
    auto addUse = [&](llvm::Instruction* user, llvm::Value* index) {
      auto* ld = llvm::dyn_cast<llvm::LoadInst>(user);
      auto* st = llvm::dyn_cast<llvm::StoreInst>(user);
      if ((ld && ld->getType() == elem) ||
          (st && st->getPointerOperand() != st->getValueOperand() &&
           st->getValueOperand()->getType() == elem)) {
        accesses.push_back({user, index});
        return;
      }
      // A constant store covering several elements (an initializer merged
      // into one wide store): one store per element.
      if (st && elem->isIntegerTy() && llvm::isa<llvm::ConstantInt>(st->getValueOperand()) &&
          llvm::isa<llvm::ConstantInt>(index)) {
        const llvm::APInt& v = llvm::cast<llvm::ConstantInt>(st->getValueOperand())->getValue();
        unsigned eb = unsigned(esize * 8);
        if (v.getBitWidth() % eb == 0 && dl.isLittleEndian()) {
          uint64_t first = llvm::cast<llvm::ConstantInt>(index)->getZExtValue();
          for (unsigned j = 0; j < v.getBitWidth() / eb; ++j) {
            llvm::IRBuilder<> sb(st);
            llvm::Value* part =
                llvm::ConstantInt::get(elem, v.extractBits(elem->getIntegerBitWidth(), j * eb));
            llvm::StoreInst* ns = sb.CreateStore(
                part, llvm::ConstantPointerNull::get(llvm::PointerType::get(ctx, 0)));
            ns->setDebugLoc(st->getDebugLoc());
            accesses.push_back({ns, llvm::ConstantInt::get(index->getType(), first + j)});
          }
          dead.push_back(st);
          return;
        }
      }
      if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(user); ii && ii->isLifetimeStartOrEnd()) {
        dead.push_back(ii);
        return;
      }
      fail(user, "the partitioned array " + what + " is accessed other than one element at a time");
    };
    llvm::Type* i64 = llvm::Type::getInt64Ty(ctx);
    std::vector<llvm::User*> users(obj->user_begin(), obj->user_end());
    for (llvm::User* u : users) {
      auto* inst = llvm::dyn_cast<llvm::Instruction>(u);
      if (!inst)
        fail(req.marker,
             "the partitioned array " + what + " is used in a constant rtl_gen cannot split");
      if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(inst)) {
        llvm::Value* index = nullptr;
        llvm::Type* src = gep->getSourceElementType();
        if (src == objType && gep->getNumIndices() == 2 &&
            llvm::isa<llvm::ConstantInt>(gep->getOperand(1)) &&
            llvm::cast<llvm::ConstantInt>(gep->getOperand(1))->isZero()) {
          index = gep->getOperand(2);
        } else if (src == elem && gep->getNumIndices() == 1) {
          index = gep->getOperand(1);
        } else if (src->isIntegerTy(8) && gep->getNumIndices() == 1 &&
                   llvm::isa<llvm::ConstantInt>(gep->getOperand(1)) &&
                   llvm::cast<llvm::ConstantInt>(gep->getOperand(1))->getZExtValue() % esize == 0) {
          index = llvm::ConstantInt::get(
              i64, llvm::cast<llvm::ConstantInt>(gep->getOperand(1))->getZExtValue() / esize);
        } else {
          fail(gep,
               "the partitioned array " + what + " is addressed in a way rtl_gen does not split");
        }
        std::vector<llvm::User*> gu(gep->user_begin(), gep->user_end());
        for (llvm::User* x : gu) {
          auto* xi = llvm::dyn_cast<llvm::Instruction>(x);
          if (!xi)
            fail(gep,
                 "the partitioned array " + what + " is used in a constant rtl_gen cannot split");
          if (auto* st = llvm::dyn_cast<llvm::StoreInst>(xi); st && st->getValueOperand() == gep)
            fail(st, "a pointer into the partitioned array " + what + " is stored");
          addUse(xi, index);
        }
        dead.push_back(gep);
      } else {
        addUse(inst, llvm::ConstantInt::get(i64, 0));
      }
    }
    for (const Access& acc : accesses) {
      llvm::Instruction* inst = acc.inst;
      llvm::IRBuilder<> b(inst);
      auto bankPtr = [&](llvm::IRBuilder<>& ib, uint64_t k, llvm::Value* word) {
        return ib.CreateInBoundsGEP(bankType, banks[k],
                                    {llvm::ConstantInt::get(word->getType(), 0), word});
      };
      if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(acc.index)) {
        uint64_t i = ci->getZExtValue();
        if (i >= D) fail(inst, "a constant index past the end of the partitioned array " + what);
        llvm::Value* p =
            bankPtr(b, lay.bankOf(i), llvm::ConstantInt::get(ci->getType(), lay.wordOf(i)));
        if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst))
          ld->setOperand(0, p);
        else
          llvm::cast<llvm::StoreInst>(inst)->setOperand(1, p);
        continue;
      }
      llvm::Value* idx = acc.index;
      llvm::Type* it = idx->getType();
      llvm::Value* bank = nullptr;
      llvm::Value* word = nullptr;
      // A variable index that stays in one bank (its range, or its low bits)
      // goes to that bank alone.
      std::optional<uint64_t> fixedBank;
      if (req.kind == Kind::Block || req.kind == Kind::Complete) {
        llvm::ConstantRange range = se.getUnsignedRange(se.getSCEV(idx));
        if (!range.isFullSet() && !range.isWrappedSet() &&
            range.getUnsignedMax().getZExtValue() < D &&
            lay.bankOf(range.getUnsignedMin().getZExtValue()) ==
                lay.bankOf(range.getUnsignedMax().getZExtValue()))
          fixedBank = lay.bankOf(range.getUnsignedMin().getZExtValue());
      } else if (isPow2(lay.banks)) {
        llvm::KnownBits kb = llvm::computeKnownBits(idx, dl);
        unsigned lowBits = log2u(lay.banks);
        if (lowBits == 0 || (kb.Zero | kb.One).extractBits(lowBits, 0).isAllOnes())
          fixedBank = lowBits == 0 ? 0 : kb.One.extractBits(lowBits, 0).getZExtValue();
      }
      if (fixedBank) {
        llvm::Value* w = req.kind == Kind::Complete ? llvm::ConstantInt::get(it, 0)
                         : req.kind == Kind::Block
                             ? b.CreateSub(idx, llvm::ConstantInt::get(it, *fixedBank * lay.words))
                             : b.CreateLShr(idx, llvm::ConstantInt::get(it, log2u(lay.banks)));
        llvm::Value* p = bankPtr(b, *fixedBank, w);
        if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst))
          ld->setOperand(0, p);
        else
          llvm::cast<llvm::StoreInst>(inst)->setOperand(1, p);
        continue;
      }
      if (req.kind == Kind::Complete) {
        bank = idx;
        word = llvm::ConstantInt::get(it, 0);
      } else if (req.kind == Kind::Cyclic) {
        if (!isPow2(lay.banks))
          fail(inst,
               "a variable index into " + what + " needs a division; use a power-of-two factor");
        bank = b.CreateAnd(idx, llvm::ConstantInt::get(it, lay.banks - 1));
        word = b.CreateLShr(idx, llvm::ConstantInt::get(it, log2u(lay.banks)));
      } else {
        if (!isPow2(lay.words))
          fail(inst,
               "a variable index into " + what +
                   " needs a division; choose a factor that makes the banks a power of two long");
        bank = b.CreateLShr(idx, llvm::ConstantInt::get(it, log2u(lay.words)));
        word = b.CreateAnd(idx, llvm::ConstantInt::get(it, lay.words - 1));
      }
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst)) {
        llvm::Value* v = nullptr;
        for (uint64_t k = lay.banks; k-- > 0;) {
          llvm::LoadInst* lk =
              b.CreateLoad(elem, bankPtr(b, k, word), ld->getName() + ".p" + std::to_string(k));
          lk->setDebugLoc(ld->getDebugLoc());
          lk->copyMetadata(*ld, {llvm::LLVMContext::MD_access_group});
          lk->copyMetadata(*ld, {llvm::LLVMContext::MD_access_group});
          v = v ? b.CreateSelect(b.CreateICmpEQ(bank, llvm::ConstantInt::get(it, k)), lk, v) : lk;
        }
        ld->replaceAllUsesWith(v);
        ld->eraseFromParent();
      } else {
        auto* st = llvm::cast<llvm::StoreInst>(inst);
        for (uint64_t k = 0; k < lay.banks; ++k) {
          llvm::IRBuilder<> cb(st);
          llvm::Value* c = cb.CreateICmpEQ(bank, llvm::ConstantInt::get(it, k));
          llvm::Instruction* term = llvm::SplitBlockAndInsertIfThen(c, st, false);
          llvm::IRBuilder<> tb(term);
          llvm::StoreInst* sk = tb.CreateStore(st->getValueOperand(), bankPtr(tb, k, word));
          sk->setDebugLoc(st->getDebugLoc());
          sk->copyMetadata(*st, {llvm::LLVMContext::MD_access_group});
          sk->copyMetadata(*st, {llvm::LLVMContext::MD_access_group});
        }
        st->eraseFromParent();
      }
    }
    // The address computations go last (the accesses use them); which is
    // which is decided before anything is erased.
    std::vector<llvm::Instruction*> deadGeps;
    for (llvm::Instruction* d : dead) {
      if (llvm::isa<llvm::GetElementPtrInst>(d))
        deadGeps.push_back(d);
      else
        d->eraseFromParent();
    }
    for (llvm::Instruction* d : deadGeps) d->eraseFromParent();
    if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(obj)) {
      if (a->use_empty()) a->eraseFromParent();
    } else if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(obj)) {
      g->removeDeadConstantUsers();
      if (g->use_empty()) g->eraseFromParent();
    }
    ++count;
  }
  return count;
}

}  // namespace rtlgen
