// Verilog of the loops pipelined by the modulo scheduler (modulo_scheduler.h).
//
// Per loop, with D the depth of one iteration and offsets t = 0..D-1:
//   <p>run           the loop still starts iterations (set on entry, cleared on exit)
//   <p>valid[t]      an iteration is at offset t (t = 0: one starts now)
//   <p>exit          the iteration at the exit offset leaves the loop
//   <p>en<t>         valid[t], except for iterations younger than a leaving one
//   <p>done          no iteration left after this cycle: take the exit edge
// A value produced at offset e and read at offset u > e is read from its shift
// register <name>_s<u-e>, clocked every cycle. Predicates of the body blocks
// are wires <p>pred_<block>; stores and port reads are enabled by en and the
// predicate; values used after the loop are captured into <name>_q.
#pragma once

#include <map>
#include <optional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "emit_context.h"

namespace rtlgen {

class PipelineEmitter {
 public:
  explicit PipelineEmitter(EmitContext& c) : c_(c) {}

  // Reserves and hands out the loops' control signal names.
  void namePipelines();
  // The loop (index in FsmPlan::pipes) whose block defines v, or -1.
  int valueLoop(const llvm::Value* v) const { return c_.fsm.valueLoop(c_.g, v); }
  // <p>_en<t> of a loop.
  std::string enable(int loop, int t) const;
  // <p>_run of a loop (set on the edges into it).
  const std::string& runSignal(int loop) const { return pipeNames_[size_t(loop)].run; }
  // The signal of v read in (block, state) when v belongs to a pipelined
  // loop: a tap of its shift register inside the loop, its capture outside.
  std::optional<std::string> pipeRef(const llvm::Value* v, int block, int state);
  // Predicate wire and phi multiplexers of a non-header block of a pipelined loop.
  void emitPipelineMerge(std::ostream& wires, int b);
  // The enable of a memory access at offset t of block b of a pipelined loop.
  std::string pipelineAccessCond(const CdfgOp& op, int b, int t);
  // The FSM states of a pipelined loop (one per cycle of the II).
  void emitPipelineStates(std::ostream& fsm, int loop);
  // Control registers, shift registers and captures of every pipelined loop.
  void emitPipelineControl(std::ostream& decl, std::ostream& logic);

 private:
  struct PipeNames {
    std::string prefix, run, valid, exit, done;
    std::map<const void*, std::pair<std::string, int>> chains;  // value -> (name, longest delay)
    std::map<const void*, int> chainReady;  // value -> cycle its chain starts from
    std::map<int, std::string> preds;       // block -> predicate wire
  };
  // A value read after the cycle it is produced in (see emitChains).
  struct ChainUse {
    int loop;
    std::string name;  // the value's signal; its taps are <name>_s<d> / <name>_t<j>
    int length;        // registers
    unsigned width;
    std::string shiftState;  // II > 1: the state of its slot of the II; II 1: the loop's state
  };

  std::string delayed(int loop, const void* key, const std::string& name, int ready, int use);
  std::string timed(const llvm::Value* v, int use);
  std::string predAt(int loop, int block, int use);
  std::string edgeAt(int loop, int from, int to, int t);
  bool needsPredicate(const CdfgOp& op) const;
  std::vector<ChainUse> chainsOf(int loop) const;
  std::string tapName(const ChainUse& u, int j) const;
  void emitChains(std::ostream& decl, std::ostream& logic, int loop);
  void emitSharedChains(std::ostream& decl, std::ostream& logic);

  EmitContext& c_;
  std::vector<PipeNames> pipeNames_;
  // Per pipelined loop with several exits: the wire of each exit edge (see LoopPipeline::exits).
  std::map<size_t, std::vector<std::string>> exitTaken_;
};

}  // namespace rtlgen
