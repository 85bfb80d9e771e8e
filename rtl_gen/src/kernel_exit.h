// exit(status), _Exit, quick_exit and abort() in a kernel: the end of the
// call. The module reports how it ended on two ports, exit_kind (0 returned,
// 1 exit / _Exit / quick_exit, 2 abort) and exit_status (the status given to
// exit), and the wrapper throws navion::kernel_exit as the native build does
// (rtl_gen/runtime/navion/kernel_exit.h).
#pragma once

#include <llvm/IR/InstrTypes.h>

namespace rtlgen {

enum class KernelExitKind { None = 0, Exit = 1, Abort = 2 };

constexpr unsigned kExitStatusBits = 32;

// How a call ends the kernel (None: not such a call).
KernelExitKind kernelExitKind(const llvm::CallBase& call);

// The status a call to exit gives, as an i32 (the constant 0 for abort()).
llvm::Value* kernelExitStatus(const llvm::CallBase& call);

}  // namespace rtlgen
