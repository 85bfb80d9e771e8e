// Verilog of the library units: units shared by several operations
// (unit_binding.h) and binary64 operators with a unit of their own.
//
// A shared unit <u> (instance u_<u>) gets its operands from multiplexers on
// the FSM state: in the state where one of its operations starts (for a
// pipelined loop, the II slot of its offset) the unit sees that operation's
// operands; iterative units get start = the OR of those states. Each
// operation's result wire is the unit's output, read in its result state
// (and registered there when used later) exactly as with a unit of its own.
#pragma once

#include <iosfwd>
#include <map>
#include <string>

#include "emit_context.h"

namespace rtlgen {

class SharedUnitEmitter {
 public:
  explicit SharedUnitEmitter(EmitContext& c) : c_(c) {}

  // Whether operation i of block b is bound to a unit with other operations.
  bool sharedUnit(int b, int i) const;
  // The result wire of operation i of block b, bound to a shared unit (the
  // unit itself the first time one of its operations is printed).
  void emitSharedUse(int b, int i, std::ostream& wires, std::ostream& units);
  // A binary64 operator with a unit of its own (C copies of a divider or
  // square root in a loop pipelined below its latency).
  void emitFp64Unit(const CdfgOp& op, int b, int st, const OpSchedule& os2, std::ostream& wires,
                    std::ostream& units);

 private:
  int issueState(int b, int i) const;
  std::string sharedUnitName(const std::string& kind);
  void emitSharedUnit(int u, std::ostream& wires, std::ostream& units);

  EmitContext& c_;
  std::map<int, std::string> sharedNames_;  // unit index -> signal base name
};

}  // namespace rtlgen
