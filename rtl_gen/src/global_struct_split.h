// Splitting of global and static struct variables into one global per field.
//
// A global struct whose fields have different sizes (`static state s;`
// holding a 64-bit frame buffer, byte arrays, a nested struct of arrays and
// scalars) would be one memory object with mixed element types, which memory
// lowering can bind only as one bank of whole structs. This module pass
// gives every field of such a struct its own global `<var>.<member>`, with
// the field's part of the initializer and its name in debug info, when every
// access can be attributed to one field:
//   - a GEP through the struct type with a constant field index, or with
//     constant indices only (a byte offset inside one field);
//   - a GEP with run-time indices whose indexed region lies in one field
//     (`gep [N x T], s.f, 0, %i`, `gep T, s, %i` walking field 0);
//   - loads and stores of a pointer at a constant offset that stay inside
//     the field; pointers handed on (phis, selects, calls of NAVION_NO_INLINE
//     functions, further GEPs) stay inside their field as C requires;
//   - memcpy / memmove / memset of constant length over several fields
//     (`*out = s.tracks`, a struct copy) become one copy per field.
// Nested structs are split again (`s.tracks.x` becomes its own global), so
// every array field ends up a memory of its own element width, and a pointer
// to one of them passed to a sub-module is a whole array (a bank the callee's
// port drives). A NAVION_NO_INLINE call taking a pointer to several fields
// (a struct parameter, `blk(g.step)`) gets the argument's fields as a
// `navion.fields` operand bundle: per field the argument number, the byte
// offset in the callee's pointee, the size and the field's global; the
// argument itself becomes null. The callee's struct parameter is one port
// per field (struct_param_split.h), and memory lowering binds each port to
// the global at its offset. A global that cannot be split stays one object and carries
// the reason (`navion.split_blocked`, "file:line: why"), which memory
// lowering adds to its error when the object's accesses overlap.
#pragma once

#include <string>

namespace llvm {
class GlobalVariable;
class Module;
}  // namespace llvm

namespace rtlgen {

inline constexpr char kSplitBlockedMd[] = "navion.split_blocked";
inline constexpr char kFieldsBundle[] = "navion.fields";
inline constexpr unsigned kFieldsEntry = 4;  // i32 argument, i64 offset, i64 bytes, ptr global

// Splits the eligible global struct variables of `module`; returns how many
// globals were split (nested ones counted).
int splitGlobalStructs(llvm::Module& module);

// Why `g` was not split ("" when it was never considered or was split).
std::string splitBlockedReason(const llvm::GlobalVariable& g);

}  // namespace rtlgen
