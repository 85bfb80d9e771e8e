// Unit limits: the largest number of binary64 library units of a class
// (add/sub, mul, div, sqrt) a kernel may instantiate, given with
// `--fp64-units add=N,mul=N,div=N,sqrt=N` (a class left out, or 0, has no
// limit). The schedulers treat a limit as a resource constraint:
//   sequential blocks  at most N operations of a pipelined class (add, mul)
//                      start in one state; at most N operations of an
//                      iterative class (div, sqrt) are busy in one state;
//   pipelined loops    at most N operations of a pipelined class per II
//                      slot (ResMII counts them); an iterative operation
//                      inside a pipelined loop keeps its own unit, as before.
// Since units are shared between blocks and between the slots of a loop
// (unit_binding.h), the binding then needs at most N units of the class,
// plus one per iterative operation of a pipelined loop.
#pragma once

#include <string>

namespace rtlgen {

enum class OpKind;  // delay_model.h

enum class UnitClass { None = -1, Add = 0, Mul = 1, Div = 2, Sqrt = 3 };
inline constexpr int kUnitClasses = 4;

struct UnitLimits {
  int max[kUnitClasses] = {0, 0, 0, 0};  // 0: no limit

  // The limit of an operation's class, 0 when it has none.
  int of(OpKind kind) const;
};

UnitClass unitClassOf(OpKind kind);
bool isIterativeClass(UnitClass c);
const char* unitClassName(UnitClass c);

// Parses "add=4,mul=4,div=1,sqrt=1" into limits; false with a message naming
// the offending item.
bool parseUnitLimits(const std::string& text, UnitLimits& limits, std::string& error);

}  // namespace rtlgen
