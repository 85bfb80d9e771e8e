#include "struct_copy.h"

#include <numeric>
#include <vector>

#include <llvm/IR/Constants.h>
#include <llvm/IR/DataLayout.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>

#include "struct_param_split.h"

namespace rtlgen {
namespace {

constexpr uint64_t kStraightLineElements = 16;

// The struct type the pointer is known to address as a whole: an alloca or
// global of it, or a GEP whose result is it.
llvm::StructType* structAt(llvm::Value* p) {
  p = p->stripPointerCasts();
  if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(p))
    return a->isArrayAllocation() ? nullptr
                                  : llvm::dyn_cast<llvm::StructType>(a->getAllocatedType());
  if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(p))
    return llvm::dyn_cast<llvm::StructType>(g->getValueType());
  if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(p))
    return llvm::dyn_cast<llvm::StructType>(gep->getResultElementType());
  return nullptr;
}

class StructCopier {
 public:
  StructCopier(llvm::MemIntrinsic* mi, llvm::StructType* st)
      : mi_(mi), st_(st), dl_(mi->getModule()->getDataLayout()), ctx_(mi->getContext()), b_(mi) {
    b_.SetCurrentDebugLocation(mi->getDebugLoc());
    xfer_ = llvm::dyn_cast<llvm::MemTransferInst>(mi);
    set_ = llvm::dyn_cast<llvm::MemSetInst>(mi);
    dstAlign_ = mi->getDestAlign().valueOrOne();
    srcAlign_ = xfer_ ? xfer_->getSourceAlign().valueOrOne() : dstAlign_;
  }

  void run() {
    std::vector<llvm::Value*> path = {llvm::ConstantInt::get(i64(), 0)};
    copy(st_, path, 0);
    mi_->eraseFromParent();
  }

 private:
  llvm::Type* i64() { return llvm::Type::getInt64Ty(ctx_); }
  llvm::Type* i32() { return llvm::Type::getInt32Ty(ctx_); }

  // Copies (or sets) the object of type `t` found at `path` inside the
  // struct; `offset` is its byte offset (for alignments).
  void copy(llvm::Type* t, std::vector<llvm::Value*>& path, uint64_t offset) {
    if (auto* st = llvm::dyn_cast<llvm::StructType>(t)) {
      const llvm::StructLayout* sl = dl_.getStructLayout(st);
      for (unsigned f = 0; f < st->getNumElements(); ++f) {
        path.push_back(llvm::ConstantInt::get(i32(), f));
        copy(st->getElementType(f), path, offset + sl->getElementOffset(f));
        path.pop_back();
      }
      return;
    }
    if (auto* at = llvm::dyn_cast<llvm::ArrayType>(t)) {
      llvm::Type* e = at->getElementType();
      uint64_t es = dl_.getTypeAllocSize(e);
      uint64_t n = at->getNumElements();
      if (n <= kStraightLineElements) {
        for (uint64_t k = 0; k < n; ++k) {
          path.push_back(llvm::ConstantInt::get(i64(), k));
          copy(e, path, offset + k * es);
          path.pop_back();
        }
        return;
      }
      // A counted loop over the array's elements.
      llvm::BasicBlock* pre = b_.GetInsertBlock();
      llvm::BasicBlock* post = pre->splitBasicBlock(b_.GetInsertPoint(), "copy.post");
      llvm::Function* fn = pre->getParent();
      llvm::BasicBlock* loop = llvm::BasicBlock::Create(ctx_, "copy.loop", fn, post);
      pre->getTerminator()->eraseFromParent();
      b_.SetInsertPoint(pre);
      b_.CreateBr(loop);
      b_.SetInsertPoint(loop);
      llvm::PHINode* i = b_.CreatePHI(i64(), 2, "copy.i");
      i->addIncoming(llvm::ConstantInt::get(i64(), 0), pre);
      path.push_back(i);
      // Alignment inside the loop: that of any element.
      copy(e, path, std::gcd(offset, es));
      path.pop_back();
      llvm::Value* next =
          b_.CreateAdd(i, llvm::ConstantInt::get(i64(), 1), "copy.next", true, true);
      i->addIncoming(next, b_.GetInsertBlock());
      b_.CreateCondBr(b_.CreateICmpULT(next, llvm::ConstantInt::get(i64(), n)), loop, post);
      b_.SetInsertPoint(post, post->begin());
      return;
    }
    // A scalar: moved as an integer of its whole bytes.
    uint64_t bytes = dl_.getTypeAllocSize(t);
    llvm::Type* ty =
        t->isIntegerTy() && t->getIntegerBitWidth() == bytes * 8
            ? t
            : static_cast<llvm::Type*>(llvm::IntegerType::get(ctx_, unsigned(bytes * 8)));
    llvm::Value* dst = b_.CreateInBoundsGEP(st_, mi_->getDest(), path);
    llvm::Value* v;
    if (set_) {
      llvm::Value* byte = set_->getValue();
      v = bytes == 1
              ? byte
              : b_.CreateMul(b_.CreateZExt(byte, ty),
                             llvm::ConstantInt::get(ty, llvm::APInt::getSplat(unsigned(bytes * 8),
                                                                              llvm::APInt(8, 1))));
      if (v->getType() != ty) v = b_.CreateTrunc(v, ty);
    } else {
      llvm::Value* src = b_.CreateInBoundsGEP(st_, xfer_->getSource(), path);
      v = b_.CreateAlignedLoad(ty, src, llvm::commonAlignment(srcAlign_, offset));
    }
    b_.CreateAlignedStore(v, dst, llvm::commonAlignment(dstAlign_, offset));
  }

