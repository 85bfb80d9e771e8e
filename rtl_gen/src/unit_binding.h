// Operator binding: the operations that need a library unit (binary64
// operators of rtl_gen/lib/fp64, pipelined integer multipliers, iterative
// integer dividers) are bound to as few instances as the schedule allows.
//
// Two operations of one kind and parameter set may share an instance when
// they never use it at the same time:
//   - pipelined units (initiation interval 1: fp64 add/sub, mul, compare,
//     conversions, navion_mul) take new operands every cycle, so operations
//     started in different FSM states share; in a modulo-scheduled loop the
//     states are the II slots, so operations of one loop share when their
//     offsets differ modulo the II (and never with themselves across
//     iterations);
//   - iterative units (fp64 div/sqrt, navion_div) are busy from their start
//     until the result is taken: operations of one block visit share when
//     the start of one is no earlier than the result state of the other,
//     operations of different blocks always (a block visit ends after its
//     results); a quotient and a remainder of the same operands started in
//     the same state share one divider. Iterative operations inside a
//     pipelined loop keep their own unit.
// The emitter drives each shared unit's operands through a multiplexer on
// the FSM state and reads the result in each operation's result state as
// before; the schedule (and so the cycle count) is not changed.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "cdfg.h"
#include "delay_model.h"
#include "scheduler.h"

namespace rtlgen {

struct BoundUnit {
  std::string kind;  // "fp64_add", "navion_mul", ... with parameters: key of sharing
  bool iterative = false;
  std::vector<std::pair<int, int>> ops;  // (block, op) in schedule order
};

struct UnitBinding {
  std::vector<BoundUnit> units;
  std::map<std::pair<int, int>, int> unitOf;  // (block, op) -> index in units

  const BoundUnit* unitFor(int block, int op) const {
    auto it = unitOf.find({block, op});
    return it == unitOf.end() ? nullptr : &units[size_t(it->second)];
  }
};

// The sharing key of an operation ("" when it needs no library unit).
std::string unitKind(const CdfgOp& op, const OpSchedule& os, const DelayModel& model);

// share = false: every operation gets a unit of its own.
UnitBinding bindUnits(const Cdfg& cdfg, const Schedule& schedule, const DelayModel& model,
                      bool share = true);

}  // namespace rtlgen
