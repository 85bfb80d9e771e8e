#include "pass_pipeline.h"

#include <llvm/Analysis/CGSCCPassManager.h>
#include <llvm/Analysis/ValueTracking.h>
#include <llvm/Support/KnownBits.h>
#include <llvm/Analysis/LoopAnalysisManager.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Instructions.h>
#include <optional>
#include <llvm/IR/Module.h>
#include <llvm/IR/PassManager.h>
#include <llvm/Passes/PassBuilder.h>
#include <llvm/Support/CommandLine.h>
#include <llvm/Support/Error.h>
#include <mutex>
#include <llvm/Transforms/Scalar/LoopUnrollPass.h>
#include <llvm/Transforms/Utils/BasicBlockUtils.h>

#include "aggregate_split.h"
#include "alloca_loads.h"
#include "diagnostics.h"
#include "global_struct_split.h"
#include "pointer_globals.h"
#include "struct_copy.h"

namespace rtlgen {

const char* const kPassPipeline =
    "always-inline,"  // every call inlined (legality.h marks all non-top functions always_inline)
    "globaldce,"      // drop the inlined bodies
    "function("
    "navion-pointer-globals,"  // global/static pointer variables -> byte offsets into their array
    "sroa,early-cse,instcombine,simplifycfg<no-switch-to-lookup>"
    "),"
    "navion-split-global-structs,"  // global structs of mixed fields -> one global per field
    "function("
    "navion-lower-mem-intrinsics,"    // llvm.memcpy/memmove/memset -> typed loops
    "navion-speculate-alloca-loads,"  // load (phi/select of local addresses) -> phi/select of loads
    "navion-widen-punned-allocas,"  // small objects read with several integer types -> one integer
    "sroa,instcombine,"
    "loop-simplify,lcssa,loop(loop-rotate),loop-mssa(licm),loop(indvars),"
    "navion-unroll-forced,"  // full/partial unrolling only where a pragma asks
    "sroa,navion-speculate-alloca-loads,navion-widen-punned-allocas,"
    "navion-split-aggregates,"  // local structs of mixed fields -> one object per field
    "sroa,navion-widen-punned-allocas,sroa,early-cse,instcombine,simplifycfg<no-switch-to-lookup>,"
    "adce"
    ")";

const char* const kCleanupPipeline =
    "function(instcombine,adce,simplifycfg<no-switch-to-lookup>,dce)";

namespace {

// Largest power-of-two access (at most 8 bytes) that divides the length and
// both alignments, so copies move whole elements rather than bytes.
unsigned copyUnit(uint64_t length, uint64_t alignA, uint64_t alignB) {
  unsigned unit = 8;
  while (unit > 1 && (length % unit != 0 || alignA % unit != 0 || alignB % unit != 0)) unit /= 2;
  return unit;
}

constexpr uint64_t kStraightLineUnits = 16;

// Bytes of the scalar elements of the object a pointer points into, when all
// its scalars have one size (arrays of i32, structs of i16...); 0 otherwise.
uint64_t scalarSize(llvm::Type* t, const llvm::DataLayout& dl) {
  while (auto* at = llvm::dyn_cast<llvm::ArrayType>(t)) t = at->getElementType();
  if (auto* st = llvm::dyn_cast<llvm::StructType>(t)) {
    uint64_t size = 0;
    for (llvm::Type* e : st->elements()) {
      uint64_t s = scalarSize(e, dl);
      if (s == 0 || (size && s != size)) return 0;
      size = s;
    }
    return size;
  }
  if (t->isIntegerTy() || t->isFloatingPointTy()) return dl.getTypeAllocSize(t);
  return 0;
}

uint64_t elementSizeOf(llvm::Value* ptr, const llvm::DataLayout& dl) {
  const llvm::Value* obj = llvm::getUnderlyingObject(ptr, 0);
  if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(obj)) return scalarSize(a->getAllocatedType(), dl);
  if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(obj)) return scalarSize(g->getValueType(), dl);
  // A pointer parameter has no element type in the IR: the pointer
  // arithmetic that forms the address (buf + k) tells it.
  if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(ptr)) {
    uint64_t s = scalarSize(gep->getResultElementType(), dl);
    if (s) return s;
  }
  return 0;
}

