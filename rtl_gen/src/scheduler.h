// Scheduler: places the operations of every block into FSM states. Within a
// block it is an as-soon-as-possible list schedule with operator chaining
// (combinational operators share a state while their delays add up to at
// most the clock period), multi-cycle operators whose results appear a fixed
// number of states later, one access per memory bank per state, and program
// order between the accesses of one bank.
//
// Each block's schedule is self-contained (states are block-relative), so a
// loop can later be given a modulo schedule (BlockSchedule::initiationInterval)
// without touching the other blocks.
#pragma once

#include <vector>

#include "cdfg.h"
#include "delay_model.h"
#include "modulo_scheduler.h"

namespace rtlgen {

struct OpSchedule {
  int state = 0;       // state in which the operation starts (block-relative)
  double startNs = 0;  // time within that state at which its inputs are ready
  int endState = 0;    // state in which its result is valid (== state when combinational)
  double readyNs = 0;  // time within endState at which the result is valid
};

struct BlockSchedule {
  int numStates = 1;
  int initiationInterval = 0;   // 0: not pipelined (one block visit at a time)
  std::vector<OpSchedule> ops;  // parallel to CdfgBlock::ops
};

struct Schedule {
  std::vector<BlockSchedule> blocks;  // parallel to Cdfg::blocks
  double criticalPathNs = 0;          // longest chain of combinational delay in one state
  std::vector<LoopPipeline> loops;    // loops with a pipeline request (modulo_scheduler.h)
  int totalStates() const;
};

Schedule scheduleCdfg(const Cdfg& cdfg, const DelayModel& model);

// The bit width an operation's delay depends on (operand width for compares).
unsigned timingWidth(const CdfgOp& op);

// An operation started in state `state` with its inputs ready at `startNs`:
// where and when its result is valid, from its unit's timing.
OpSchedule placeOperation(int state, double startNs, const OpTiming& t);

}  // namespace rtlgen
