// FSM structure of a scheduled CDFG, before any Verilog is printed.
//
// States: S_IDLE (0), then per block in CDFG order one state per state of
// its schedule, S_<block>_<k>, then S_DONE. A loop pipelined by the modulo
// scheduler (modulo_scheduler.h) has the II states of its header only; all
// its blocks start at the header's first state. The state register is as
// wide as the number of states needs.
//
// The block graph the register liveness runs on (register_sharing.h): one
// node per block outside pipelined loops (node = block index) and one per
// pipelined loop (node = blocks + loop index), with the edges between them
// (edges inside a pipelined loop are left out).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cdfg.h"
#include "scheduler.h"

namespace llvm {
class Value;
}

namespace rtlgen {

struct FsmPlan {
  std::vector<std::string> stateNames;     // index = the state's encoding
  std::vector<int> firstState;             // block -> its first state
  std::vector<int> blockStates;            // block -> states of its schedule
  std::vector<const LoopPipeline*> pipes;  // pipelined loops (into Schedule::loops)
  std::vector<int> blockLoop;              // block -> index in pipes, or -1
  int doneState = 0;
  int numStates = 0;
  int stateWidth = 1;                          // bits of the state register
  std::vector<std::vector<size_t>> nodePreds;  // node -> predecessor nodes, sorted

  const std::string& stateOf(int block, int k) const {
    return stateNames[size_t(firstState[size_t(block)]) + size_t(k)];
  }
  int lastState(int block) const { return blockStates[size_t(block)] - 1; }
  size_t nodeCount() const { return blockLoop.size() + pipes.size(); }
  size_t nodeOf(int block) const;
  int nodeFirst(size_t node) const;  // first state of a node
  int nodeLast(size_t node) const;   // last state of a node
  // The pipelined loop (index in pipes) whose block defines v, or -1.
  int valueLoop(const Cdfg& cdfg, const llvm::Value* v) const;
  // Whether some pipelined loop gives RAM `bank` a read and a write port.
  bool isDualPort(unsigned bank) const;
};

// The plan keeps pointers into schedule.loops: it lives no longer than it.
FsmPlan buildFsm(const Cdfg& cdfg, const Schedule& schedule);

}  // namespace rtlgen
