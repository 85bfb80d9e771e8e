#include "cdfg.h"

#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>

#include "diagnostics.h"
#include "fp_lowering.h"
#include "kernel_exit.h"
#include "memory_lowering.h"
#include "stream_ports.h"

namespace rtlgen {
namespace {

bool classifyIntrinsic(llvm::IntrinsicInst* ii, CdfgOp& op) {
  switch (ii->getIntrinsicID()) {
    case llvm::Intrinsic::smin:
      op.kind = OpKind::Min;
      op.isSigned = true;
      return true;
    case llvm::Intrinsic::umin:
      op.kind = OpKind::Min;
      return true;
    case llvm::Intrinsic::smax:
      op.kind = OpKind::Max;
      op.isSigned = true;
      return true;
    case llvm::Intrinsic::umax:
      op.kind = OpKind::Max;
      return true;
    case llvm::Intrinsic::abs:
      op.kind = OpKind::Abs;
      return true;
    case llvm::Intrinsic::ctlz:
      op.kind = OpKind::Ctlz;
      return true;
    case llvm::Intrinsic::cttz:
      op.kind = OpKind::Cttz;
      return true;
    case llvm::Intrinsic::ctpop:
      op.kind = OpKind::Ctpop;
      return true;
    case llvm::Intrinsic::bswap:
      op.kind = OpKind::Bswap;
      return true;
    case llvm::Intrinsic::bitreverse:
      op.kind = OpKind::Bitreverse;
      return true;
    case llvm::Intrinsic::fshl:
      op.kind = OpKind::Fshl;
      return true;
    case llvm::Intrinsic::fshr:
      op.kind = OpKind::Fshr;
      return true;
    case llvm::Intrinsic::uadd_sat:
      op.kind = OpKind::UAddSat;
      return true;
    case llvm::Intrinsic::usub_sat:
      op.kind = OpKind::USubSat;
      return true;
    case llvm::Intrinsic::sadd_sat:
      op.kind = OpKind::SAddSat;
      op.isSigned = true;
      return true;
    case llvm::Intrinsic::ssub_sat:
      op.kind = OpKind::SSubSat;
      op.isSigned = true;
      return true;
    default:
      return false;
  }
}

bool isDropped(const llvm::Instruction& inst) {
  if (llvm::isa<llvm::DbgInfoIntrinsic>(inst)) return true;
  if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(&inst)) {
    switch (ii->getIntrinsicID()) {
      case llvm::Intrinsic::lifetime_start:
      case llvm::Intrinsic::lifetime_end:
      case llvm::Intrinsic::assume:
      case llvm::Intrinsic::experimental_noalias_scope_decl:
      case llvm::Intrinsic::donothing:
      case llvm::Intrinsic::sideeffect:
        return true;
      default:
        return false;
    }
  }
  return false;
}

CdfgOp classify(llvm::Instruction& inst) {
  CdfgOp op;
  op.inst = &inst;
  if (inst.getType()->isIntegerTy()) op.width = inst.getType()->getIntegerBitWidth();
  if (inst.getType()->isFloatingPointTy())
    op.width = unsigned(inst.getType()->getPrimitiveSizeInBits());
  switch (inst.getOpcode()) {
    case llvm::Instruction::Add:
      op.kind = OpKind::Add;
      return op;
    case llvm::Instruction::Sub:
      op.kind = OpKind::Sub;
      return op;
    case llvm::Instruction::Mul:
      op.kind = OpKind::Mul;
      return op;
    case llvm::Instruction::UDiv:
      op.kind = OpKind::UDiv;
      return op;
    case llvm::Instruction::SDiv:
      op.kind = OpKind::SDiv;
      op.isSigned = true;
      return op;
    case llvm::Instruction::URem:
      op.kind = OpKind::URem;
      return op;
    case llvm::Instruction::SRem:
      op.kind = OpKind::SRem;
      op.isSigned = true;
      return op;
    case llvm::Instruction::Shl:
      op.kind = OpKind::Shl;
      return op;
    case llvm::Instruction::LShr:
      op.kind = OpKind::LShr;
      return op;
    case llvm::Instruction::AShr:
      op.kind = OpKind::AShr;
      return op;
    case llvm::Instruction::And:
      op.kind = OpKind::And;
      return op;
    case llvm::Instruction::Or:
      op.kind = OpKind::Or;
      return op;
    case llvm::Instruction::Xor:
      op.kind = OpKind::Xor;
      return op;
    case llvm::Instruction::ICmp:
      op.kind = OpKind::ICmp;
      return op;
    case llvm::Instruction::Select:
      op.kind = OpKind::Select;
      return op;
    case llvm::Instruction::ZExt:
      op.kind = OpKind::ZExt;
      return op;
    case llvm::Instruction::SExt:
      op.kind = OpKind::SExt;
      return op;
    case llvm::Instruction::Trunc:
      op.kind = OpKind::Trunc;
      return op;
    case llvm::Instruction::Freeze:
      op.kind = OpKind::Freeze;
      return op;
    case llvm::Instruction::BitCast:  // the bits of a floating-point parameter or return value
      if (inst.getType()->getPrimitiveSizeInBits() !=
          inst.getOperand(0)->getType()->getPrimitiveSizeInBits())
        break;
      op.kind = OpKind::BitCast;
      return op;
    case llvm::Instruction::PHI:
      op.kind = OpKind::Phi;
      return op;
    case llvm::Instruction::Br:
      op.kind = OpKind::Br;
      return op;
    case llvm::Instruction::Switch:
      op.kind = OpKind::Switch;
      return op;
    case llvm::Instruction::Ret:
      op.kind = OpKind::Ret;
      return op;
    case llvm::Instruction::Unreachable:
      op.kind = OpKind::Unreachable;
      return op;
    case llvm::Instruction::Call: {
      auto* call = llvm::cast<llvm::CallInst>(&inst);
      if (isMemoryLoad(call)) {
        op.kind = OpKind::Load;
        op.bank = int(memoryBankOf(call));
        return op;
      }
      if (isMemoryStore(call)) {
        op.kind = OpKind::Store;
        op.bank = int(memoryBankOf(call));
        op.width = memoryStoredValue(call)->getType()->getIntegerBitWidth();
        return op;
      }
      if (kernelExitKind(*call) != KernelExitKind::None) {
        op.kind = OpKind::Exit;
        op.width = 0;
        return op;
      }
      if (isStreamRead(call)) {
        op.kind = OpKind::StreamRead;
        return op;
      }
      if (isStreamWrite(call)) {
        op.kind = OpKind::StreamWrite;
        op.width = 0;
        return op;
      }
      if (llvm::Function* callee = call->getCalledFunction();
          callee && !callee->isDeclaration() && callee->hasFnAttribute(llvm::Attribute::NoInline)) {
        // A NAVION_NO_INLINE function: its module is instantiated (verilog_emitter.cpp).
        for (unsigned a = 0; a < call->arg_size(); ++a) {
          // Arrays were bound to banks by memory lowering (their argument is null now).
          if (llvm::isa<llvm::ConstantPointerNull>(call->getArgOperand(a))) continue;
          // Integers, and double or float values as their bits (the
          // callee's port is as wide as the type, as a top's parameter).
          llvm::Type* t = call->getArgOperand(a)->getType();
          if (!t->isIntegerTy() && !t->isDoubleTy() && !t->isFloatTy())
            fail(callerLocationOf(&inst),
                 "the call to " + sourceName(callee) + " passes parameter " +
                     std::to_string(a + 1) +
                     " as a pointer that is no whole array (or a value of another type); a "
                     "NAVION_NO_INLINE function called outside a dataflow region takes "
                     "integers, double and float values, and whole arrays");
        }
        if (!call->getType()->isVoidTy() && !call->getType()->isIntegerTy() &&
            !call->getType()->isDoubleTy() && !call->getType()->isFloatTy())
          fail(callerLocationOf(&inst), "the call to " + sourceName(callee) +
                                            " returns a value that is not an integer; a "
                                            "NAVION_NO_INLINE function returns integers");
        op.kind = OpKind::SubCall;
        return op;
      }
      if (isFp64Unit(call)) {
        std::string u = fp64UnitName(call);
        if (u == "add")
          op.kind = OpKind::FAdd;
        else if (u == "sub")
          op.kind = OpKind::FSub;
        else if (u == "mul")
          op.kind = OpKind::FMul;
        else if (u == "div")
          op.kind = OpKind::FDiv;
        else if (u == "sqrt")
          op.kind = OpKind::FSqrt;
        else if (u == "cmp")
          op.kind = OpKind::FCmp;
        else if (u.rfind("from_f32", 0) == 0)
          op.kind = OpKind::FFromF32;
        else if (u.rfind("to_f32", 0) == 0)
          op.kind = OpKind::FToF32;
        else if (u.rfind("from_", 0) == 0)
          op.kind = OpKind::FFromInt;
        else if (u.rfind("to_", 0) == 0)
          op.kind = OpKind::FToInt;
        else
          fail(&inst, "internal: unknown binary64 unit '" + u + "'");
        op.isSigned = u.size() > 3 && u[u.size() - 3] == 's';
        return op;
      }
      if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(call); ii && classifyIntrinsic(ii, op))
        return op;
      fail(&inst, "the call to '" +
                      (call->getCalledFunction() ? sourceName(call->getCalledFunction())
                                                 : std::string("?")) +
                      "' has no hardware operator in rtl_gen");
    }
    default:
      break;
  }
  fail(&inst,
       std::string("the operation '") + inst.getOpcodeName() + "' is not supported by rtl_gen");
}

}  // namespace

