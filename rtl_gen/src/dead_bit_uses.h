// Uses that read only bits an operand contributes nothing to.
//
// A value stored in a wider integer than its type (an integer<24> kept in 32
// bits by SROA) is written as `or (and old, 0xff000000), new`, and code that
// reads the value back masks it (`and x, 0xffffff`). When the merged value
// feeds a long chain (an adder tree) before the mask, LLVM's instcombine does
// not see through it (its demanded-bits search stops after a few levels) and
// the chain keeps a dependence on `old`: in a loop, a recurrence from the
// previous iteration's value through the whole chain, which limits the II of
// a pipelined loop although no bit of the result depends on it.
//
// With LLVM's DemandedBits analysis (no depth limit), a use of `or a, b`,
// `xor a, b` or `add a, b` that demands only bits where `a` is known zero
// (for `add`: every bit up to the highest demanded one) reads `b` instead.
// The user's nuw/nsw/exact flags are dropped (rtl_gen's operators wrap). Run
// last, just before the CDFG is built: no LLVM pass sees the result.
#pragma once

namespace llvm {
class Function;
}

namespace rtlgen {

// Returns the number of uses redirected.
int bypassDeadBitUses(llvm::Function& top);

}  // namespace rtlgen
