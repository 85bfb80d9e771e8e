#include "fp_lowering.h"

#include <map>
#include <set>
#include <vector>

#include <llvm/ADT/PostOrderIterator.h>
#include <llvm/IR/CFG.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

constexpr const char* kPrefix = "navion.fp64.";

bool isFp(const llvm::Type* t) { return t->isDoubleTy() || t->isFloatTy(); }

class FpLowering {
 public:
  explicit FpLowering(llvm::Function& f) : f_(f), ctx_(f.getContext()) {}

  void run() {
    // Types rtl_gen has no operator for are reported before anything changes.
    for (llvm::Instruction& inst : llvm::instructions(f_)) check(inst);
    // Definitions before uses: blocks in reverse post-order (a dominating
    // block may be laid out after the blocks it dominates).
    std::vector<llvm::Instruction*> work;
    std::set<llvm::BasicBlock*> visited;
    for (llvm::BasicBlock* bb : llvm::ReversePostOrderTraversal<llvm::Function*>(&f_)) {
      visited.insert(bb);
      for (llvm::Instruction& inst : *bb) work.push_back(&inst);
    }
    for (llvm::BasicBlock& bb : f_)  // unreachable blocks, if any are left
      if (!visited.count(&bb))
        for (llvm::Instruction& inst : bb) work.push_back(&inst);
    // Parameters: their bits, once, at the entry.
    llvm::IRBuilder<> eb(&*f_.getEntryBlock().getFirstInsertionPt());
    for (llvm::Argument& a : f_.args()) {
      if (isFp(a.getType()))
        map_[&a] = eb.CreateBitCast(&a, intOf(a.getType()), a.getName() + ".bits");
    }
    // Phis first (their incoming values may be defined later).
    std::vector<llvm::PHINode*> phis;
    for (llvm::BasicBlock& bb : f_)
      for (llvm::PHINode& phi : bb.phis())
        if (isFp(phi.getType())) phis.push_back(&phi);
    for (llvm::PHINode* phi : phis) {
      llvm::IRBuilder<> b(phi);
      map_[phi] =
          b.CreatePHI(intOf(phi->getType()), phi->getNumIncomingValues(), phi->getName() + ".bits");
      dead_.push_back(phi);
    }
    for (llvm::Instruction* inst : work) rewrite(*inst);
    for (llvm::PHINode* phi : phis) {
      auto* np = llvm::cast<llvm::PHINode>(map_.at(phi));
      for (unsigned i = 0; i < phi->getNumIncomingValues(); ++i)
        np->addIncoming(bits(phi->getIncomingValue(i)), phi->getIncomingBlock(i));
    }
    // Remove the floating-point instructions, users first.
    for (auto it = dead_.rbegin(); it != dead_.rend(); ++it) {
      if (!(*it)->use_empty()) (*it)->replaceAllUsesWith(llvm::PoisonValue::get((*it)->getType()));
      (*it)->eraseFromParent();
    }
  }

 private:
  llvm::IntegerType* intOf(llvm::Type* t) {
    return llvm::IntegerType::get(ctx_, t->isDoubleTy() ? 64 : 32);
  }
  llvm::IntegerType* i64() { return llvm::Type::getInt64Ty(ctx_); }
  llvm::IntegerType* i32() { return llvm::Type::getInt32Ty(ctx_); }