size_t Cdfg::opCount() const {
  size_t n = 0;
  for (const CdfgBlock& b : blocks) n += b.ops.size();
  return n;
}

Cdfg buildCdfg(llvm::Function& top) {
  Cdfg g;
  g.function = &top;
  for (llvm::BasicBlock& bb : top) {
    g.blockIndex[&bb] = int(g.blocks.size());
    g.blocks.push_back(CdfgBlock{&bb, {}, {}, {}});
  }
  for (CdfgBlock& block : g.blocks) {
    int bi = g.blockIndex[block.bb];
    for (llvm::Instruction& inst : *block.bb) {
      if (isDropped(inst)) continue;
      if (auto* phi = llvm::dyn_cast<llvm::PHINode>(&inst)) {
        if (!phi->getType()->isIntegerTy())
          fail(&inst, "a non-integer value merges here; this is not synthesizable");
        block.phis.push_back(phi);
        continue;
      }
      // The bits of a double or float: a bitcast's, or a sub-module's result.
      bool fpBits = (llvm::isa<llvm::BitCastInst>(inst) ||
                     (llvm::isa<llvm::CallInst>(inst) && !llvm::isa<llvm::IntrinsicInst>(inst))) &&
                    inst.getType()->isFloatingPointTy();
      if (!inst.getType()->isVoidTy() && !inst.getType()->isIntegerTy() && !fpBits) {
        fail(&inst, std::string("the operation '") + inst.getOpcodeName() +
                        "' produces a value of a type rtl_gen cannot build");
      }
      CdfgOp op = classify(inst);
      for (llvm::Value* v : inst.operands()) {
        if (auto* src = llvm::dyn_cast<llvm::Instruction>(v)) {
          auto it = g.opIndex.find(src);
          if (it != g.opIndex.end() && it->second.first == bi) op.deps.push_back(it->second.second);
        }
      }
      g.opIndex[&inst] = {bi, int(block.ops.size())};
      block.ops.push_back(std::move(op));
    }
    for (llvm::BasicBlock* succ : llvm::successors(block.bb))
      block.successors.push_back(g.blockIndex.at(succ));
  }
  return g;
}

}  // namespace rtlgen