void lowerOne(llvm::MemIntrinsic* mi) {
  llvm::IRBuilder<> b(mi);
  llvm::LLVMContext& ctx = mi->getContext();
  auto* setInst = llvm::dyn_cast<llvm::MemSetInst>(mi);
  auto* xfer = llvm::dyn_cast<llvm::MemTransferInst>(mi);
  uint64_t dstAlign = mi->getDestAlign().valueOrOne().value();
  uint64_t srcAlign = xfer ? xfer->getSourceAlign().valueOrOne().value() : dstAlign;
  auto* constLen = llvm::dyn_cast<llvm::ConstantInt>(mi->getLength());
  // rtl_gen memories are word-addressed, so the unit follows the element
  // type of the arrays involved; alignment decides only when neither is known.
  const llvm::DataLayout& dl = mi->getModule()->getDataLayout();
  uint64_t eDst = elementSizeOf(mi->getDest(), dl);
  uint64_t eSrc = xfer ? elementSizeOf(xfer->getSource(), dl) : 0;
  uint64_t known = eDst && eSrc ? std::min(eDst, eSrc) : (eDst ? eDst : eSrc);
  uint64_t unit = 1;
  if (constLen) {
    unit = known ? copyUnit(constLen->getZExtValue(), known, known)
                 : copyUnit(constLen->getZExtValue(), dstAlign, srcAlign);
  } else {
    // A run-time length that is a known multiple of the element size (n * sizeof(T)).
    unsigned tz = llvm::computeKnownBits(mi->getLength(), dl).countMinTrailingZeros();
    uint64_t multiple = tz >= 3 ? 8 : uint64_t(1) << tz;
    unit = known ? copyUnit(multiple, known, known) : copyUnit(multiple, dstAlign, srcAlign);
  }
  llvm::Type* ty = llvm::Type::getIntNTy(ctx, unsigned(unit * 8));
  auto wordValue = [&](llvm::IRBuilder<>& ib) -> llvm::Value* {
    llvm::Value* byte = setInst->getValue();
    if (unit == 1) return byte;
    llvm::APInt rep = llvm::APInt::getSplat(unsigned(unit * 8), llvm::APInt(8, 1));
    return ib.CreateMul(ib.CreateZExt(byte, ty), llvm::ConstantInt::get(ty, rep));
  };
  auto emitElement = [&](llvm::IRBuilder<>& ib, llvm::Value* index) {
    llvm::Value* dst = ib.CreateGEP(ty, mi->getDest(), index);
    llvm::Value* v;
    if (setInst) {
      v = wordValue(ib);
    } else {
      llvm::Value* src = ib.CreateGEP(ty, xfer->getSource(), index);
      v = ib.CreateAlignedLoad(ty, src, llvm::Align(std::min<uint64_t>(srcAlign, unit)));
    }
    ib.CreateAlignedStore(v, dst, llvm::Align(std::min<uint64_t>(dstAlign, unit)));
  };
  llvm::Type* i64 = llvm::Type::getInt64Ty(ctx);
  // memmove within one object: the regions may overlap, so the copy must not
  // overwrite source elements before reading them.
  bool overlapping = false;
  if (llvm::isa<llvm::MemMoveInst>(mi)) {
    const llvm::Value* od = llvm::getUnderlyingObject(mi->getDest(), 0);
    const llvm::Value* os = llvm::getUnderlyingObject(xfer->getSource(), 0);
    overlapping = od == os ||
                  !(llvm::isa<llvm::AllocaInst>(od) || llvm::isa<llvm::GlobalVariable>(od) ||
                    llvm::isa<llvm::Argument>(od)) ||
                  !(llvm::isa<llvm::AllocaInst>(os) || llvm::isa<llvm::GlobalVariable>(os) ||
                    llvm::isa<llvm::Argument>(os));
  }
  if (constLen && constLen->getZExtValue() / unit <= kStraightLineUnits) {
    uint64_t n = constLen->getZExtValue() / unit;
    if (overlapping) {
      // Read every element first, then write them all.
      std::vector<llvm::Value*> vals;
      for (uint64_t i = 0; i < n; ++i) {
        llvm::Value* src = b.CreateGEP(ty, xfer->getSource(), llvm::ConstantInt::get(i64, i));
        vals.push_back(
            b.CreateAlignedLoad(ty, src, llvm::Align(std::min<uint64_t>(srcAlign, unit))));
      }
      for (uint64_t i = 0; i < n; ++i) {
        llvm::Value* dst = b.CreateGEP(ty, mi->getDest(), llvm::ConstantInt::get(i64, i));
        b.CreateAlignedStore(vals[i], dst, llvm::Align(std::min<uint64_t>(dstAlign, unit)));
      }
    } else {
      for (uint64_t i = 0; i < n; ++i) emitElement(b, llvm::ConstantInt::get(i64, i));
    }
    mi->eraseFromParent();
    return;
  }
  // A counted loop: pre -> loop -> post.
  llvm::Value* count =
      constLen
          ? static_cast<llvm::Value*>(llvm::ConstantInt::get(i64, constLen->getZExtValue() / unit))
          : b.CreateLShr(b.CreateZExtOrTrunc(mi->getLength(), i64), llvm::Log2_64(unit));
  llvm::BasicBlock* pre = mi->getParent();
  llvm::BasicBlock* post = pre->splitBasicBlock(mi, "mem.post");
  llvm::Function* fn = pre->getParent();
  llvm::BasicBlock* loop = llvm::BasicBlock::Create(ctx, "mem.loop", fn, post);
  pre->getTerminator()->eraseFromParent();
  llvm::IRBuilder<> pb(pre);
  pb.SetCurrentDebugLocation(mi->getDebugLoc());
  // Overlapping memmove: copy backwards when the destination starts after
  // the source (a word-index comparison after memory lowering).
  llvm::Value* backward =
      overlapping ? pb.CreateICmpUGT(mi->getDest(), xfer->getSource(), "mem.backward") : nullptr;
  pb.CreateCondBr(pb.CreateICmpNE(count, llvm::ConstantInt::get(i64, 0)), loop, post);
  llvm::IRBuilder<> lb(loop);
  lb.SetCurrentDebugLocation(mi->getDebugLoc());
  llvm::PHINode* i = lb.CreatePHI(i64, 2, "mem.i");
  i->addIncoming(llvm::ConstantInt::get(i64, 0), pre);
  if (backward) {
    llvm::Value* last = lb.CreateSub(lb.CreateSub(count, llvm::ConstantInt::get(i64, 1)), i);
    emitElement(lb, lb.CreateSelect(backward, last, i, "mem.at"));
  } else {
    emitElement(lb, i);
  }
  llvm::Value* next = lb.CreateAdd(i, llvm::ConstantInt::get(i64, 1), "mem.next", true, true);
  i->addIncoming(next, loop);
  lb.CreateCondBr(lb.CreateICmpULT(next, count), loop, post);
  mi->eraseFromParent();
}

