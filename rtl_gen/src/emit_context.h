// What the printers of one Verilog module share (verilog_emitter.cpp,
// pipeline_emitter.h, shared_unit_emitter.h): the inputs and plans, the
// module's name table and signal names, and the figures they add up.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "cdfg.h"
#include "delay_model.h"
#include "expr_printer.h"
#include "fsm_builder.h"
#include "memory_lowering.h"
#include "naming.h"
#include "register_sharing.h"
#include "scheduler.h"
#include "unit_binding.h"
#include "verilog_emitter.h"

namespace rtlgen {

class PipelineEmitter;

struct EmitContext {
  EmitContext(const Cdfg& cdfg, const Schedule& schedule, const MemoryMap& memories,
              const DelayModel& delay, const EmitOptions& options, const FsmPlan& fsmPlan,
              const RegisterPlan& registerPlan)
      : g(cdfg),
        s(schedule),
        m(memories),
        model(delay),
        o(options),
        fsm(fsmPlan),
        regs(registerPlan) {}

  const Cdfg& g;
  const Schedule& s;
  const MemoryMap& m;
  const DelayModel& model;
  const EmitOptions& o;
  const FsmPlan& fsm;
  const RegisterPlan& regs;
  UnitBinding binding;  // library units shared by several operations

  NameTable names;
  std::map<const llvm::Value*, std::string> valueName, argPort, argReg;
  std::map<std::pair<unsigned, size_t>, std::string> sharedRegName,
      sharedPhiName;  // (width, register) -> name
  ExprPrinter expr;
  PipelineEmitter* pipelines = nullptr;  // set by the module printer

  std::set<std::string> libs;  // rtl_gen/lib modules instantiated
  uint64_t registerBits = 0;
  int multipliers = 0, dividers = 0, fp64Units = 0, fp64Operations = 0;

  // The Verilog expression of a value read in (block, state).
  std::string ref(const llvm::Value* v, int block, int state);
  // Bits [hi:lo] of a value read in (block, state).
  std::string bitsOf(const llvm::Value* v, int block, int state, unsigned hi, unsigned lo);
  // The register a phi's edges write: its own, or the one it shares.
  std::string phiReg(const llvm::Instruction* phi) const;
  std::string stateOf(int block, int k) const { return fsm.stateOf(block, k); }
  std::string inState(int block, int k) const { return "(state == " + stateOf(block, k) + ")"; }
  int lastState(int block) const { return fsm.lastState(block); }
};

// rtl_gen/lib/fp64 module of a binary64 operation, and the helpers it needs
// (fp64_units.json).
const char* fp64Module(OpKind k);
std::vector<std::string> fp64Needs(OpKind k);

}  // namespace rtlgen
