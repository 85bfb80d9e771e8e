// Array partitioning (NAVION_ARRAY_PARTITION(var, kind, factor) in
// hls/common/include/navion/hls_pragmas.h).
//
// Under rtl_gen the macro is a call of navion_array_partition_marker(&var,
// kind, factor) that reaches the IR after inlining. partitionArrays() removes
// the markers and splits each named object (a local or global array of
// integers, one dimension) into several arrays before memory lowering, so
// each becomes its own memory bank with its own port:
//   complete       one bank per element (a constant index makes it a register)
//   cyclic(N)      element i in bank i % N, word i / N
//   block(N)       banks of ceil(D / N) consecutive elements
// An access with a constant index goes to its bank directly; a variable index
// reads every bank and selects (loads) or writes the bank it names (stores,
// one guarded store per bank), which needs a power-of-two N (cyclic) or bank
// size (block) so that bank and word are bit fields of the index.
#pragma once

namespace llvm {
class Function;
class Module;
}  // namespace llvm

namespace rtlgen {

// Before inlining: the marker calls become llvm.var.annotation calls (which
// the pass list keeps and legality ignores), tagged "navion.array_partition".
void encodePartitionMarkers(llvm::Module& module);

// After the pass list: removes the annotations and splits the arrays.
// Returns the number of arrays partitioned; throws CompileError (file:line)
// for a request it cannot honour.
int partitionArrays(llvm::Function& top);

}  // namespace rtlgen
