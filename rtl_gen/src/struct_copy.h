// Lowering of memcpy/memset over a whole struct
// (be_state j = w->x[k]; w->x[k + 1] = j;): the copy follows the struct's
// layout, one typed copy per field (a straight line for small arrays, a
// counted loop over the array's own elements otherwise), through GEPs of the
// struct type. A copy of uniform words walking the whole struct would index
// past its first field, which the per-field split of the local
// (aggregate_split.h) cannot follow.
#pragma once

namespace llvm {
class MemIntrinsic;
}  // namespace llvm

namespace rtlgen {

// Replaces `mi` and returns true when it copies or sets exactly one local
// struct (an alloca) of two or more fields, the dest or the source; false, and
// `mi` left alone, otherwise (memmove included: its regions may overlap).
bool lowerStructCopy(llvm::MemIntrinsic* mi);

}  // namespace rtlgen