struct LowerMemIntrinsicsPass : llvm::PassInfoMixin<LowerMemIntrinsicsPass> {
  llvm::PreservedAnalyses run(llvm::Function& f, llvm::FunctionAnalysisManager&) {
    std::vector<llvm::MemIntrinsic*> work;
    for (llvm::BasicBlock& bb : f)
      for (llvm::Instruction& inst : bb)
        if (auto* mi = llvm::dyn_cast<llvm::MemIntrinsic>(&inst)) work.push_back(mi);
    for (llvm::MemIntrinsic* mi : work)
      if (!lowerStructCopy(mi)) lowerOne(mi);
    return work.empty() ? llvm::PreservedAnalyses::all() : llvm::PreservedAnalyses::none();
  }
};

// A small local object whose bytes are read and written as different integer
// types at constant offsets (typical of _BitInt fields, whose widths are not
// whole bytes, so SROA leaves them in memory) is turned into one integer of
// the object's size: every store becomes a read-modify-write of that integer
// and every load a shift and truncation. SROA then promotes it to registers.
constexpr uint64_t kWidenMaxBytes = 64;

struct WidenPunnedAllocasPass : llvm::PassInfoMixin<WidenPunnedAllocasPass> {
  struct Use {
    llvm::Instruction* inst;
    uint64_t offset;
  };