  llvm::MemIntrinsic* mi_;
  llvm::StructType* st_;
  const llvm::DataLayout& dl_;
  llvm::LLVMContext& ctx_;
  llvm::IRBuilder<> b_;
  llvm::MemTransferInst* xfer_ = nullptr;
  llvm::MemSetInst* set_ = nullptr;
  llvm::Align dstAlign_, srcAlign_;
};

// Whether the scalars of `t` differ in size.
bool mixedScalars(llvm::Type* t, const llvm::DataLayout& dl) {
  uint64_t size = 0;
  std::vector<llvm::Type*> work = {t};
  while (!work.empty()) {
    llvm::Type* x = work.back();
    work.pop_back();
    if (auto* at = llvm::dyn_cast<llvm::ArrayType>(x)) {
      work.push_back(at->getElementType());
    } else if (auto* st = llvm::dyn_cast<llvm::StructType>(x)) {
      for (llvm::Type* e : st->elements()) work.push_back(e);
    } else {
      const uint64_t s = dl.getTypeAllocSize(x);
      if (size && s != size) return true;
      size = s;
    }
  }
  return false;
}

}  // namespace

bool lowerStructCopy(llvm::MemIntrinsic* mi) {
  auto* len = llvm::dyn_cast<llvm::ConstantInt>(mi->getLength());
  if (!len) return false;
  auto* xfer = llvm::dyn_cast<llvm::MemTransferInst>(mi);
  if (llvm::isa<llvm::MemMoveInst>(mi)) return false;  // may overlap: element order matters
  const llvm::DataLayout& dl = mi->getModule()->getDataLayout();
  for (llvm::Value* p : {mi->getDest(), xfer ? xfer->getSource() : nullptr}) {
    // Only where one side is a local struct (which the aggregate split may
    // divide): a copy between parameters and globals keeps one counted loop.
    // And where one side is a parameter pointing to a struct of mixed
    // fields, which becomes one port per field (struct_param_split.h).
    if (!p) continue;
    llvm::StructType* st = nullptr;
    if (llvm::isa<llvm::AllocaInst>(p->stripPointerCasts())) {
      st = structAt(p);
    } else if (auto* arg = llvm::dyn_cast<llvm::Argument>(p->stripPointerCasts())) {
      st = parameterStruct(arg);
      if (st && !mixedScalars(st, dl)) st = nullptr;
    }
    if (!st || st->isOpaque() || dl.getTypeAllocSize(st) != len->getZExtValue()) continue;
    if (st->getNumElements() < 2) return false;
    StructCopier(mi, st).run();
    return true;
  }
  return false;
}

}  // namespace rtlgen
