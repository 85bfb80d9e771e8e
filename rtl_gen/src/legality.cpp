#include "legality.h"

#include <set>

#include <llvm/ADT/SCCIterator.h>
#include <llvm/Analysis/CallGraph.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Intrinsics.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/IRBuilder.h>

#include "diagnostics.h"
#include "hierarchy.h"
#include "kernel_exit.h"

namespace rtlgen {
namespace {

bool isHeapFunction(llvm::StringRef name) {
  static const std::set<std::string> heap = {"malloc",
                                             "calloc",
                                             "realloc",
                                             "free",
                                             "_Znwm",
                                             "_Znam",
                                             "_ZdlPv",
                                             "_ZdaPv",
                                             "_ZdlPvm",
                                             "_ZdaPvm",
                                             "_ZnwmSt11align_val_t",
                                             "aligned_alloc"};
  return heap.count(name.str()) != 0;
}

// Intrinsics that carry no hardware (debug info, lifetime markers, hints).
bool isIgnorableIntrinsic(llvm::Intrinsic::ID id) {
  switch (id) {
    case llvm::Intrinsic::dbg_declare:
    case llvm::Intrinsic::dbg_value:
    case llvm::Intrinsic::dbg_label:
    case llvm::Intrinsic::lifetime_start:
    case llvm::Intrinsic::lifetime_end:
    case llvm::Intrinsic::assume:
    case llvm::Intrinsic::experimental_noalias_scope_decl:
    case llvm::Intrinsic::invariant_start:
    case llvm::Intrinsic::invariant_end:
    case llvm::Intrinsic::donothing:
    case llvm::Intrinsic::sideeffect:
      return true;
    default:
      return false;
  }
}

void mapLibraryCalls(llvm::Function& fn) {
  std::vector<llvm::CallInst*> work;
  std::vector<llvm::CallInst*> fpCalls;  // sqrt, fabs, copysign of double: their intrinsics
  for (llvm::Instruction& inst : llvm::instructions(fn)) {
    if (auto* call = llvm::dyn_cast<llvm::CallInst>(&inst)) {
      llvm::Function* callee = call->getCalledFunction();
      if (!callee || !callee->isDeclaration()) continue;
      llvm::StringRef n = callee->getName();
      if ((n == "abs" || n == "labs" || n == "llabs") && call->arg_size() == 1)
        work.push_back(call);
      if ((n == "sqrt" || n == "fabs") && call->arg_size() == 1 && call->getType()->isDoubleTy())
        fpCalls.push_back(call);
      if (n == "copysign" && call->arg_size() == 2 && call->getType()->isDoubleTy())
        fpCalls.push_back(call);
      if (n == "fma" && call->arg_size() == 3 && call->getType()->isDoubleTy())
        fpCalls.push_back(call);  // rejected by fp_lowering with its reason
    }
  }
  // With -fno-builtin, std::memcpy/memset are plain external calls: give them their intrinsic
  // meaning.
  std::vector<llvm::CallInst*> memCalls;
  for (llvm::Instruction& inst : llvm::instructions(fn)) {
    if (auto* call = llvm::dyn_cast<llvm::CallInst>(&inst)) {
      llvm::Function* callee = call->getCalledFunction();
      if (!callee || !callee->isDeclaration() || call->arg_size() != 3) continue;
      llvm::StringRef n = callee->getName();
      if (n == "memcpy" || n == "memmove" || n == "memset") memCalls.push_back(call);
    }
  }
  for (llvm::CallInst* call : memCalls) {
    llvm::IRBuilder<> b(call);
    llvm::StringRef n = call->getCalledFunction()->getName();
    llvm::Value* dst = call->getArgOperand(0);
    llvm::Value* len = call->getArgOperand(2);
    if (n == "memset") {
      b.CreateMemSet(dst, b.CreateTrunc(call->getArgOperand(1), b.getInt8Ty()), len,
                     llvm::MaybeAlign(1));
    } else if (n == "memcpy") {
      b.CreateMemCpy(dst, llvm::MaybeAlign(1), call->getArgOperand(1), llvm::MaybeAlign(1), len);
    } else {
      b.CreateMemMove(dst, llvm::MaybeAlign(1), call->getArgOperand(1), llvm::MaybeAlign(1), len);
    }
    if (!call->use_empty()) call->replaceAllUsesWith(dst);
    call->eraseFromParent();
  }
  for (llvm::CallInst* call : fpCalls) {
    llvm::IRBuilder<> b(call);
    llvm::StringRef n = call->getCalledFunction()->getName();
    llvm::Value* v;
    if (n == "fma") {
      v = b.CreateIntrinsic(
          llvm::Intrinsic::fma, {call->getType()},
          {call->getArgOperand(0), call->getArgOperand(1), call->getArgOperand(2)});
    } else if (n == "copysign") {
      v = b.CreateBinaryIntrinsic(llvm::Intrinsic::copysign, call->getArgOperand(0),
                                  call->getArgOperand(1));
    } else {
      v = b.CreateUnaryIntrinsic(n == "sqrt" ? llvm::Intrinsic::sqrt : llvm::Intrinsic::fabs,
                                 call->getArgOperand(0));
    }
    if (auto* vi = llvm::dyn_cast<llvm::Instruction>(v)) vi->setDebugLoc(call->getDebugLoc());
    call->replaceAllUsesWith(v);
    call->eraseFromParent();
  }
  for (llvm::CallInst* call : work) {
    llvm::IRBuilder<> b(call);
    llvm::Value* v =
        b.CreateBinaryIntrinsic(llvm::Intrinsic::abs, call->getArgOperand(0), b.getFalse());
    call->replaceAllUsesWith(v);
    call->eraseFromParent();
  }
}

void checkCalls(llvm::Function& fn) {
  for (llvm::Instruction& inst : llvm::instructions(fn)) {
    if (llvm::isa<llvm::InvokeInst>(inst) || llvm::isa<llvm::LandingPadInst>(inst) ||
        llvm::isa<llvm::ResumeInst>(inst)) {
      fail(&inst, "exception handling in " + sourceName(&fn) + " is not synthesizable");
    }
    auto* call = llvm::dyn_cast<llvm::CallBase>(&inst);
    if (!call) continue;
    if (call->isInlineAsm())
      fail(&inst, "inline assembly in " + sourceName(&fn) + " is not synthesizable");
    llvm::Function* callee = call->getCalledFunction();
    if (!callee) {
      fail(&inst, "a call through a function pointer (or a virtual call) in " + sourceName(&fn) +
                      " is not synthesizable");
    }
    if (callee->isIntrinsic() || isRtlGenBuiltin(*callee)) continue;
    if (isHeapFunction(callee->getName())) {
      fail(&inst, "heap allocation (" + sourceName(callee) + ") in " + sourceName(&fn) +
                      " is not synthesizable");
    }
    // The end of the kernel with a status (kernel_exit.h).
    if (kernelExitKind(*call) != KernelExitKind::None) continue;
    if (callee->getName().startswith("__cxa_guard_")) {
      fail(&inst, "a static local variable of " + sourceName(&fn) +
                      " with a run-time initializer is not synthesizable (hardware has no "
                      "first-call phase); initialize it with a constant");
    }
    if (callee->getName().startswith("__atomic_") || callee->getName().startswith("__sync_")) {
      fail(callerLocationOf(&inst), "atomic operations (std::atomic, __atomic builtins) in " +
                                        sourceName(&fn) +
                                        " are not synthesizable; the kernel is one thread: use "
                                        "a plain variable");
    }
    if (callee->getName().startswith("__cxa_throw") ||
        callee->getName().startswith("__cxa_allocate_exception")) {
      fail(&inst, "throwing an exception in " + sourceName(&fn) + " is not synthesizable");
    }
    if (callee->isDeclaration()) {
      fail(&inst, "the call to '" + sourceName(callee) + "' in " + sourceName(&fn) +
                      " has no definition in the kernel sources, so it cannot be synthesized");
    }
  }
}

}  // namespace

llvm::Function* prepareForInlining(llvm::Module& module, const std::string& topName) {
  llvm::Function* top = findFunction(module, topName);
  // A process compiled on its own may be a static function: keep it.
  top->setLinkage(llvm::GlobalValue::ExternalLinkage);
  top->setVisibility(llvm::GlobalValue::DefaultVisibility);
  std::set<llvm::Function*> kept;
  for (llvm::Function* f : keptCallees(module, *top)) kept.insert(f);

  // Reachable functions from the top, and recursion among them.
  llvm::CallGraph cg(module);
  std::set<llvm::Function*> reachable;
  std::vector<llvm::Function*> stack = {top};
  while (!stack.empty()) {
    llvm::Function* f = stack.back();
    stack.pop_back();
    if (!f || f->isDeclaration() || kept.count(f) || !reachable.insert(f).second) continue;
    mapLibraryCalls(*f);
    checkCalls(*f);
    for (llvm::Instruction& inst : llvm::instructions(*f))
      if (auto* call = llvm::dyn_cast<llvm::CallBase>(&inst))
        stack.push_back(call->getCalledFunction());
  }
  for (auto it = llvm::scc_begin(&cg); !it.isAtEnd(); ++it) {
    const std::vector<llvm::CallGraphNode*>& scc = *it;
    for (llvm::CallGraphNode* node : scc) {
      llvm::Function* f = node->getFunction();
      if (!f || !reachable.count(f)) continue;
      bool recursive = scc.size() > 1 || it.hasCycle();
      if (!recursive) continue;
      // Report the call that closes the cycle.
      for (llvm::Instruction& inst : llvm::instructions(*f)) {
        auto* call = llvm::dyn_cast<llvm::CallBase>(&inst);
        if (!call || !call->getCalledFunction()) continue;
        for (llvm::CallGraphNode* other : scc) {
          if (other->getFunction() == call->getCalledFunction()) {
            fail(&inst, "recursion in " + sourceName(f) + " is not synthesizable");
          }
        }
      }
      fail(locationOf(f), "recursion in " + sourceName(f) + " is not synthesizable");
    }
  }

  // Functions the top never reaches, through kept callees or not (in a
  // sub-module's copy of the module: its caller and its siblings), lose their
  // bodies, so that always-inline does not inline a whole design into a
  // function that globaldce then drops.
  std::set<llvm::Function*> used;
  stack = {top};
  while (!stack.empty()) {
    llvm::Function* f = stack.back();
    stack.pop_back();
    if (!f || f->isDeclaration() || !used.insert(f).second) continue;
    for (llvm::Instruction& inst : llvm::instructions(*f))
      if (auto* call = llvm::dyn_cast<llvm::CallBase>(&inst))
        stack.push_back(call->getCalledFunction());
  }
  for (llvm::Function& fn : module) {
    if (fn.isDeclaration() || used.count(&fn)) continue;
    fn.deleteBody();
  }

  for (llvm::Function& fn : module) {
    if (fn.isDeclaration()) continue;
    fn.removeFnAttr(llvm::Attribute::OptimizeNone);
    fn.removeFnAttr(llvm::Attribute::NoInline);
    if (&fn == top) continue;
    if (kept.count(&fn)) {
      // Compiled as a module of its own; the caller instantiates it.
      fn.addFnAttr(llvm::Attribute::NoInline);
      fn.setLinkage(llvm::GlobalValue::ExternalLinkage);
      fn.setVisibility(llvm::GlobalValue::DefaultVisibility);
      continue;
    }
    fn.addFnAttr(llvm::Attribute::AlwaysInline);
    fn.setLinkage(llvm::GlobalValue::InternalLinkage);
  }
  // Global constructors would run before the kernel natively; hardware has no such phase.
  if (llvm::GlobalVariable* ctors = module.getGlobalVariable("llvm.global_ctors")) {
    if (!ctors->use_empty() || ctors->hasInitializer()) {
      if (auto* arr = llvm::dyn_cast<llvm::ConstantArray>(ctors->getInitializer());
          arr && arr->getNumOperands() > 0) {
        throw CompileError(locationOf(top) +
                           ": error: the kernel has global objects with dynamic initialization; "
                           "initialize globals with constants instead");
      }
    }
  }
  return top;
}

void checkSynthesizable(llvm::Function& top) {
  checkCalls(top);
  for (llvm::Instruction& inst : llvm::instructions(top)) {
    if (inst.getType()->isVectorTy())
      fail(&inst, "vector operations are not synthesizable; build without vectorization");
    if (auto* alloca = llvm::dyn_cast<llvm::AllocaInst>(&inst)) {
      if (!alloca->isStaticAlloca() && !llvm::isa<llvm::ConstantInt>(alloca->getArraySize())) {
        fail(&inst, "a variable-length array in " + sourceName(&top) +
                        " is not synthesizable; give it a constant size");
      }
    }
    if (llvm::isa<llvm::VAArgInst>(inst)) fail(&inst, "variadic arguments are not synthesizable");
    if (inst.isAtomic()) {
      fail(callerLocationOf(&inst), "atomic operations (std::atomic, __atomic builtins) in " +
                                        sourceName(&top) +
                                        " are not synthesizable; the kernel is one thread: use "
                                        "a plain variable");
    }
    if (auto* call = llvm::dyn_cast<llvm::CallBase>(&inst)) {
      if (auto* intr = llvm::dyn_cast<llvm::IntrinsicInst>(call);
          intr && isIgnorableIntrinsic(intr->getIntrinsicID())) {
        continue;
      }
      if (kernelExitKind(*call) != KernelExitKind::None) continue;
      if (call->getCalledFunction() &&
          (isRtlGenBuiltin(*call->getCalledFunction()) ||
           call->getCalledFunction()->hasFnAttribute(llvm::Attribute::NoInline)))
        continue;
      if (call->getCalledFunction() && !call->getCalledFunction()->isIntrinsic()) {
        fail(&inst,
             "the call to '" + sourceName(call->getCalledFunction()) + "' could not be inlined");
      }
    }
  }
}

}  // namespace rtlgen
