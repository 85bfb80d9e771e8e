#include "register_sharing.h"

#include <algorithm>
#include <iterator>

#include <llvm/IR/CFG.h>
#include <llvm/IR/Instructions.h>

#include "expr_printer.h"

namespace rtlgen {

size_t RegisterPlan::registerCount() const {
  size_t n = 0;
  for (const auto& [key, regs] : pools) n += regs.size();
  return n;
}

uint64_t RegisterPlan::registerBits() const {
  uint64_t bits = 0;
  for (const auto& [key, regs] : pools) bits += uint64_t(key.first) * regs.size();
  return bits;
}

namespace {

class Planner {
 public:
  Planner(const Cdfg& g, const Schedule& s, const FsmPlan& f, RegisterPlan& out)
      : g_(g), s_(s), f_(f), p_(out) {}

  // Whether a value is used anywhere it is not available as a same-state wire.
  void decideRegisters() {
    auto useAt = [&](const llvm::Value* v, int block, int state) {
      auto* inst = llvm::dyn_cast<llvm::Instruction>(v);
      if (!inst) return;
      if (llvm::isa<llvm::PHINode>(inst)) {
        p_.reads[inst].push_back({block, state});  // a phi is always a register
        return;
      }
      auto it = g_.opIndex.find(inst);
      if (it == g_.opIndex.end()) return;
      const OpSchedule& os = s_.blocks[it->second.first].ops[it->second.second];
      if (it->second.first == block && os.endState == state) return;
      p_.needsReg.insert(inst);
      // Its register is read in (block, state); state -1: anywhere in the
      // pipelined loop of `block` (see shareRegisters).
      p_.reads[inst].push_back({block, state});
    };
    for (size_t b = 0; b < g_.blocks.size(); ++b) {
      const CdfgBlock& block = g_.blocks[b];
      const int loop = f_.blockLoop[b];
      if (loop >= 0) {
        // Pipelined: values of the loop travel in shift registers; values from
        // outside need their registers, values leaving it are captured.
        for (const CdfgOp& op : block.ops)
          for (const llvm::Value* v : op.inst->operands())
            if (f_.valueLoop(g_, v) != loop) useAt(v, int(b), -1);
        for (int succ : block.successors)
          for (llvm::Instruction* phi : g_.blocks[succ].phis) {
            auto* p = llvm::cast<llvm::PHINode>(phi);
            int idx = p->getBasicBlockIndex(block.bb);
            if (idx >= 0 && f_.valueLoop(g_, p->getIncomingValue(unsigned(idx))) != loop)
              useAt(p->getIncomingValue(unsigned(idx)), int(b), -1);
          }
        continue;
      }
      const int last = f_.lastState(int(b));
      for (size_t i = 0; i < block.ops.size(); ++i) {
        int st = s_.blocks[b].ops[i].state;
        for (const llvm::Value* v : block.ops[i].inst->operands()) useAt(v, int(b), st);
        // A terminator reads its operands in the block's last state (emitTerminator).
        if (i + 1 == block.ops.size() && st != last)
          for (const llvm::Value* v : block.ops[i].inst->operands()) useAt(v, int(b), last);
      }
      for (int succ : block.successors) {
        for (llvm::Instruction* phi : g_.blocks[succ].phis) {
          auto* p = llvm::cast<llvm::PHINode>(phi);
          int idx = p->getBasicBlockIndex(block.bb);
          if (idx >= 0) useAt(p->getIncomingValue(unsigned(idx)), int(b), last);
        }
      }
    }
  }

  // Every value and phi its own register.
  void ownRegisters() {
    for (size_t b = 0; b < g_.blocks.size(); ++b) {
      if (f_.blockLoop[b] >= 0) continue;
      for (const CdfgOp& op : g_.blocks[b].ops)
        if (op.width && p_.needsReg.count(op.inst))
          p_.pools[{op.width, false}].push_back({op.inst});
      for (const llvm::Instruction* phi : g_.blocks[b].phis)
        p_.pools[{valueWidth(phi), true}].push_back({phi});
    }
  }

