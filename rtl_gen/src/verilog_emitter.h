// Verilog emitter: turns the scheduled CDFG into one synthesizable
// Verilog-2005 module (FSM with datapath), plus the description of its
// ports the C++ wrapper needs.
//
// Interface (docs/rtl_gen.md has the timing diagram):
//   clk, rst (synchronous, active high), start, done, idle,
//   one input per scalar parameter (sampled when start is accepted),
//   return_value (valid from done on, held until the next start),
//   per memory bank of a pointer parameter: <b>_addr, <b>_ce, and
//   <b>_rdata (read latency 1) and/or <b>_we, <b>_wdata;
//   per stream parameter: <s>_data, <s>_valid, <s>_ready (valid/ready, a
//   word moves in a cycle where both are high);
//   with NAVION_PROFILE defined, profile_state (the FSM state register);
//   with VERILATOR defined (co-simulation), dbg_wait (ModuleInterface::leaves)
//   for modules with streams and processes of a dataflow region.
//
// The printer composes the stages before it: the FSM structure
// (fsm_builder.h), the register plan (register_sharing.h) and the unit
// binding (unit_binding.h); expressions come from expr_printer.h, pipelined
// loops from pipeline_emitter.h, library units from shared_unit_emitter.h.
#pragma once

#include <string>
#include <vector>

#include "cdfg.h"
#include "delay_model.h"
#include "expr_printer.h"
#include "fsm_builder.h"
#include "memory_lowering.h"
#include "register_sharing.h"
#include "scheduler.h"
#include "stream_ports.h"
#include "unit_binding.h"

namespace rtlgen {

struct ScalarPort {
  std::string name;
  int argIndex = 0;
  unsigned width = 0;
};

// One state in which a process waits on a stream handshake.
struct LeafWait {
  std::string channel;   // the stream (a parameter, or a FIFO of the region it sits in)
  bool read = true;      // waits to read (for data) or to write (for room)
  std::string location;  // file:line of the access
  int portArg = -1;      // >= 0: the module's own stream parameter of this index
};

// A process with an FSM (a leaf of the module hierarchy) and its wait
// states: with Verilator, dbg_wait holds 16 bits per leaf (leaves[0] lowest):
// 16'hffff idle, k > 0 waiting at waits[k - 1], 0 running.
struct LeafProcess {
  std::string path;  // instance path below the top ("produce", "fork.left")
  std::vector<LeafWait> waits;
};

struct ModuleInterface {
  std::string moduleName;
  std::vector<ScalarPort> scalars;
  unsigned returnWidth = 0;             // 0: void
  std::vector<MemoryBank> memoryPorts;  // banks of kind Port, with their Verilog names
  int states = 0;                       // FSM states (S_IDLE = 0 .. S_DONE = states - 1)
  std::vector<StreamPort> streams;      // stream parameters, with their Verilog names
  std::vector<LeafProcess> leaves;      // empty: no dbg_wait port
  bool exits = false;                   // exit_kind / exit_status ports (kernel_exit.h)
  // --clock-gate: the sub-module instances in the order of the dbg_busy
  // port's bits (each its callee's source name); empty: no such port.
  std::vector<std::string> busyBlocks;
};

struct ModuleStats {
  int states = 0;
  uint64_t registerBits = 0;
  uint64_t memoryBits = 0;
  int multipliers = 0;
  int dividers = 0;
  int fp64Units = 0;       // binary64 operator instances (rtl_gen/lib/fp64)
  int fp64Operations = 0;  // binary64 operations bound to them (unit_binding.h)
  double criticalPathNs = 0;
};

struct VerilogModule {
  std::string text;
  std::vector<std::string> libraryModules;  // rtl_gen/lib/<name>.v files the module instantiates
  ModuleInterface interface;
  ModuleStats stats;
  UnitBinding binding;  // library units and the operations bound to each
};

// A module a call instantiates (a NAVION_NO_INLINE function, hierarchy.h).
struct Submodule {
  std::string function;  // its LLVM name
  const ModuleInterface* interface = nullptr;
};

struct EmitOptions {
  std::string moduleName;
  std::string sourceDescription;  // for the header comment
  bool shareUnits = true;         // false: one library unit per operation
  bool shareRegisters =
      true;  // false: every value its own register (no chains shared across loops, no FSM pools)
  std::vector<StreamPort> streams;  // the function's stream parameters (stream_ports.h)
  std::string processName;          // the leaf's name in deadlock reports
  bool waitPort = false;  // give the module a dbg_wait port even without streams (a process)
  std::vector<Submodule> submodules;  // what the top's calls instantiate
  bool gateSubmoduleClocks =
      false;  // each sub-module instance on a gated clock (rtl_gen --clock-gate)
};

// Prints the module from the FSM structure and the register plan (made
// with options.shareRegisters: planRegisters(cdfg, schedule, fsm, share)).
VerilogModule emitVerilog(const Cdfg& cdfg, const Schedule& schedule, const MemoryMap& memories,
                          const DelayModel& model, const FsmPlan& fsm,
                          const RegisterPlan& registers, const EmitOptions& options);

// The same, building the FSM structure and the register plan first.
VerilogModule emitVerilog(const Cdfg& cdfg, const Schedule& schedule, const MemoryMap& memories,
                          const DelayModel& model, const EmitOptions& options);

}  // namespace rtlgen
