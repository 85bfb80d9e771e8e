#include "param_partition.h"

#include <optional>
#include <string>
#include <vector>

#include <llvm/ADT/MapVector.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>
#include <llvm/Support/KnownBits.h>
#include <llvm/Transforms/Utils/BasicBlockUtils.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

constexpr const char* kAttrPrefix = "navion.partition.";

enum Kind { kComplete = 0, kCyclic = 1, kBlock = 2 };

bool isPow2(uint64_t x) { return x && !(x & (x - 1)); }
unsigned log2u(uint64_t x) {
  unsigned k = 0;
  while ((uint64_t(1) << k) < x) ++k;
  return k;
}

std::string kindName(int k, uint64_t f) {
  if (k == kComplete) return "complete";
  return std::string(k == kCyclic ? "cyclic(" : "block(") + std::to_string(f) + ")";
}

struct Access {
  llvm::Instruction* inst;  // load or store
  llvm::Value* index;       // element index (i64; nullptr: 0)
};

class ParamSplitter {
 public:
  ParamSplitter(llvm::Function& top, llvm::Argument& arg, int kind, uint64_t factor)
      : top_(top), arg_(arg), kind_(kind), factor_(factor), dl_(top.getParent()->getDataLayout()) {
    name_ = sourceName(&arg);
    if (name_.empty()) name_ = arg.getName().str();
    what_ = "the partitioned parameter '" + name_ + "' (" + kindName(kind, factor) + ")";
  }

  void run(std::map<const llvm::Value*, FieldBase>& out) {
    llvm::Instruction* at = &*top_.getEntryBlock().getFirstInsertionPt();
    findType(&arg_);
    if (!elem_) return;
    const uint64_t e = dl_.getTypeAllocSize(elem_);
    elemBytes_ = e;
    collect(&arg_, nullptr, at);
    // The layout.
    uint64_t depth = arg_.getDereferenceableBytes() / e;
    if (kind_ == kCyclic) {
      banks_ = factor_;
      if (depth) banks_ = std::min(banks_, depth);
    } else {
      if (depth == 0)
        fail(accesses_.front().inst,
             what_ + ": " + kindName(kind_, factor_) +
                 " partitioning needs the array's length; declare the parameter as a reference "
                 "to an array (T (&" +
                 name_ + ")[N])");
      if (kind_ == kComplete) {
        banks_ = depth;
        words_ = 1;
      } else {
        words_ = (depth + factor_ - 1) / factor_;
        banks_ = (depth + words_ - 1) / words_;
      }
    }
    if (banks_ < 1) banks_ = 1;
    if (banks_ > 1024) fail(accesses_.front().inst, what_ + " would have more than 1024 banks");
    // The bank bases, in the entry block.
    llvm::IRBuilder<> eb(at);
    llvm::Type* i8 = eb.getInt8Ty();
    for (uint64_t k = 0; k < banks_; ++k) {
      uint64_t offset = kind_ == kCyclic ? k * e : kind_ == kBlock ? k * words_ * e : k * e;
      llvm::Value* base =
          eb.CreateInBoundsGEP(i8, &arg_, eb.getInt64(offset), name_ + "_p" + std::to_string(k));
      FieldBase fb;
      fb.arg = &arg_;
      fb.offset = offset;
      fb.name = name_ + "_p" + std::to_string(k);
      fb.hostStride = kind_ == kCyclic ? banks_ * e : e;
      out[base] = fb;
      bases_.push_back(base);
    }
    for (const Access& a : accesses_) rewrite(a);
    for (auto it = dead_.rbegin(); it != dead_.rend(); ++it)
      if ((*it)->use_empty()) (*it)->eraseFromParent();
  }

