#include "fsm_builder.h"

#include <algorithm>

#include <llvm/IR/BasicBlock.h>
#include <llvm/IR/Instruction.h>

#include "naming.h"

namespace rtlgen {

size_t FsmPlan::nodeOf(int block) const {
  const int loop = blockLoop[size_t(block)];
  return loop >= 0 ? blockLoop.size() + size_t(loop) : size_t(block);
}

int FsmPlan::nodeFirst(size_t node) const {
  const size_t nb = blockLoop.size();
  return node < nb ? firstState[node] : firstState[size_t(pipes[node - nb]->header)];
}

int FsmPlan::nodeLast(size_t node) const {
  const size_t nb = blockLoop.size();
  return node < nb
             ? firstState[node] + lastState(int(node))
             : firstState[size_t(pipes[node - nb]->header)] + pipes[node - nb]->iiAchieved - 1;
}

int FsmPlan::valueLoop(const Cdfg& cdfg, const llvm::Value* v) const {
  auto* inst = llvm::dyn_cast<llvm::Instruction>(v);
  if (!inst) return -1;
  auto it = cdfg.blockIndex.find(inst->getParent());
  if (it == cdfg.blockIndex.end()) return -1;
  return blockLoop[size_t(it->second)];
}

bool FsmPlan::isDualPort(unsigned bank) const {
  for (const LoopPipeline* L : pipes)
    if (L->dualPortBanks.count(bank)) return true;
  return false;
}

FsmPlan buildFsm(const Cdfg& cdfg, const Schedule& schedule) {
  FsmPlan f;
  for (const LoopPipeline& loop : schedule.loops)
    if (loop.iiAchieved > 0) f.pipes.push_back(&loop);
  f.blockLoop.assign(cdfg.blocks.size(), -1);
  for (size_t k = 0; k < f.pipes.size(); ++k)
    for (int b : f.pipes[k]->blocks) f.blockLoop[size_t(b)] = int(k);

  f.stateNames.push_back("S_IDLE");
  f.firstState.resize(cdfg.blocks.size());
  NameTable stateTable;
  stateTable.reserve("S_IDLE");
  stateTable.reserve("S_DONE");
  for (size_t b = 0; b < cdfg.blocks.size(); ++b) {
    f.firstState[b] = int(f.stateNames.size());
    f.blockStates.push_back(schedule.blocks[b].numStates);
    std::string bn = verilogIdentifier(cdfg.blocks[b].bb->getName().str(), "bb");
    for (int k = 0; k < schedule.blocks[b].numStates; ++k)
      f.stateNames.push_back(stateTable.unique("S_" + bn + "_" + std::to_string(k)));
  }
  for (const LoopPipeline* L : f.pipes)
    for (int b : L->blocks) f.firstState[size_t(b)] = f.firstState[size_t(L->header)];
  f.doneState = int(f.stateNames.size());
  f.stateNames.push_back("S_DONE");
  f.numStates = int(f.stateNames.size());
  while ((1 << f.stateWidth) < f.numStates) ++f.stateWidth;

  f.nodePreds.resize(f.nodeCount());
  const size_t nb = cdfg.blocks.size();
  for (size_t b = 0; b < nb; ++b)
    for (int succ : cdfg.blocks[b].successors) {
      const size_t from = f.nodeOf(int(b)), to = f.nodeOf(succ);
      if (from == to && from >= nb) continue;  // inside a pipelined loop
      f.nodePreds[to].push_back(from);
    }
  for (auto& p : f.nodePreds) {
    std::sort(p.begin(), p.end());
    p.erase(std::unique(p.begin(), p.end()), p.end());
  }
  return f;
}

}  // namespace rtlgen
