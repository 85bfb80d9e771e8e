// Register sharing: which values of the FSM need a register, and which of
// them may share one, decided before any Verilog is printed.
//
// A value needs a register when it is read anywhere it is not available as
// a wire of the state it is ready in: in a later state, in another block,
// or (from outside) in a pipelined loop. Phis are always registers.
//
// Registers are shared by values of the FSM's blocks (not of pipelined
// loops) that are never live at once. A value's register is live out of a
// state when the value is needed after that state: it is written at the
// end of the state the value is ready in and read in later states, of its
// own block or of others. Two values may share a register when no state has
// both live out of it (a read in the state a value is written in is fine:
// the write lands at the end of the state).
//
// Liveness runs on the FSM's block graph (fsm_builder.h), a pipelined loop
// being one node whose states are all live when a value enters it: backward
// from every block that reads a value, up to the block that defines it.
// Within a block the states follow one another, one per cycle: a value is
// live from its block's first state (or the end of its ready state) to the
// state before its last read there, or to the block's end when it is live
// out of the block. Per width, the values are placed in order of their
// ready state into the lowest register that none of their live states
// uses; phis have pools of their own (they are written in the FSM's
// process, the values in another). A register that holds one value keeps
// that value's name (<v>_q, or the phi's); one that holds several is named
// rq_w<W>_<k> (values) or rp_w<W>_<k> (phis) by the printer, and each
// value's <v>_q becomes a wire on it.
#pragma once

#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "cdfg.h"
#include "fsm_builder.h"
#include "scheduler.h"

namespace llvm {
class Instruction;
}

namespace rtlgen {

// A register held by two or more values.
struct SharedRegister {
  unsigned width = 0;
  bool phi = false;  // a pool of phis (rp_w...) or of values (rq_w...)
  size_t index = 0;  // the register's index in its pool
  int ordinal = 0;   // k of its name: the shared registers of a pool are numbered from 0
};

struct RegisterPlan {
  // Values read where they are not a same-state wire.
  std::set<const llvm::Instruction*> needsReg;
  // value or phi -> the (block, state) its register is read in; state -1:
  // anywhere in the pipelined loop of block.
  std::map<const llvm::Instruction*, std::vector<std::pair<int, int>>> reads;
  // Values and phis in a shared register -> (width, index in the pool).
  std::map<const llvm::Instruction*, std::pair<unsigned, size_t>> sharedValue, sharedPhi;
  // The shared registers in the order they are named and declared: values'
  // by width and index, then phis'.
  std::vector<SharedRegister> shared;
  // Every register of the values and phis of blocks outside pipelined
  // loops, per (width, phi): the values each holds (one each without
  // sharing).
  std::map<std::pair<unsigned, bool>, std::vector<std::vector<const llvm::Instruction*>>> pools;
  // With sharing: the global state ranges [first, last] each of them is
  // live out of.
  std::map<const llvm::Instruction*, std::vector<std::pair<int, int>>> live;

  size_t registerCount() const;
  uint64_t registerBits() const;
};

// share = false: every value its own register (pools of one value each).
RegisterPlan planRegisters(const Cdfg& cdfg, const Schedule& schedule, const FsmPlan& fsm,
                           bool share);

}  // namespace rtlgen
