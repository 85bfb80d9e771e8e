// Global and static pointer variables as indices into their one array.
//
// `static unsigned* cursor = buf;` read and advanced by the kernel (a read
// cursor into a buffer) is a pointer kept in memory, which rtl_gen's
// memories cannot hold. When every value stored into such a variable, and
// its initializer, points into one array A, the variable becomes an
// integer global holding the byte offset from A:
//   store p, @cursor      -> store (ptrtoint p - ptrtoint A), @cursor.offset
//   %q = load @cursor     -> %q = getelementptr i8, A, (load @cursor.offset)
// and instcombine folds the pointer differences back into index arithmetic
// (a register in hardware). A pointer variable that may point into several
// arrays, or whose value cannot be traced to an array, is a CompileError at
// the store that makes it so.
#pragma once

namespace llvm {
class Function;
}

namespace rtlgen {

// Rewrites the pointer globals used only by loads and stores in `f`.
// Returns true when one was rewritten.
bool lowerPointerGlobals(llvm::Function& f);

}  // namespace rtlgen
