// Accesses through a pointer that may point into one of several arrays.
//
// `if (c) r = a[i]; else r = b[i];` reaches memory lowering as one load
// through a select or phi of the two arrays' addresses: instcombine and
// simplifycfg merge the two loads. rtl_gen memories are separate RAMs,
// ROMs and ports, so such an access is split back into one access per
// array here, before memory lowering binds each access to one bank:
//   load (select c, p, q)   -> select c, (load p), (load q)   arrays on chip
//                           -> if (c) load p else load q      a port involved
//   store v, (select c, p, q) -> if (c) store v, p else store v, q
//   load (phi [p, B1], [q, B2]) in the phi's block, no store before it
//                           -> phi [load p in B1], [load q in B2]
// GEPs between the choice and the access are rebuilt on each arm. A phi of
// pointers that all exist before it (p = c ? a : b around a loop) becomes
// a select on an integer phi first. Pointers that change array across loop
// iterations are left as they are (memory lowering reports them).
#pragma once

namespace llvm {
class Function;
}

namespace rtlgen {

// Returns true when an access was split.
bool splitMultiArrayAccesses(llvm::Function& f);

}  // namespace rtlgen
