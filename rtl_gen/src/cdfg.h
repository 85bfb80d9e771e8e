// Control/data-flow graph of the top function after memory lowering: one
// node per basic block, holding its operations in program order with their
// kinds, widths and in-block data dependences.
#pragma once

#include <map>
#include <vector>

#include "delay_model.h"

namespace llvm {
class BasicBlock;
class Function;
class Instruction;
class Value;
}  // namespace llvm

namespace rtlgen {

struct CdfgOp {
  llvm::Instruction* inst = nullptr;
  OpKind kind = OpKind::Add;
  unsigned width = 0;     // result bits (0: no result); for stores the stored width
  bool isSigned = false;  // signed variant (min/max/saturating)
  std::vector<int> deps;  // indices of ops of the same block whose results this op reads
  int bank = -1;          // memory bank of loads and stores
};

struct CdfgBlock {
  llvm::BasicBlock* bb = nullptr;
  std::vector<llvm::Instruction*> phis;
  std::vector<CdfgOp> ops;  // the terminator is the last op
  std::vector<int> successors;
};

struct Cdfg {
  llvm::Function* function = nullptr;
  std::vector<CdfgBlock> blocks;  // blocks[0] is the entry
  std::map<const llvm::BasicBlock*, int> blockIndex;
  std::map<const llvm::Instruction*, std::pair<int, int>> opIndex;  // -> (block, op)

  size_t opCount() const;
};

// Builds the graph; throws CompileError (with the kernel's file:line) for an
// instruction rtl_gen has no operator for.
Cdfg buildCdfg(llvm::Function& top);

}  // namespace rtlgen
