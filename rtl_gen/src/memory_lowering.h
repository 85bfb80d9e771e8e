// Memory lowering: every load and store of the top function is bound to one
// memory bank and a word index computed with ordinary integer operations.
//
// A memory object is a pointer parameter (a port served by the caller), a
// global variable (ROM when constant, RAM with initial contents otherwise)
// or a local array (RAM). An object accessed with one element type is one
// bank of words of that type; an array of structs with mixed field types is
// split into one bank per field (struct of arrays). Afterwards loads are
//   %v = call iW @navion.load.iW(i32 <bank>, i32 <index>, i32 <lane>)
// and stores
//   call void @navion.store.iW(i32 <bank>, i32 <index>, iW %v, i32 <lane>)
// where <lane> is the byte offset inside the bank's word (0 unless the
// object is read and written with several overlapping types).
// and no pointer value is left for the scheduler.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <llvm/ADT/APInt.h>

namespace llvm {
class CallInst;
class Function;
class Value;
}  // namespace llvm

namespace rtlgen {

// The largest array accepted by default (rtl_gen --max-memory-bits): 256 Mbit,
// more than the block and ultra RAM of the largest FPGAs.
inline constexpr uint64_t kDefaultMaxMemoryBits = uint64_t(1) << 28;

enum class MemoryKind { Port, Ram, Rom };

struct MemoryBank {
  unsigned id = 0;
  std::string name;        // Verilog base name: <name>_addr, <name>_rdata, ...
  std::string sourceName;  // the C++ object it came from
  MemoryKind kind = MemoryKind::Ram;
  int argIndex = -1;         // the top function's parameter (ports)
  uint64_t residue = 0;      // byte offset of this bank inside one stride
  uint64_t fieldOffset = 0;  // a struct parameter's field: its byte offset in the pointee
  bool structField = false;  // a port of one field of a split struct parameter (fieldOffset)
  uint64_t stride = 0;       // bytes from one word to the next (0: a single word)
  unsigned width = 0;        // bits per word
  uint64_t storeBytes = 0;   // bytes one word occupies in host memory
  uint64_t depth = 0;        // words; 0 when unknown (ports)
  unsigned addrWidth = 32;   // address bits
  bool read = false;
  bool written = false;
  bool byteLanes = false;  // accessed with several types: byte enables on writes
  bool dualPort = false;   // ports (--dual-port): a read port and a separate write port
  bool passed = false;     // handed whole to a sub-module call (CallBinding)

  std::vector<llvm::APInt> init;  // initial contents (globals); empty: undefined
};

// A memory handed whole to a call of a NAVION_NO_INLINE function: during
// the call the callee's port of parameter `argNo` drives bank `bank`.
struct CallBinding {
  const llvm::CallInst* call = nullptr;
  unsigned argNo = 0;
  unsigned bank = 0;
  uint64_t portResidue = 0;  // which of the parameter's ports (MemoryBank::residue)
};

// The memory ports of the modules the top calls, by the callee's LLVM name.
using CalleePorts = std::map<std::string, std::vector<MemoryBank>>;

struct MemoryMap {
  std::vector<MemoryBank> banks;
  std::vector<CallBinding> calls;  // arrays handed to sub-module calls
  uint64_t totalBits() const;      // on-chip bits (RAM and ROM, not ports)
};

// `callees`: the ports of the sub-modules the top calls; an array passed to
// one is a bank shaped like the callee's port (made here when the top does
// not access it itself), the call's argument becomes null and the binding
// is recorded in MemoryMap::calls.
// An array (RAM or ROM) of more than `maxBits` bits is a CompileError at its
// declaration, raised before its contents are built.
MemoryMap lowerMemories(llvm::Function& top, const CalleePorts& callees = {},
                        uint64_t maxBits = kDefaultMaxMemoryBits);

// Gives the memory ports named (Verilog names) a read port and a separate
// write port (MemoryBank::dualPort). Throws CompileError for a name that is
// no port of `top`, a byte-lane port, or a port that is not both read and
// written.
void markDualPorts(MemoryMap& memories, const std::vector<std::string>& names,
                   const std::string& top);

bool isMemoryLoad(const llvm::Value* v);
bool isMemoryStore(const llvm::Value* v);
unsigned memoryBankOf(const llvm::CallInst* access);
llvm::Value* memoryIndexOf(const llvm::CallInst* access);
llvm::Value* memoryStoredValue(const llvm::CallInst* store);
unsigned memoryLaneOf(
    const llvm::CallInst* access);  // byte offset inside the word (byte-lane banks)

}  // namespace rtlgen
