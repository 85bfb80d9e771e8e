// Dataflow region: a function starting with NAVION_DATAFLOW becomes a
// structural module. Its processes (the functions it calls, compiled on
// their own: kernel_compiler.cpp) are instances started together; a
// navion::stream declared in the region is a navion_fifo between its writer
// and its reader; an array declared in the region and handed from one
// process to another is a RAM in the region whose reader starts when its
// writer is done; a parameter of the region (array, stream or scalar) goes
// to the one process that uses it. The region is done when every process
// is.
//
// Checked here, with the file:line of the call or the declaration: a stream
// with no or two writers or readers, a reader that takes more elements than
// the writer gives (or fewer, more than the FIFO can hold) where both
// counts are static, an array handed to two writers or readers or read
// before it is written, a region parameter used by two processes, and
// anything in the region but declarations and calls.
#pragma once

#include <string>
#include <vector>

#include "verilog_emitter.h"

namespace llvm {
class Function;
}  // namespace llvm

namespace rtlgen {

struct KernelResult;

// The region's figures besides the module's (qor_report.h adds them).
struct RegionStats {
  int processes = 0;
  int fifos = 0;
  uint64_t fifoBits = 0;    // storage of every FIFO (registers)
  uint64_t bufferBits = 0;  // the RAMs of arrays handed between processes
};

// `children`: the compiled processes, each with KernelResult::function set.
VerilogModule emitDataflowRegion(llvm::Function& region, const std::vector<KernelResult>& children,
                                 const EmitOptions& options, RegionStats* stats = nullptr);

}  // namespace rtlgen
