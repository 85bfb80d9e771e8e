// Integer multiplication by a constant becomes shifts and adds.
//
// `mul x, C` would be a navion_mul unit (a W x W array of partial products,
// pipelined over several cycles above the delay model's width threshold);
// with C in canonical signed-digit form (non-adjacent form: digits -1, 0, 1,
// at most one non-zero of any two neighbours, the fewest non-zero digits of
// any signed-binary form) the product is sum(d_k * (x << k)) modulo 2^W,
// shifts being wires. A constant with at most kMaxConstMulTerms non-zero
// digits becomes at most kMaxConstMulTerms - 1 adders and subtractors of W
// bits in a balanced tree (two levels for four terms), the positive and the
// negative terms summed apart and subtracted once; a constant with more
// digits keeps its multiplier. Run after the last instcombine (which would
// fold the sum back into a multiply), just before the CDFG is built.
#pragma once

namespace llvm {
class Function;
}

namespace rtlgen {

inline constexpr unsigned kMaxConstMulTerms = 4;

// Returns the number of multiplies rewritten.
int lowerMultipliesByConstants(llvm::Function& top, unsigned maxTerms = kMaxConstMulTerms);

}  // namespace rtlgen
