// Globals the kernel only writes: on chip nothing outside the module can
// read them, so their stores are dead and they would only be RAMs that
// Verilator's -Wall reports as unused. Removed before memory lowering.
#pragma once

namespace llvm {
class Function;
}

namespace rtlgen {

// Deletes the stores into globals (and the GEPs forming their addresses)
// that `top` never loads from and whose address goes nowhere else; returns
// the number of globals removed.
int removeWriteOnlyGlobals(llvm::Function& top);

}  // namespace rtlgen
