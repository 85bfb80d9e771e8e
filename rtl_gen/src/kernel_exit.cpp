#include "kernel_exit.h"

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>

namespace rtlgen {

KernelExitKind kernelExitKind(const llvm::CallBase& call) {
  const llvm::Function* callee = call.getCalledFunction();
  if (!callee || !callee->isDeclaration()) return KernelExitKind::None;
  const llvm::StringRef n = callee->getName();
  if (n == "abort" && call.arg_size() == 0) return KernelExitKind::Abort;
  if ((n == "exit" || n == "_Exit" || n == "quick_exit") && call.arg_size() == 1 &&
      call.getArgOperand(0)->getType()->isIntegerTy(kExitStatusBits))
    return KernelExitKind::Exit;
  return KernelExitKind::None;
}

llvm::Value* kernelExitStatus(const llvm::CallBase& call) {
  if (kernelExitKind(call) == KernelExitKind::Exit) return call.getArgOperand(0);
  return llvm::ConstantInt::get(llvm::Type::getInt32Ty(call.getContext()), 0);
}

}  // namespace rtlgen
