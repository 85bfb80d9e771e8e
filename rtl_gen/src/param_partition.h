// Partitioning of array parameters (NAVION_ARRAY_PARTITION on a pointer or
// array parameter of the top function).
//
// partitionArrays() (array_partition.h) records the request on the top
// function (attribute navion.partition.<parameter number> = "<kind>:<factor>")
// and leaves the accesses alone. During memory lowering partitionParams()
// rewrites every access of such a parameter onto one base pointer per bank,
// which memory lowering makes a port of its own, served by the rtl:: wrapper
// from the one array the caller passes (the C signature does not change):
//   cyclic(N)   bank k = elements k, k + N, k + 2N, ...: host offset k * e,
//               host stride N * e (e the element's bytes)
//   block(N)    bank k = elements k*L .. k*L + L - 1, L = ceil(D / N)
//   complete    bank i = element i
// block and complete need the length D of the array: the parameter is then a
// reference to an array (int16_t (&x)[64]), whose size clang records as
// dereferenceable bytes. An access with a constant index, or a cyclic index
// whose low bits are known (x[4 * i + 1]), goes to its bank alone; any other
// reads every bank and selects (loads) or writes the bank it names (stores),
// which needs N (cyclic) or L (block) to be a power of two.
#pragma once

#include <cstdint>
#include <map>

#include "struct_param_split.h"

namespace llvm {
class Argument;
class Function;
class Value;
}  // namespace llvm

namespace rtlgen {

// Records the request; false when the parameter already has one.
bool recordParamPartition(llvm::Argument& arg, int kind, uint64_t factor);

// Rewrites the accesses of the partitioned parameters of `top`; returns the
// bank bases (a FieldBase each, with the bank's host offset and stride).
// Throws CompileError (file:line) for an access it cannot split.
std::map<const llvm::Value*, FieldBase> partitionParams(llvm::Function& top);

}  // namespace rtlgen
