// Functions called from several sites kept as one sub-module
// (rtl_gen --no-inline-min-size=N): inlined, each call site adds the
// function's states to its caller; kept, the caller has one state per call
// and one instance of the function's module serves every call
// (verilog_emitter.cpp). Only functions the hierarchy takes as they are
// qualify: integer parameters and an integer or void result, no mutable
// global reached, no exit()/abort(), no streams, no dataflow region, and no
// call inside a loop marked NAVION_PIPELINE.
#pragma once

#include <string>
#include <vector>

namespace llvm {
class Function;
class Module;
}  // namespace llvm

namespace rtlgen {

// The function attribute that keeps a function as NAVION_NO_INLINE does.
inline constexpr const char* kKeepSharedAttr = "navion.keep_shared";

// Marks, among the functions `top` reaches through inlined calls, those
// called from at least two sites, of at least `minSize` IR instructions
// (their own and their inlined callees'), that qualify. Returns them in
// module order. minSize 0 marks nothing.
std::vector<llvm::Function*> keepSharedFunctions(llvm::Module& module, llvm::Function& top,
                                                 unsigned minSize);

}  // namespace rtlgen
