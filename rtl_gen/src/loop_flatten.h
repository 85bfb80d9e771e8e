// Loop flattening of perfect nests (NAVION_FLATTEN in
// hls/common/include/navion/hls_pragmas.h, written on the line before the outer
// loop of a two-deep nest).
//
// Under rtl_gen the macro is a call of navion_loop_flatten_marker() right
// before the outer loop. encodeFlattenMarkers() turns each call into the loop
// metadata llvm.loop.navion.flatten on the loop that follows it (before
// inlining and the pass list, which keep loop metadata), and removes the call.
//
// flattenLoops() runs on the fully lowered top function, just before the
// CDFG is built, and turns every marked nest
//
//   for (i ...) { H(i); for (j = 0; j < M; ++j) B(i, j); T(i); }
//
// into one loop over the M x N iterations of B. The row and column counters
// stay what they were (the inner counter restarts, the outer one advances
// when the inner loop's exit test says so, as a hand-flattened pixel loop
// does), so B keeps its index arithmetic:
//
//   header:  phis of the inner loop and of the outer loop's values
//   B(i, j)
//   if (inner loop ends) { T(i); if (outer loop goes on) H(i + 1) (a copy) }
//   latch:   merges, and leaves when the outer loop ends
//
// The single latch is the loop's only exit, so the modulo scheduler pipelines
// the flattened loop like any innermost loop; a pipeline request on the inner
// loop (or else on the outer one) becomes the flattened loop's.
//
// A nest is perfect when the outer loop contains exactly one loop, the inner
// loop has a constant trip count (no zero-trip guard, the same M in every
// row), H and T are straight-line code without memory accesses or calls, and
// both loops leave only at their latches. A marked nest that is not perfect
// is left as it is; the note says why.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace llvm {
class Function;
class Module;
}  // namespace llvm

namespace rtlgen {

struct FlattenNote {
  std::string name;      // the outer loop's label, or ""
  std::string location;  // file:line of the outer loop
  bool flattened = false;
  int64_t innerTripCount = -1;
  std::string reason;  // why the nest was not flattened
};

// Before inlining: marker calls -> llvm.loop.navion.flatten on the next loop.
// Throws CompileError (file:line) for a marker that is not followed by a loop.
void encodeFlattenMarkers(llvm::Module& module);

// Flattens the marked nests of the (lowered) top function.
std::vector<FlattenNote> flattenLoops(llvm::Function& top);

// "file:line: note: loop 'x' flattened ..." / "... not flattened: ...".
std::string flattenNoteText(const FlattenNote& note);

}  // namespace rtlgen
