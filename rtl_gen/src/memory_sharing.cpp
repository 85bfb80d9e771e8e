#include "memory_sharing.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <llvm/IR/CFG.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>

namespace rtlgen {

namespace {

using Blocks = std::vector<bool>;

bool meets(const Blocks& a, const Blocks& b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] && b[i]) return true;
  return false;
}

}  // namespace

int shareLocalMemories(llvm::Function& top, MemoryMap& memories) {
  std::map<const llvm::BasicBlock*, size_t> index;
  std::vector<const llvm::BasicBlock*> blocks;
  for (const llvm::BasicBlock& bb : top) {
    index[&bb] = blocks.size();
    blocks.push_back(&bb);
  }
  const size_t nb = blocks.size(), nm = memories.banks.size();
  std::vector<llvm::CallInst*> accesses;
  std::vector<Blocks> accessed(nm, Blocks(nb)), read(nm, Blocks(nb));
  for (llvm::BasicBlock& bb : top)
    for (llvm::Instruction& inst : bb) {
      auto* call = llvm::dyn_cast<llvm::CallInst>(&inst);
      if (!call || !(isMemoryLoad(call) || isMemoryStore(call))) continue;
      accesses.push_back(call);
      const unsigned bank = memoryBankOf(call);
      accessed[bank][index.at(&bb)] = true;
      if (isMemoryLoad(call)) read[bank][index.at(&bb)] = true;
    }

  // Live blocks: reachable from an access and reaching a read, or accessed.
  auto closure = [&](const Blocks& from, bool forward) {
    Blocks seen = from;
    std::vector<size_t> work;
    for (size_t i = 0; i < nb; ++i)
      if (from[i]) work.push_back(i);
    while (!work.empty()) {
      const llvm::BasicBlock* bb = blocks[work.back()];
      work.pop_back();
      auto visit = [&](const llvm::BasicBlock* next) {
        const size_t k = index.at(next);
        if (!seen[k]) {
          seen[k] = true;
          work.push_back(k);
        }
      };
      if (forward) {
        for (const llvm::BasicBlock* s : llvm::successors(bb)) visit(s);
      } else {
        for (const llvm::BasicBlock* p : llvm::predecessors(bb)) visit(p);
      }
    }
    return seen;
  };
  std::vector<unsigned> candidates;
  std::vector<Blocks> live(nm);
  for (unsigned b = 0; b < nm; ++b) {
    const MemoryBank& m = memories.banks[b];
    if (m.kind != MemoryKind::Ram || !m.init.empty() || m.byteLanes || m.dualPort || m.depth < 2 ||
        m.passed)
      continue;
    const Blocks f = closure(accessed[b], true), r = closure(read[b], false);
    live[b] = accessed[b];
    for (size_t i = 0; i < nb; ++i) live[b][i] = live[b][i] || (f[i] && r[i]);
    candidates.push_back(b);
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](unsigned x, unsigned y) {
    const MemoryBank &a = memories.banks[x], &b = memories.banks[y];
    return a.width != b.width ? a.width > b.width : a.depth > b.depth;
  });
  struct Pool {
    unsigned width;
    Blocks live;
    std::vector<unsigned> banks;  // the largest first
  };
  std::vector<Pool> pools;
  for (unsigned b : candidates) {
    const MemoryBank& m = memories.banks[b];
    Pool* fit = nullptr;
    for (Pool& p : pools)
      if (p.width == m.width && !meets(p.live, live[b])) {
        fit = &p;
        break;
      }
    if (!fit) {
      pools.push_back({m.width, Blocks(nb), {}});
      fit = &pools.back();
    }
    for (size_t i = 0; i < nb; ++i) fit->live[i] = fit->live[i] || live[b][i];
    fit->banks.push_back(b);
  }

  // Each pool of two or more into its first (largest) bank.
  std::vector<unsigned> into(nm);
  for (unsigned b = 0; b < nm; ++b) into[b] = b;
  std::set<std::string> names;
  for (const MemoryBank& m : memories.banks) names.insert(m.name);
  std::map<unsigned, int> perWidth;
  int merged = 0;
  for (const Pool& p : pools) {
    if (p.banks.size() < 2) continue;
    MemoryBank& head = memories.banks[p.banks.front()];
    std::string name;
    do {
      name = "ram_w" + std::to_string(p.width) + "_" + std::to_string(perWidth[p.width]++);
    } while (names.count(name));
    names.insert(name);
    std::string sources;
    for (unsigned b : p.banks) {
      const MemoryBank& m = memories.banks[b];
      sources += (sources.empty() ? "" : ", ") + m.sourceName;
      into[b] = p.banks.front();
      if (b == p.banks.front()) continue;
      head.depth = std::max(head.depth, m.depth);
      head.addrWidth = std::max(head.addrWidth, m.addrWidth);
      head.read = head.read || m.read;
      head.written = head.written || m.written;
      ++merged;
    }
    head.name = name;
    head.sourceName = sources;
  }
  if (!merged) return 0;

  // Renumber the banks that remain, and their accesses.
  std::vector<unsigned> renumber(nm, ~0u);
  std::vector<MemoryBank> kept;
  for (unsigned b = 0; b < nm; ++b) {
    if (into[b] != b) continue;
    renumber[b] = unsigned(kept.size());
    kept.push_back(memories.banks[b]);
    kept.back().id = renumber[b];
  }
  llvm::Type* i32 = llvm::Type::getInt32Ty(top.getContext());
  for (llvm::CallInst* call : accesses)
    call->setArgOperand(0, llvm::ConstantInt::get(i32, renumber[into[memoryBankOf(call)]]));
  memories.banks = std::move(kept);
  for (CallBinding& c : memories.calls) c.bank = renumber[into[c.bank]];
  return merged;
}

}  // namespace rtlgen