  void check(llvm::Instruction& inst) {
    auto anyFloat = [&](llvm::Type* t) { return t->isFloatingPointTy() && !isFp(t); };
    if (anyFloat(inst.getType()) ||
        llvm::any_of(inst.operands(), [&](const llvm::Use& u) { return anyFloat(u->getType()); })) {
      fail(&inst,
           "floating-point types other than double and float (long double, half) are not "
           "synthesizable");
    }
    bool onFloat = inst.getType()->isFloatTy() ||
                   (inst.getNumOperands() > 0 && inst.getOperand(0)->getType()->isFloatTy());
    switch (inst.getOpcode()) {
      case llvm::Instruction::FAdd:
      case llvm::Instruction::FSub:
      case llvm::Instruction::FMul:
      case llvm::Instruction::FDiv:
      case llvm::Instruction::FCmp:
        if (onFloat) {
          fail(&inst, std::string("floating-point arithmetic on float (") + inst.getOpcodeName() +
                          ") is not supported by rtl_gen; compute in double (binary32 values may "
                          "be loaded, stored "
                          "and converted to and from double)");
        }
        break;
      case llvm::Instruction::FRem:
        fail(&inst, "the floating-point remainder (fmod) has no operator in rtl_gen");
      default:
        break;
    }
    if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(&inst)) {
      bool fpCall = isFp(ii->getType()) ||
                    llvm::any_of(ii->args(), [](const llvm::Use& u) { return isFp(u->getType()); });
      if (!fpCall) return;
      switch (ii->getIntrinsicID()) {
        case llvm::Intrinsic::fabs:
        case llvm::Intrinsic::copysign:
          return;
        case llvm::Intrinsic::sqrt:
        case llvm::Intrinsic::fmuladd:
          if (ii->getType()->isFloatTy()) {
            fail(&inst, "floating-point arithmetic on float (" +
                            ii->getCalledFunction()->getName().str() +
                            ") is not supported by rtl_gen; compute in double");
          }
          return;
        case llvm::Intrinsic::fma:
          fail(&inst,
               "a fused multiply-add (fma) has no operator in rtl_gen; write a * b + c, which is "
               "computed as a "
               "multiply and an add with two roundings");
        default:
          fail(&inst, "the floating-point function '" + ii->getCalledFunction()->getName().str() +
                          "' has no operator in rtl_gen");
      }
    }
  }

  // The integer bits of a floating-point value.
  llvm::Value* bits(llvm::Value* v) {
    if (auto it = map_.find(v); it != map_.end()) return it->second;
    if (auto* c = llvm::dyn_cast<llvm::ConstantFP>(v))
      return llvm::ConstantInt::get(ctx_, c->getValueAPF().bitcastToAPInt());
    if (llvm::isa<llvm::PoisonValue>(v)) return llvm::PoisonValue::get(intOf(v->getType()));
    if (llvm::isa<llvm::UndefValue>(v)) return llvm::UndefValue::get(intOf(v->getType()));
    if (auto* c = llvm::dyn_cast<llvm::Constant>(v))
      return llvm::ConstantExpr::getBitCast(c, intOf(v->getType()));
    auto* inst = llvm::dyn_cast<llvm::Instruction>(v);
    fail(inst ? inst : &*llvm::inst_begin(f_),
         "internal: a floating-point value was used before its definition");
  }

  llvm::Value* unit(llvm::IRBuilder<>& b, const std::string& name, llvm::Type* ret,
                    llvm::ArrayRef<llvm::Value*> args) {
    std::vector<llvm::Type*> types;
    for (llvm::Value* a : args) types.push_back(a->getType());
    llvm::FunctionType* ft = llvm::FunctionType::get(ret, types, false);
    llvm::Module* m = f_.getParent();
    llvm::FunctionCallee fc = m->getOrInsertFunction(kPrefix + name, ft);
    if (auto* fn = llvm::dyn_cast<llvm::Function>(fc.getCallee())) {
      fn->setDoesNotThrow();
      fn->setDoesNotAccessMemory();
      fn->setWillReturn();
    }
    return b.CreateCall(fc, args);
  }

  void replace(llvm::Instruction& inst, llvm::Value* intValue) {
    if (isFp(inst.getType())) {
      map_[&inst] = intValue;
    } else {
      inst.replaceAllUsesWith(intValue);
    }
    dead_.push_back(&inst);
  }

  void rewrite(llvm::Instruction& inst) {
    llvm::IRBuilder<> b(&inst);
    b.SetCurrentDebugLocation(inst.getDebugLoc());
    llvm::Type* t = inst.getType();
    auto op = [&](unsigned i) { return bits(inst.getOperand(i)); };
    switch (inst.getOpcode()) {
      case llvm::Instruction::FAdd:
        return replace(inst, unit(b, "add", i64(), {op(0), op(1)}));
      case llvm::Instruction::FSub:
        return replace(inst, unit(b, "sub", i64(), {op(0), op(1)}));
      case llvm::Instruction::FMul:
        return replace(inst, unit(b, "mul", i64(), {op(0), op(1)}));
      case llvm::Instruction::FDiv:
        return replace(inst, unit(b, "div", i64(), {op(0), op(1)}));
      case llvm::Instruction::FNeg: {
        llvm::IntegerType* it = intOf(t);
        return replace(inst,
                       b.CreateXor(op(0), llvm::ConstantInt::get(
                                              it, llvm::APInt::getSignMask(it->getBitWidth()))));
      }
      case llvm::Instruction::FCmp: {
        auto* c = llvm::cast<llvm::FCmpInst>(&inst);
        llvm::CmpInst::Predicate p = c->getPredicate();
        if (p == llvm::CmpInst::FCMP_FALSE) return replace(inst, b.getFalse());
        if (p == llvm::CmpInst::FCMP_TRUE) return replace(inst, b.getTrue());
        return replace(inst,
                       unit(b, "cmp", b.getInt1Ty(), {op(0), op(1), b.getInt32(unsigned(p))}));
      }
      case llvm::Instruction::SIToFP:
      case llvm::Instruction::UIToFP: {
        if (!t->isDoubleTy())
          fail(
              &inst,
              "conversions from integers to float are not supported by rtl_gen; convert to double");
        llvm::Value* x = inst.getOperand(0);
        unsigned w = x->getType()->getIntegerBitWidth();
        bool s = inst.getOpcode() == llvm::Instruction::SIToFP;
        if (w > 64)
          fail(&inst,
               "conversions to double from integers wider than 64 bits are not supported by "
               "rtl_gen");
        // Narrow operands: exact in the 32-bit unit (unsigned ones zero-extended into the signed
        // unit).
        if (w < 32)
          return replace(inst, unit(b, "from_s32", i64(),
                                    {s ? b.CreateSExt(x, i32()) : b.CreateZExt(x, i32())}));
        if (w == 32) return replace(inst, unit(b, s ? "from_s32" : "from_u32", i64(), {x}));
        return replace(inst, unit(b, s ? "from_s64" : "from_u64", i64(),
                                  {s ? b.CreateSExt(x, i64()) : b.CreateZExt(x, i64())}));
      }
      case llvm::Instruction::FPToSI:
      case llvm::Instruction::FPToUI: {
        llvm::Value* x = inst.getOperand(0);
        if (!x->getType()->isDoubleTy())
          fail(&inst,
               "conversions from float to integers are not supported by rtl_gen; convert to double "
               "first");
        unsigned w = t->getIntegerBitWidth();
        bool s = inst.getOpcode() == llvm::Instruction::FPToSI;
        if (w > 64)
          fail(&inst,
               "conversions of double to integers wider than 64 bits are not supported by rtl_gen");
        llvm::Value* r;
        // As the host: narrower results come from the signed 32-bit conversion (cvttsd2si), 33..63
        // bits from the 64-bit one.
        if (w < 32)
          r = unit(b, "to_s32", i32(), {op(0)});
        else if (w == 32)
          r = unit(b, s ? "to_s32" : "to_u32", i32(), {op(0)});
        else if (w < 64)
          r = unit(b, "to_s64", i64(), {op(0)});
        else
          r = unit(b, s ? "to_s64" : "to_u64", i64(), {op(0)});
        return replace(inst, b.CreateTrunc(r, t));
      }
      case llvm::Instruction::FPExt:
        return replace(inst, unit(b, "from_f32", i64(), {op(0)}));
      case llvm::Instruction::FPTrunc:
        return replace(inst, unit(b, "to_f32", i32(), {op(0)}));
      case llvm::Instruction::BitCast: {
        llvm::Value* src = inst.getOperand(0);
        if (isFp(src->getType()) && !isFp(t)) return replace(inst, op(0));
        if (!isFp(src->getType()) && isFp(t)) return replace(inst, src);
        if (isFp(src->getType()) && isFp(t)) return replace(inst, op(0));
        return;
      }
      case llvm::Instruction::Load: {
        auto* ld = llvm::cast<llvm::LoadInst>(&inst);
        if (!isFp(t)) return;
        llvm::LoadInst* nl = b.CreateAlignedLoad(intOf(t), ld->getPointerOperand(), ld->getAlign(),
                                                 ld->isVolatile());
        nl->copyMetadata(*ld, {llvm::LLVMContext::MD_access_group});  // NAVION_INDEPENDENT
        nl->takeName(ld);
        return replace(inst, nl);
      }
      case llvm::Instruction::Store: {
        auto* st = llvm::cast<llvm::StoreInst>(&inst);
        if (!isFp(st->getValueOperand()->getType())) return;
        llvm::StoreInst* ns = b.CreateAlignedStore(
            bits(st->getValueOperand()), st->getPointerOperand(), st->getAlign(), st->isVolatile());
        ns->copyMetadata(*st, {llvm::LLVMContext::MD_access_group});  // NAVION_INDEPENDENT
        dead_.push_back(&inst);
        return;
      }
      case llvm::Instruction::Select: {
        if (!isFp(t)) return;
        return replace(inst, b.CreateSelect(inst.getOperand(0), op(1), op(2), inst.getName()));
      }
      case llvm::Instruction::Ret: {
        auto* ret = llvm::cast<llvm::ReturnInst>(&inst);
        if (ret->getReturnValue() && isFp(ret->getReturnValue()->getType())) {
          ret->setOperand(
              0, b.CreateBitCast(bits(ret->getReturnValue()), ret->getReturnValue()->getType()));
        }
        return;
      }
      case llvm::Instruction::Call: {
        auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(&inst);
        if (!ii) {
          // A sub-module's double or float argument: its bits, as a value of
          // the parameter's type (the callee's port is that wide).
          auto* call = llvm::cast<llvm::CallInst>(&inst);
          for (unsigned a = 0; a < call->arg_size(); ++a) {
            llvm::Value* v = call->getArgOperand(a);
            if (isFp(v->getType()) && !llvm::isa<llvm::Constant>(v))
              call->setArgOperand(a, b.CreateBitCast(bits(v), v->getType()));
          }
          // Its double or float result: the bits on the callee's return port.
          if (isFp(call->getType())) {
            llvm::IRBuilder<> after(call->getNextNode());
            map_[call] = after.CreateBitCast(call, intOf(call->getType()));
          }
          return;
        }
        if (llvm::isa<llvm::DbgInfoIntrinsic>(ii)) {
          // Debug records of floating-point values carry no hardware.
          if (llvm::any_of(ii->args(), [](const llvm::Use& u) {
                auto* mv = llvm::dyn_cast<llvm::MetadataAsValue>(u.get());
                auto* vm = mv ? llvm::dyn_cast<llvm::ValueAsMetadata>(mv->getMetadata()) : nullptr;
                return vm && isFp(vm->getValue()->getType());
              })) {
            dead_.push_back(&inst);
          }
          return;
        }
        switch (ii->getIntrinsicID()) {
          case llvm::Intrinsic::sqrt:
            return replace(inst, unit(b, "sqrt", i64(), {op(0)}));
          case llvm::Intrinsic::fmuladd: {
            llvm::Value* p = unit(b, "mul", i64(), {op(0), op(1)});
            return replace(inst, unit(b, "add", i64(), {p, op(2)}));
          }
          case llvm::Intrinsic::fabs: {
            llvm::IntegerType* it = intOf(t);
            return replace(
                inst, b.CreateAnd(op(0), llvm::ConstantInt::get(
                                             it, ~llvm::APInt::getSignMask(it->getBitWidth()))));
          }
          case llvm::Intrinsic::copysign: {
            llvm::IntegerType* it = intOf(t);
            llvm::APInt s = llvm::APInt::getSignMask(it->getBitWidth());
            return replace(inst, b.CreateOr(b.CreateAnd(op(0), llvm::ConstantInt::get(it, ~s)),
                                            b.CreateAnd(op(1), llvm::ConstantInt::get(it, s))));
          }
          default:
            return;
        }
      }
      default:
        return;
    }
  }

  llvm::Function& f_;
  llvm::LLVMContext& ctx_;
  std::map<llvm::Value*, llvm::Value*> map_;
  std::vector<llvm::Instruction*> dead_;
};

}  // namespace

void lowerFloatingPoint(llvm::Function& top) { FpLowering(top).run(); }

bool isFp64Unit(const llvm::Value* v) {
  auto* call = llvm::dyn_cast<llvm::CallInst>(v);
  const llvm::Function* f = call ? call->getCalledFunction() : nullptr;
  return f && f->getName().startswith(kPrefix);
}

std::string fp64UnitName(const llvm::CallInst* call) {
  return call->getCalledFunction()->getName().drop_front(std::string(kPrefix).size()).str();
}

}  // namespace rtlgen
