// One rtl_gen pass: a short name, a one-line description, the facts of the
// CompileState it needs and the facts it establishes, and run(). The stages
// themselves stay in their own files (memory_lowering.h, scheduler.h, ...);
// a Pass is the entry of the list that calls one (pass_registry.h).
#pragma once

#include <set>
#include <string>
#include <vector>

#include "fsm_builder.h"
#include "kernel_compiler.h"
#include "register_sharing.h"

namespace llvm {
class Function;
class Module;
class raw_ostream;
}  // namespace llvm

namespace rtlgen {

// Facts a pass can require or establish.
inline constexpr char kFactLlvmIr[] = "llvm-ir";     // a module of LLVM IR
inline constexpr char kFactTop[] = "top";            // the top function found, the rest inlinable
inline constexpr char kFactMemories[] = "memories";  // arrays lowered to memory banks
inline constexpr char kFactVerified[] = "verified-ir";  // the lowered IR verified and kept
inline constexpr char kFactStreams[] = "streams";       // the top's stream parameters
inline constexpr char kFactCdfg[] = "cdfg";             // the control/data-flow graph
inline constexpr char kFactSchedule[] = "schedule";     // every block's FSM states
inline constexpr char kFactLoops[] = "loop-pipelines";  // the modulo schedules of the loops
inline constexpr char kFactQor[] = "qor";               // latency, loop and operator figures
inline constexpr char kFactFsm[] = "fsm";  // the FSM structure (states, nodes, encoding)
inline constexpr char kFactRegisters[] = "registers";  // which register holds each value
inline constexpr char kFactVerilog[] = "verilog";      // the Verilog module
inline constexpr char kFactSignature[] = "signature";  // the top's C++ signature
inline constexpr char kFactWrapper[] = "wrapper";      // the Verilator wrapper

// Everything one kernel's compilation has built so far.
struct CompileState {
  llvm::Module* module = nullptr;
  const KernelOptions* options = nullptr;
  llvm::Function* top = nullptr;  // set by the pass establishing kFactTop
  int partitionedArrays = 0;      // arrays array-partition split (partition-cleanup runs when > 0)
  KernelResult result;
  FsmPlan fsm;             // set by fsm (points into result.schedule.loops)
  RegisterPlan registers;  // set by register-sharing
  std::set<std::string> facts;

  bool has(const std::string& fact) const { return facts.count(fact) != 0; }
};

// A state for `module` and `options` holding the fact kFactLlvmIr.
CompileState initialState(llvm::Module& module, const KernelOptions& options);

struct Pass {
  const char* name;                // the name constant (--passes, --print-after)
  const char* description;         // one line (--list-passes, docs/rtl_gen.md)
  std::vector<std::string> needs;  // facts run() needs
  std::vector<std::string> gives;  // facts run() establishes
  bool transformsIr;               // --print-after prints the top function's IR
  void (*run)(CompileState& state);
  // What a later pass produced, readable (null for IR passes).
  void (*print)(const CompileState& state, llvm::raw_ostream& os);
};

}  // namespace rtlgen
