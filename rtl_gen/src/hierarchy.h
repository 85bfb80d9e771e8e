// Hierarchy: which functions stay Verilog modules of their own.
//
// A function marked NAVION_NO_INLINE (annotation "navion.no_inline") is kept
// wherever it is called; a dataflow region (a function whose body calls
// navion_dataflow_marker, NAVION_DATAFLOW) keeps every function it calls
// that is not always_inline (navion::stream's members are) as a process.
// Kept functions are compiled on their own (kernel_compiler.cpp) and
// instantiated by their caller.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace llvm {
class Function;
class Module;
}  // namespace llvm

namespace rtlgen {

struct KernelResult;
struct VerilogModule;

// Whether fn's body starts a dataflow region (before or after inlining).
bool isDataflowRegion(const llvm::Function& fn);

// Functions annotated navion.no_inline in `module`, and those
// --no-inline-min-size keeps (shared_functions.h).
std::set<const llvm::Function*> noInlineFunctions(const llvm::Module& module);

// The functions `top` keeps as modules: its processes when it is a dataflow
// region, else the NAVION_NO_INLINE functions it reaches through inlined
// calls. In first-call order, each once.
std::vector<llvm::Function*> keptCallees(llvm::Module& module, llvm::Function& top);

// Throws CompileError when a global variable that some module writes is
// reached by `top` and by one of `kept` (or by two of `kept`, counting what
// each reaches through its own sub-modules): each module would hold its own
// copy of it. Read-only globals may be copied.
void checkSharedGlobals(llvm::Function& top, const std::vector<llvm::Function*>& kept);

// The function named `name` (LLVM or source name) among the definitions;
// throws CompileError when there is none or it is overloaded.
llvm::Function* findFunction(llvm::Module& module, const std::string& name);

// Puts the modules `v` instantiates into its file, ahead of it (Verilator's
// one-module-per-file lint off around them), adds their libraries, and
// adds their figures (states, registers, memories, units) to v's: a
// module's figures are those of its whole hierarchy.
void addSubmodules(VerilogModule& v, const std::vector<KernelResult>& children);

// rtl_gen's operator and marker declarations a kernel may call.
bool isRtlGenBuiltin(const llvm::Function& fn);

}  // namespace rtlgen
