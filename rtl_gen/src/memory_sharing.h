// Local RAMs shared by arrays that are never live at once.
//
// A local array (a RAM bank without initial contents) is live in a block
// of the top function when some path runs from a block that accesses it,
// through that block, to a block that reads it: its contents may still be
// needed there. The blocks accessing it count as live too. Two arrays whose
// live blocks are disjoint never hold data the other needs, and no state
// accesses both (a state belongs to one block; a pipelined loop's blocks
// are all live for an array it accesses, since the loop runs back to its
// own accesses), so they may be one RAM of the larger depth: the schedule
// does not change, and neither does a port's or a RAM's number of accesses
// in any state.
//
// Per word width, the arrays in order of decreasing size go first fit into
// pools whose arrays' live blocks they do not meet. A pool of two or more
// becomes one bank `ram_w<W>_<i>` whose source name lists the arrays;
// accesses are renumbered to the remaining banks. Ports, ROMs, RAMs with
// initial contents, byte-lane RAMs and single words are left as they are.
#pragma once

#include "memory_lowering.h"

namespace llvm {
class Function;
}

namespace rtlgen {

// Returns the number of banks that went into another.
int shareLocalMemories(llvm::Function& top, MemoryMap& memories);

}  // namespace rtlgen
