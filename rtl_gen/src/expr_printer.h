// Expression printing: the Verilog text of a combinational CDFG operation,
// given how each of its operands is referenced (a wire, a register, a tap
// of a shift register: the caller decides). Operators without a Verilog
// operator (ctlz, funnel shifts, saturating arithmetic, ...) call functions
// f_<kind>_<width>, which the printer records and prints once per module.
#pragma once

#include <functional>
#include <iosfwd>
#include <set>
#include <string>
#include <utility>

#include "cdfg.h"

namespace llvm {
class APInt;
class Value;
}  // namespace llvm

namespace rtlgen {

// A sized Verilog literal of an LLVM constant (e.g. 13'h1fff).
std::string verilogLiteral(const llvm::APInt& value);

// "[w-1:0] " for a vector, "" for one bit.
std::string verilogRange(unsigned width);

// Bits of an integer or floating-point value (0 for other types).
unsigned valueWidth(const llvm::Value* v);

// The Verilog text of a non-constant operand.
using OperandRef = std::function<std::string(const llvm::Value*)>;

class ExprPrinter {
 public:
  // The right-hand side of the wire of `op`; throws CompileError (with the
  // instruction's location) for an operation with no Verilog form.
  std::string expression(const CdfgOp& op, const OperandRef& ref);
  // Bits [hi:lo] of v: a folded literal for a constant, a select otherwise.
  std::string bits(const llvm::Value* v, unsigned hi, unsigned lo, const OperandRef& ref) const;
  // The functions the printed expressions call, in (kind, width) order.
  void emitHelpers(std::ostream& os) const;
  const std::set<std::pair<std::string, unsigned>>& helpers() const { return helpers_; }

 private:
  std::string helper(const std::string& kind, unsigned w);
  std::set<std::pair<std::string, unsigned>> helpers_;
};

}  // namespace rtlgen
