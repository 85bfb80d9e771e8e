// Kernel compiler: the whole rtl_gen flow for one kernel: the front end,
// then the pass list of pass_registry.h (IR passes, CDFG, schedule, Verilog,
// C++ wrapper), then the output files.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "cdfg.h"
#include "dataflow_region.h"
#include "delay_model.h"
#include "frontend.h"
#include "loop_flatten.h"
#include "memory_lowering.h"
#include "qor_report.h"
#include "scheduler.h"
#include "signature.h"
#include "verilog_emitter.h"
#include "wrapper_emitter.h"

namespace llvm {
class LLVMContext;
class Module;
class raw_ostream;
}  // namespace llvm

namespace rtlgen {

struct KernelOptions {
  std::string name;                  // Verilog module name and file stem
  std::string top;                   // top function (C++ name)
  DelayModel delay;                  // includes the target clock
  std::vector<std::string> sources;  // for the wrapper's includes and the header comment
  bool shareUnits = true;            // bind operations to shared library units (unit_binding.h)
  bool shareRegisters =
      true;  // registers shared by values that are never live at once (verilog_emitter.h)
  bool shareMemories =
      true;  // local RAMs shared by arrays that are never live at once (memory_sharing.h)
  bool lowerConstantMultiplies =
      true;  // multiplies by constants -> shifts and adds (mul_by_constant.h)
  std::vector<std::string> dualPorts;  // memory ports (Verilog names) given a read and a write port
  std::vector<std::string>
      passes;  // pass names to run (empty: the default pipeline, pass_registry.h)
  uint64_t maxMemoryBits = kDefaultMaxMemoryBits;  // the largest array accepted (memory_lowering.h)
  unsigned noInlineMinSize = 0;  // functions of at least this many IR instructions called from
                                 // several sites kept as sub-modules (0: off; shared_functions.h)
  bool gateSubmoduleClocks = false;  // sub-module instances on gated clocks (--clock-gate)
  bool process = false;     // a module instantiated by its caller (no wrapper; dbg_wait port)
  std::string processName;  // its name in deadlock reports (the C++ function)
};

// How the pass list runs (rtl_gen --print-after).
struct PassRunOptions {
  std::vector<std::string> printAfter;  // pass names, or "all": print what each produced
  llvm::raw_ostream* out = nullptr;     // where it is printed (nullptr: stdout)
  bool timePasses = false;  // --time-passes: each pass's wall time per module, on stderr
};

struct KernelResult {
  MemoryMap memories;
  Cdfg cdfg;
  Schedule schedule;
  VerilogModule verilog;
  CppSignature signature;
  WrapperFiles wrapper;
  std::string optimizedIr;  // the top function after all IR stages
  QorData qor;              // schedule, loop and operator figures of the report (qor_report.h)
  std::vector<FlattenNote> flattened;  // the nests marked NAVION_FLATTEN and what came of them
  std::set<std::string> facts;         // what the passes run established (pass.h: kFact...)
  std::string function;                // the top's LLVM name
  std::vector<StreamPort> streams;     // the top's stream parameters (stream_ports.h)
  // Hierarchy: the modules the top instantiates (hierarchy.h), compiled
  // first, each from its own copy of the IR (kept alive with it).
  std::vector<KernelResult> children;
  std::shared_ptr<llvm::Module> module;
  bool region = false;      // the top is a dataflow region (dataflow_region.h)
  RegionStats regionStats;  // its FIFOs and buffers
};

// Compiles an already-parsed module (tests use IR files or snippets) with
// options.passes, else the default pipeline. Owns nothing: `module` is
// transformed in place. Throws PipelineError (pass_registry.h) for a pass
// list that cannot run, CompileError for a kernel that cannot be compiled.
KernelResult compileModule(llvm::Module& module, const KernelOptions& options,
                           const PassRunOptions& run = {});

// Compiles kernel sources with clang first.
KernelResult compileKernel(const FrontendOptions& frontend, const KernelOptions& options,
                           llvm::LLVMContext& context, const PassRunOptions& run = {});

// Writes <dir>/<name>.v, <name>.f (file list), <name>_rtl.h, <name>_rtl.cpp.
// Files whose contents are unchanged are not rewritten. The report is
// written by writeReport (qor_report.h).
void writeOutputs(const KernelResult& result, const KernelOptions& options, const std::string& dir);

// The operator library directory (rtl_gen/lib).
std::string libraryDir();

}  // namespace rtlgen