  // See register_sharing.h.
  void shareRegisters() {
    const size_t nb = g_.blocks.size();
    const size_t nn = f_.nodeCount();
    const std::vector<std::vector<size_t>>& preds = f_.nodePreds;
    auto node = [&](size_t b) { return f_.nodeOf(int(b)); };
    auto firstOf = [&](size_t n) { return f_.nodeFirst(n); };
    auto lastOf = [&](size_t n) { return f_.nodeLast(n); };
    const std::vector<int>& firstState = f_.firstState;

    struct Value {
      const llvm::Instruction* inst;
      unsigned width;
      bool phi;
      int ready;                              // the first global state it is live out of
      std::vector<std::pair<int, int>> live;  // global state ranges it is live out of
    };
    std::vector<Value> values;
    std::vector<int> lastRead(nn), liveIn(nn), liveOut(nn), mark(nn, -1);
    int tag = 0;
    // The states a value defined in block b is live out of: from `from`
    // (global) in b, and wherever `reads` need it.
    auto liveOf = [&](size_t b, int from, const std::vector<std::pair<int, int>>& reads) {
      ++tag;
      std::vector<size_t> work, touched;
      auto touch = [&](size_t n) {
        if (mark[n] == tag) return;
        mark[n] = tag;
        lastRead[n] = -1;
        liveIn[n] = liveOut[n] = 0;
        touched.push_back(n);
      };
      touch(b);
      for (const auto& [rb, rs] : reads) {
        const size_t n = node(size_t(rb));
        touch(n);
        lastRead[n] = std::max(lastRead[n], n < nb ? rs : 0);
        if (n != b && !liveIn[n]) {
          liveIn[n] = 1;
          work.push_back(n);
        }
      }
      while (!work.empty()) {
        const size_t n = work.back();
        work.pop_back();
        for (size_t p : preds[n]) {
          touch(p);
          liveOut[p] = 1;
          if (p != b && !liveIn[p]) {
            liveIn[p] = 1;
            work.push_back(p);
          }
        }
      }
      std::vector<std::pair<int, int>> live;
      for (size_t n : touched) {
        int lo, hi;
        if (n == b) {
          lo = from;
          hi = liveOut[n] ? lastOf(n) : firstState[b] + lastRead[n] - 1;
        } else if (!liveIn[n]) {
          continue;
        } else if (n >= nb || liveOut[n]) {
          lo = firstOf(n);
          hi = lastOf(n);
        } else {
          lo = firstOf(n);
          hi = firstOf(n) + lastRead[n] - 1;
        }
        if (lo <= hi) live.push_back({lo, hi});
      }
      return live;
    };
    for (size_t b = 0; b < nb; ++b) {
      if (f_.blockLoop[b] >= 0) continue;
      for (size_t i = 0; i < g_.blocks[b].ops.size(); ++i) {
        const llvm::Instruction* inst = g_.blocks[b].ops[i].inst;
        const unsigned w = g_.blocks[b].ops[i].width;
        if (!w || !p_.needsReg.count(inst)) continue;
        const int ready = firstState[b] + s_.blocks[b].ops[i].endState;
        values.push_back({inst, w, false, ready, liveOf(b, ready, p_.reads.at(inst))});
      }
      // A phi is written on the edges into its block, at the end of each
      // predecessor's last state (anywhere in a pipelined loop it leaves),
      // and is live from the block's first state.
      for (const llvm::Instruction* phi : g_.blocks[b].phis) {
        std::vector<std::pair<int, int>> live = liveOf(b, firstState[b], p_.reads[phi]);
        for (const llvm::BasicBlock* pb : llvm::predecessors(phi->getParent())) {
          const size_t pn = node(size_t(g_.blockIndex.at(pb)));
          live.push_back({pn < nb ? lastOf(pn) : firstOf(pn), lastOf(pn)});
        }
        int ready = f_.numStates;
        for (const auto& [lo, hi] : live) ready = std::min(ready, lo);
        values.push_back({phi, valueWidth(phi), true, ready, std::move(live)});
      }
    }
    std::stable_sort(values.begin(), values.end(),
                     [](const Value& x, const Value& y) { return x.ready < y.ready; });
    const size_t words = (size_t(f_.numStates) + 63) / 64;
    // The bits of [from, to] in word k.
    auto mask = [](int from, int to, size_t k) {
      const int lo = std::max(from, int(k * 64)) - int(k * 64),
                hi = std::min(to, int(k * 64 + 63)) - int(k * 64);
      return (hi == 63 ? ~uint64_t(0) : (uint64_t(1) << (hi + 1)) - 1) & ~((uint64_t(1) << lo) - 1);
    };
    auto overlaps = [&](const std::vector<uint64_t>& used, const Value& v) {
      for (const auto& [from, to] : v.live)
        for (size_t k = size_t(from) / 64; k <= size_t(to) / 64; ++k)
          if (used[k] & mask(from, to, k)) return true;
      return false;
    };
    // (width, phi) -> registers' live states.
    std::map<std::pair<unsigned, bool>, std::vector<std::vector<uint64_t>>> pools;
    for (const Value& v : values) {
      auto& regs = pools[{v.width, v.phi}];
      size_t r = 0;
      while (r < regs.size() && overlaps(regs[r], v)) ++r;
      if (r == regs.size()) {
        regs.emplace_back(words, 0);
        p_.pools[{v.width, v.phi}].emplace_back();
      }
      for (const auto& [from, to] : v.live)
        for (size_t k = size_t(from) / 64; k <= size_t(to) / 64; ++k)
          regs[r][k] |= mask(from, to, k);
      (v.phi ? p_.sharedPhi : p_.sharedValue)[v.inst] = {v.width, r};
      p_.pools[{v.width, v.phi}][r].push_back(v.inst);
      p_.live[v.inst] = v.live;
    }
    // A register that holds one value only keeps that value's name.
    for (bool phi : {false, true}) {
      auto& shared = phi ? p_.sharedPhi : p_.sharedValue;
      std::map<std::pair<unsigned, size_t>, int> holders;
      for (const auto& [inst, reg] : shared) ++holders[reg];
      for (auto it = shared.begin(); it != shared.end();)
        it = holders.at(it->second) == 1 ? shared.erase(it) : std::next(it);
      for (auto& [key, regs] : pools) {
        if (key.second != phi) continue;
        const unsigned w = key.first;
        int k = 0;
        for (size_t r = 0; r < regs.size(); ++r)
          if (holders[{w, r}] > 1) p_.shared.push_back({w, phi, r, k++});
      }
    }
  }

 private:
  const Cdfg& g_;
  const Schedule& s_;
  const FsmPlan& f_;
  RegisterPlan& p_;
};

}  // namespace

RegisterPlan planRegisters(const Cdfg& cdfg, const Schedule& schedule, const FsmPlan& fsm,
                           bool share) {
  RegisterPlan plan;
  Planner planner(cdfg, schedule, fsm, plan);
  planner.decideRegisters();
  if (share)
    planner.shareRegisters();
  else
    planner.ownRegisters();
  return plan;
}

}  // namespace rtlgen
