#include "unit_limits.h"

#include "delay_model.h"

#include <cstdlib>

namespace rtlgen {

UnitClass unitClassOf(OpKind kind) {
  switch (kind) {
    case OpKind::FAdd:
    case OpKind::FSub:
      return UnitClass::Add;
    case OpKind::FMul:
      return UnitClass::Mul;
    case OpKind::FDiv:
      return UnitClass::Div;
    case OpKind::FSqrt:
      return UnitClass::Sqrt;
    default:
      return UnitClass::None;
  }
}

bool isIterativeClass(UnitClass c) { return c == UnitClass::Div || c == UnitClass::Sqrt; }

const char* unitClassName(UnitClass c) {
  switch (c) {
    case UnitClass::Add:
      return "add";
    case UnitClass::Mul:
      return "mul";
    case UnitClass::Div:
      return "div";
    case UnitClass::Sqrt:
      return "sqrt";
    default:
      return "none";
  }
}

int UnitLimits::of(OpKind kind) const {
  const UnitClass c = unitClassOf(kind);
  return c == UnitClass::None ? 0 : max[int(c)];
}

bool parseUnitLimits(const std::string& text, UnitLimits& limits, std::string& error) {
  UnitLimits out = limits;
  std::string list = text + ",";
  for (size_t at = 0, next; (next = list.find(',', at)) != std::string::npos; at = next + 1) {
    const std::string item = list.substr(at, next - at);
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    if (eq == std::string::npos) {
      error = "'" + item + "' is not CLASS=N (CLASS one of add, mul, div, sqrt)";
      return false;
    }
    const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
    int cls = -1;
    for (int c = 0; c < kUnitClasses; ++c)
      if (name == unitClassName(UnitClass(c))) cls = c;
    if (cls < 0) {
      error = "unknown unit class '" + name + "' in '" + item + "' (add, mul, div or sqrt)";
      return false;
    }
    char* end = nullptr;
    const long n = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || !end || *end || n < 0 || n > 4096) {
      error = "'" + item + "': the number of units must be an integer 0 .. 4096";
      return false;
    }
    out.max[cls] = int(n);
  }
  limits = out;
  return true;
}

}  // namespace rtlgen