  static bool collect(llvm::Value* ptr, uint64_t base, const llvm::DataLayout& dl,
                      std::vector<Use>& uses, std::vector<llvm::Instruction*>& dead) {
    for (llvm::User* u : ptr->users()) {
      auto* inst = llvm::dyn_cast<llvm::Instruction>(u);
      if (!inst) return false;
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(inst)) {
        if (!ld->getType()->isIntegerTy() || ld->isVolatile()) return false;
        uses.push_back({ld, base});
      } else if (auto* st = llvm::dyn_cast<llvm::StoreInst>(inst)) {
        if (st->getPointerOperand() != ptr || !st->getValueOperand()->getType()->isIntegerTy() ||
            st->isVolatile())
          return false;
        uses.push_back({st, base});
      } else if (auto* gep = llvm::dyn_cast<llvm::GetElementPtrInst>(inst)) {
        llvm::APInt off(64, 0);
        if (!gep->accumulateConstantOffset(dl, off) || off.isNegative()) return false;
        if (!collect(gep, base + off.getZExtValue(), dl, uses, dead)) return false;
        dead.push_back(gep);
      } else if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(inst);
                 ii && (ii->isLifetimeStartOrEnd() || llvm::isa<llvm::DbgInfoIntrinsic>(ii))) {
        dead.push_back(ii);
      } else {
        return false;
      }
    }
    return true;
  }

  llvm::PreservedAnalyses run(llvm::Function& f, llvm::FunctionAnalysisManager&) {
    const llvm::DataLayout& dl = f.getParent()->getDataLayout();
    std::vector<llvm::AllocaInst*> allocas;
    for (llvm::Instruction& inst : f.getEntryBlock())
      if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(&inst); a && a->isStaticAlloca())
        allocas.push_back(a);
    bool changed = false;
    for (llvm::AllocaInst* a : allocas) {
      std::optional<llvm::TypeSize> size = a->getAllocationSize(dl);
      if (!size || size->isScalable() || size->getFixedValue() == 0 ||
          size->getFixedValue() > kWidenMaxBytes)
        continue;
      uint64_t bytes = size->getFixedValue();
      std::vector<Use> uses;
      std::vector<llvm::Instruction*> dead;
      if (!collect(a, 0, dl, uses, dead) || uses.empty()) continue;
      bool mixed = false;
      llvm::Type* first = nullptr;
      bool inBounds = true;
      for (const Use& u : uses) {
        llvm::Type* t = llvm::isa<llvm::LoadInst>(u.inst)
                            ? u.inst->getType()
                            : llvm::cast<llvm::StoreInst>(u.inst)->getValueOperand()->getType();
        if (first && t != first) mixed = true;
        if (u.offset != 0) mixed = true;
        // _BitInt(66) and the like: SROA only promotes types without padding bits.
        if (dl.getTypeSizeInBits(t) != dl.getTypeStoreSizeInBits(t)) mixed = true;
        first = first ? first : t;
        if (u.offset + dl.getTypeStoreSize(t) > bytes) inBounds = false;
      }
      if (!mixed || !inBounds) continue;
      llvm::IntegerType* wide = llvm::IntegerType::get(f.getContext(), unsigned(bytes * 8));
      llvm::IRBuilder<> eb(a);
      llvm::AllocaInst* na = eb.CreateAlloca(wide, nullptr, a->getName() + ".bits");
      for (const Use& u : uses) {
        llvm::IRBuilder<> b(u.inst);
        unsigned shift = unsigned(u.offset * 8);
        if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(u.inst)) {
          llvm::Value* all = b.CreateLoad(wide, na);
          llvm::Value* v = b.CreateTrunc(b.CreateLShr(all, shift), ld->getType());
          ld->replaceAllUsesWith(v);
        } else {
          auto* st = llvm::cast<llvm::StoreInst>(u.inst);
          llvm::Value* v = st->getValueOperand();
          unsigned vbits = unsigned(dl.getTypeStoreSize(v->getType()) * 8);
          llvm::APInt mask = llvm::APInt::getBitsSet(unsigned(bytes * 8), shift, shift + vbits);
          llvm::Value* all = b.CreateLoad(wide, na);
          llvm::Value* kept = b.CreateAnd(all, llvm::ConstantInt::get(wide, ~mask));
          llvm::Value* placed = b.CreateShl(b.CreateZExt(v, wide), shift);
          b.CreateStore(b.CreateOr(kept, placed), na);
        }
      }
      for (const Use& u : uses) u.inst->eraseFromParent();
      for (auto it = dead.rbegin(); it != dead.rend(); ++it) {
        if (!(*it)->use_empty())
          (*it)->replaceAllUsesWith(llvm::PoisonValue::get((*it)->getType()));
        (*it)->eraseFromParent();
      }
      if (!a->use_empty()) a->replaceAllUsesWith(llvm::PoisonValue::get(a->getType()));
      a->eraseFromParent();
      // An initial value: the object's bytes are undefined before the first store.
      llvm::IRBuilder<> ib(na->getNextNode());
      ib.CreateStore(llvm::UndefValue::get(wide), na);
      changed = true;
    }
    return changed ? llvm::PreservedAnalyses::none() : llvm::PreservedAnalyses::all();
  }
};

