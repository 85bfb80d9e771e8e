// Division and remainder by a constant become shifts, masks and multiplies.
//
// LLVM keeps `sdiv x, 2^k` / `srem x, 2^k` in the IR (a CPU back end lowers
// them); in rtl_gen each would be a navion_div unit of W + 1 cycles, which
// also keeps a loop from being pipelined. With C's truncation toward zero:
//   bias = (x >>s (W-1)) >>u (W-k)      2^k - 1 for negative x, else 0
//   x / 2^k = (x + bias) >>s k
//   x % 2^k = x - ((x + bias) & -2^k)
// and udiv / urem by 2^k are a logical shift and a mask. By any other
// constant d (up to 64 bits; Granlund and Montgomery's multiply-high), for
// x of b significant bits (known leading zeros), L = ceil(log2 d):
//   x /u d = (x * ceil(2^(b+L) / d)) >> (b+L)      in 2b+1 bits, exact
//   x /s d = the quotient of |x| with the sign of x / d
//   x % d  = x - (x / d) * d
// so the 33-cycle iterative divider becomes one multiply by a constant
// (shifts and adds where mul-by-constant can). Run after memory lowering
// and its clean-up, just before the CDFG is built.
#pragma once

namespace llvm {
class Function;
}

namespace rtlgen {

// Returns the number of operations rewritten.
int lowerDivisionsByPowersOfTwo(llvm::Function& top);

// Division and remainder by other constants (not 0, not a signed minimum):
// returns the number rewritten.
int lowerDivisionsByConstants(llvm::Function& top);

}  // namespace rtlgen