 private:
  static llvm::Type* typeOf(llvm::Instruction* inst) {
    if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst)) return ld->getType();
    return llvm::cast<llvm::StoreInst>(inst)->getValueOperand()->getType();
  }

  // The one element type of every access (through GEPs).
  void findType(llvm::Value* p) {
    for (llvm::User* u : p->users()) {
      if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(u)) {
        findType(gep);
        continue;
      }
      auto* inst = llvm::dyn_cast<llvm::Instruction>(u);
      llvm::Type* t = nullptr;
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(u); ld && ld->getPointerOperand() == p)
        t = ld->getType();
      if (auto* st = llvm::dyn_cast<llvm::StoreInst>(u); st && st->getPointerOperand() == p)
        t = st->getValueOperand()->getType();
      if (!t) continue;
      if (!t->isIntegerTy()) fail(inst, what_ + " is accessed with a type that is not an integer");
      if (elem_ && t != elem_)
        fail(inst, what_ + " is read or written with more than one element type");
      elem_ = t;
    }
  }

  llvm::Value* i64(llvm::IRBuilder<>& b, llvm::Value* v) {
    return b.CreateSExtOrTrunc(v, b.getInt64Ty());
  }

  // Every access through `p`, whose element index is `index` (nullptr: 0).
  void collect(llvm::Value* p, llvm::Value* index, llvm::Instruction* at) {
    std::vector<llvm::User*> users(p->user_begin(), p->user_end());
    for (llvm::User* u : users) {
      auto* inst = llvm::dyn_cast<llvm::Instruction>(u);
      if (!inst) fail(at, what_ + " is used in a constant rtl_gen cannot split");
      if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(inst)) {
        llvm::MapVector<llvm::Value*, llvm::APInt> vars;
        llvm::APInt c(64, 0);
        if (!gep->collectOffset(dl_, 64, vars, c))
          fail(gep, "cannot analyse this address into " + what_);
        pendingGeps_.push_back({gep, index, vars, c});
        dead_.push_back(gep);
        continue;
      }
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst); ld && ld->getPointerOperand() == p) {
        accesses_.push_back({ld, index});
        continue;
      }
      if (auto* st = llvm::dyn_cast<llvm::StoreInst>(inst);
          st && st->getPointerOperand() == p && st->getValueOperand() != p) {
        accesses_.push_back({st, index});
        continue;
      }
      if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(inst); ii && ii->isLifetimeStartOrEnd())
        continue;
      if (llvm::isa<llvm::PHINode>(inst) || llvm::isa<llvm::SelectInst>(inst))
        fail(inst, "a pointer into " + what_ +
                       " is carried through a phi or select; index the parameter directly (" +
                       name_ + "[i])");
      fail(inst, what_ + " is used other than by element reads and writes");
    }
    // GEPs: their element index, then their own users.
    while (!pendingGeps_.empty()) {
      Pending g = pendingGeps_.back();
      pendingGeps_.pop_back();
      llvm::IRBuilder<> b(g.gep);
      const int64_t e = int64_t(elemBytes_);
      llvm::Value* index = g.base;
      auto add = [&](llvm::Value* term) { index = index ? b.CreateAdd(index, term) : term; };
      for (auto& [v, scale] : g.vars) {
        int64_t sc = scale.getSExtValue();
        if (sc % e != 0)
          fail(g.gep, "an address into " + what_ + " is not a whole number of elements");
        add(sc / e == 1 ? i64(b, v) : b.CreateMul(i64(b, v), b.getInt64(uint64_t(sc / e))));
      }
      if (g.c.getSExtValue() % e != 0)
        fail(g.gep, "an address into " + what_ + " is not a whole number of elements");
      if (!g.c.isZero()) add(b.getInt64(uint64_t(g.c.getSExtValue() / e)));
      if (!index) index = b.getInt64(0);
      collect(g.gep, index, g.gep);
    }
  }

  void rewrite(const Access& a) {
    llvm::Instruction* inst = a.inst;
    llvm::IRBuilder<> b(inst);
    llvm::Value* idx = a.index ? a.index : static_cast<llvm::Value*>(b.getInt64(0));
    llvm::Type* it = idx->getType();
    auto bankPtr = [&](llvm::IRBuilder<>& ib, uint64_t k, llvm::Value* word) {
      return ib.CreateInBoundsGEP(elem_, bases_[k], word);
    };
    auto setPointer = [&](llvm::Value* p) {
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst))
        ld->setOperand(0, p);
      else
        llvm::cast<llvm::StoreInst>(inst)->setOperand(1, p);
    };
    auto bankOf = [&](uint64_t i) {
      return kind_ == kCyclic ? i % banks_ : kind_ == kBlock ? i / words_ : i;
    };
    auto wordOf = [&](uint64_t i) {
      return kind_ == kCyclic ? i / banks_ : kind_ == kBlock ? i % words_ : 0;
    };
    if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(idx)) {
      int64_t i = ci->getSExtValue();
      if (i < 0) fail(inst, "a negative constant index into " + what_);
      if (kind_ != kCyclic && uint64_t(i) >= banks_ * words_)
        fail(inst, "a constant index past the end of " + what_);
      setPointer(bankPtr(b, bankOf(uint64_t(i)), b.getInt64(wordOf(uint64_t(i)))));
      return;
    }
    if (kind_ == kCyclic && isPow2(banks_)) {
      llvm::KnownBits kb = llvm::computeKnownBits(idx, dl_);
      unsigned low = log2u(banks_);
      if (low == 0 || (kb.Zero | kb.One).extractBits(low, 0).isAllOnes()) {
        uint64_t k = low == 0 ? 0 : kb.One.extractBits(low, 0).getZExtValue();
        setPointer(bankPtr(b, k, b.CreateLShr(idx, llvm::ConstantInt::get(it, low))));
        return;
      }
    }
    llvm::Value* bank = nullptr;
    llvm::Value* word = nullptr;
    if (kind_ == kComplete) {
      bank = idx;
      word = b.getInt64(0);
    } else if (kind_ == kCyclic) {
      if (!isPow2(banks_))
        fail(inst,
             "a variable index into " + what_ + " needs a division; use a power-of-two factor");
      bank = b.CreateAnd(idx, llvm::ConstantInt::get(it, banks_ - 1));
      word = b.CreateLShr(idx, llvm::ConstantInt::get(it, log2u(banks_)));
    } else {
      if (!isPow2(words_))
        fail(inst,
             "a variable index into " + what_ +
                 " needs a division; choose a factor that makes the banks a power of two long");
      bank = b.CreateLShr(idx, llvm::ConstantInt::get(it, log2u(words_)));
      word = b.CreateAnd(idx, llvm::ConstantInt::get(it, words_ - 1));
    }
    if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst)) {
      llvm::Value* v = nullptr;
      for (uint64_t k = banks_; k-- > 0;) {
        llvm::LoadInst* lk =
            b.CreateLoad(elem_, bankPtr(b, k, word), ld->getName() + ".p" + std::to_string(k));
        lk->setDebugLoc(ld->getDebugLoc());
        lk->copyMetadata(*ld, {llvm::LLVMContext::MD_access_group});
        v = v ? b.CreateSelect(b.CreateICmpEQ(bank, llvm::ConstantInt::get(it, k)), lk, v) : lk;
      }
      ld->replaceAllUsesWith(v);
      ld->eraseFromParent();
    } else {
      auto* st = llvm::cast<llvm::StoreInst>(inst);
      for (uint64_t k = 0; k < banks_; ++k) {
        llvm::IRBuilder<> cb(st);
        llvm::Value* c = cb.CreateICmpEQ(bank, llvm::ConstantInt::get(it, k));
        llvm::Instruction* term = llvm::SplitBlockAndInsertIfThen(c, st, false);
        llvm::IRBuilder<> tb(term);
        llvm::StoreInst* sk = tb.CreateStore(st->getValueOperand(), bankPtr(tb, k, word));
        sk->setDebugLoc(st->getDebugLoc());
        sk->copyMetadata(*st, {llvm::LLVMContext::MD_access_group});
      }
      st->eraseFromParent();
    }
  }

  struct Pending {
    llvm::GetElementPtrInst* gep;
    llvm::Value* base;  // element index of the GEP's base (nullptr: 0)
    llvm::MapVector<llvm::Value*, llvm::APInt> vars;
    llvm::APInt c;
  };

  llvm::Function& top_;
  llvm::Argument& arg_;
  int kind_;
  uint64_t factor_;
  const llvm::DataLayout& dl_;
  std::string name_, what_;
  llvm::Type* elem_ = nullptr;
  uint64_t elemBytes_ = 1;
  uint64_t banks_ = 1, words_ = 0;
  std::vector<Access> accesses_;
  std::vector<Pending> pendingGeps_;
  std::vector<llvm::Instruction*> dead_;
  std::vector<llvm::Value*> bases_;
};

}  // namespace

bool recordParamPartition(llvm::Argument& arg, int kind, uint64_t factor) {
  llvm::Function& f = *arg.getParent();
  std::string key = kAttrPrefix + std::to_string(arg.getArgNo());
  if (f.hasFnAttribute(key)) return false;
  f.addFnAttr(key, std::to_string(kind) + ":" + std::to_string(factor));
  return true;
}

std::map<const llvm::Value*, FieldBase> partitionParams(llvm::Function& top) {
  std::map<const llvm::Value*, FieldBase> out;
  for (llvm::Argument& arg : top.args()) {
    std::string key = kAttrPrefix + std::to_string(arg.getArgNo());
    if (!top.hasFnAttribute(key)) continue;
    std::string v = top.getFnAttribute(key).getValueAsString().str();
    top.removeFnAttr(key);
    size_t colon = v.find(':');
    int kind = std::stoi(v.substr(0, colon));
    uint64_t factor = std::stoull(v.substr(colon + 1));
    ParamSplitter(top, arg, kind, factor).run(out);
  }
  return out;
}

}  // namespace rtlgen