struct SpeculateAllocaLoadsPass : llvm::PassInfoMixin<SpeculateAllocaLoadsPass> {
  llvm::PreservedAnalyses run(llvm::Function& f, llvm::FunctionAnalysisManager&) {
    return speculateAllocaLoads(f) ? llvm::PreservedAnalyses::none()
                                   : llvm::PreservedAnalyses::all();
  }
};

struct PointerGlobalsPass : llvm::PassInfoMixin<PointerGlobalsPass> {
  llvm::PreservedAnalyses run(llvm::Function& f, llvm::FunctionAnalysisManager&) {
    return lowerPointerGlobals(f) ? llvm::PreservedAnalyses::none()
                                  : llvm::PreservedAnalyses::all();
  }
};

struct SplitGlobalStructsPass : llvm::PassInfoMixin<SplitGlobalStructsPass> {
  llvm::PreservedAnalyses run(llvm::Module& m, llvm::ModuleAnalysisManager&) {
    return splitGlobalStructs(m) ? llvm::PreservedAnalyses::none() : llvm::PreservedAnalyses::all();
  }
};

struct SplitAggregatesPass : llvm::PassInfoMixin<SplitAggregatesPass> {
  llvm::PreservedAnalyses run(llvm::Function& f, llvm::FunctionAnalysisManager&) {
    return splitAggregateAllocas(f) ? llvm::PreservedAnalyses::none()
                                    : llvm::PreservedAnalyses::all();
  }
};

}  // namespace

// indvars would widen 32-bit induction variables to 64 bits for a CPU's
// addressing modes; in hardware that only doubles the counters' registers
// and adders, so rtl_gen keeps the source widths.
void setPassOptions() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* argv[] = {"rtl_gen", "--indvars-widen-indvars=false"};
    llvm::cl::ParseCommandLineOptions(int(std::size(argv)), argv, "", &llvm::errs());
  });
}

void runPipeline(llvm::Module& module, const std::string& pipeline) {
  setPassOptions();
  llvm::LoopAnalysisManager lam;
  llvm::FunctionAnalysisManager fam;
  llvm::CGSCCAnalysisManager cgam;
  llvm::ModuleAnalysisManager mam;
  llvm::PassBuilder pb;
  pb.registerPipelineParsingCallback([](llvm::StringRef name, llvm::FunctionPassManager& fpm,
                                        llvm::ArrayRef<llvm::PassBuilder::PipelineElement>) {
    if (name == "navion-lower-mem-intrinsics") {
      fpm.addPass(LowerMemIntrinsicsPass());
      return true;
    }
    if (name == "navion-widen-punned-allocas") {
      fpm.addPass(WidenPunnedAllocasPass());
      return true;
    }
    if (name == "navion-speculate-alloca-loads") {
      fpm.addPass(SpeculateAllocaLoadsPass());
      return true;
    }
    if (name == "navion-pointer-globals") {
      fpm.addPass(PointerGlobalsPass());
      return true;
    }
    if (name == "navion-split-aggregates") {
      fpm.addPass(SplitAggregatesPass());
      return true;
    }
    if (name == "navion-unroll-forced") {
      fpm.addPass(llvm::LoopUnrollPass(llvm::LoopUnrollOptions(2, /*OnlyWhenForced=*/true, false)));
      return true;
    }
    return false;
  });
  pb.registerPipelineParsingCallback([](llvm::StringRef name, llvm::ModulePassManager& mpm,
                                        llvm::ArrayRef<llvm::PassBuilder::PipelineElement>) {
    if (name == "navion-split-global-structs") {
      mpm.addPass(SplitGlobalStructsPass());
      return true;
    }
    return false;
  });
  pb.registerModuleAnalyses(mam);
  pb.registerCGSCCAnalyses(cgam);
  pb.registerFunctionAnalyses(fam);
  pb.registerLoopAnalyses(lam);
  pb.crossRegisterProxies(lam, fam, cgam, mam);
  llvm::ModulePassManager mpm;
  if (llvm::Error err = pb.parsePassPipeline(mpm, pipeline)) {
    throw CompileError("rtl_gen: error: the pass pipeline does not parse: " +
                       llvm::toString(std::move(err)));
  }
  mpm.run(module, mam);
}

}  // namespace rtlgen
