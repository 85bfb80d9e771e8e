#include "modulo_scheduler.h"

#include <algorithm>
#include <cstdlib>
#include <functional>

#include <llvm/ADT/PostOrderIterator.h>
#include <llvm/Analysis/AssumptionCache.h>
#include <llvm/Analysis/LoopInfo.h>
#include <llvm/Analysis/PostDominators.h>
#include <llvm/Analysis/ScalarEvolution.h>
#include <llvm/Analysis/TargetLibraryInfo.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/Dominators.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>
#include <llvm/TargetParser/Triple.h>
#include <llvm/Transforms/Utils/LoopUtils.h>

#include "diagnostics.h"
#include "scheduler.h"

namespace rtlgen {

bool LoopPipeline::contains(int block) const {
  return std::find(blocks.begin(), blocks.end(), block) != blocks.end();
}

namespace {

CycleNs later(CycleNs a, CycleNs b) {
  if (a.cycle != b.cycle) return a.cycle > b.cycle ? a : b;
  return {a.cycle, std::max(a.ns, b.ns)};
}

// A combinational step of delay d on inputs ready at `in`.
CycleNs chain(CycleNs in, double d, double clock) {
  if (in.ns > 0 && in.ns + d > clock) in = {in.cycle + 1, 0};
  return {in.cycle, in.ns + d};
}

using OpRef = std::pair<int, int>;  // (block, op)

// The access groups of llvm.loop.parallel_accesses in a loop's ID.
std::set<const llvm::MDNode*> parallelAccessGroups(const llvm::Loop* loop) {
  std::set<const llvm::MDNode*> groups;
  llvm::MDNode* id = loop->getLoopID();
  if (!id) return groups;
  for (unsigned k = 1; k < id->getNumOperands(); ++k) {
    auto* opt = llvm::dyn_cast_or_null<llvm::MDNode>(id->getOperand(k).get());
    if (!opt || opt->getNumOperands() == 0) continue;
    auto* name = llvm::dyn_cast_or_null<llvm::MDString>(opt->getOperand(0).get());
    if (!name || name->getString() != "llvm.loop.parallel_accesses") continue;
    for (unsigned g = 1; g < opt->getNumOperands(); ++g)
      if (auto* n = llvm::dyn_cast_or_null<llvm::MDNode>(opt->getOperand(g).get()))
        groups.insert(n);
  }
  return groups;
}

class LoopScheduler {
 public:
  LoopScheduler(const Cdfg& g, LoopPipeline& loop, const MemoryMap& mem, const DelayModel& model)
      : g_(g), L_(loop), m_(mem), model_(model) {
    for (size_t k = 0; k < L_.blocks.size(); ++k) pos_[L_.blocks[k]] = int(k);
    // Reachability inside one iteration (the back edge excluded).
    size_t n = L_.blocks.size();
    reach_.assign(n, std::vector<bool>(n, false));
    for (size_t k = n; k-- > 0;) {
      for (int s : g_.blocks[L_.blocks[k]].successors) {
        if (s == L_.header || !pos_.count(s)) continue;
        size_t j = size_t(pos_[s]);
        reach_[k][j] = true;
        for (size_t q = 0; q < n; ++q)
          if (reach_[j][q]) reach_[k][q] = true;
      }
    }
    for (int b : L_.blocks)
      for (size_t i = 0; i < g_.blocks[b].ops.size(); ++i) order_.push_back({b, int(i)});
  }

  bool exclusive(int a, int b) const {
    if (a == b) return false;
    int pa = pos_.at(a), pb = pos_.at(b);
    return !reach_[size_t(pa)][size_t(pb)] && !reach_[size_t(pb)][size_t(pa)];
  }

  bool inLoop(const llvm::Value* v) const {
    auto* inst = llvm::dyn_cast<llvm::Instruction>(v);
    if (!inst) return false;
    auto it = g_.blockIndex.find(inst->getParent());
    return it != g_.blockIndex.end() && pos_.count(it->second);
  }

  // Port of a bank an access uses: 0 (the only port, or the read port) or 1 (write port).
  int portOf(const CdfgOp& op) const {
    return L_.dualPortBanks.count(unsigned(op.bank)) && op.kind == OpKind::Store ? 1 : 0;
  }
  bool needsPredicate(const CdfgOp& op) const {
    return op.kind == OpKind::Store ||
           (op.kind == OpKind::Load && m_.banks[unsigned(op.bank)].kind == MemoryKind::Port);
  }

  struct Result {
    std::map<OpRef, OpSchedule> ops;
    std::map<const llvm::PHINode*, CycleNs> phiReady;
    std::map<const llvm::PHINode*, int> phiWrite;
    std::map<int, CycleNs> predReady;
    std::map<const llvm::Value*, int> captureAt;
    int exitAt = 0;
    int depth = 1;
    double criticalNs = 0;
  };

  CycleNs readyOf(const llvm::Value* v, const Result& r) const {
    if (!inLoop(v)) return {0, 0};
    if (auto* phi = llvm::dyn_cast<llvm::PHINode>(v)) return r.phiReady.at(phi);
    auto it = g_.opIndex.find(llvm::cast<llvm::Instruction>(v));
    const OpSchedule& os = r.ops.at(it->second);
    return {os.endState, os.readyNs};
  }

  // Ready time of the condition that selects the edge from -> to.
  CycleNs edgeReady(int from, const Result& r) const {
    CycleNs p = r.predReady.at(from);
    const CdfgOp& term = g_.blocks[from].ops.back();
    if (auto* br = llvm::dyn_cast<llvm::BranchInst>(term.inst); br && br->isConditional())
      p = later(p, readyOf(br->getCondition(), r));
    if (auto* sw = llvm::dyn_cast<llvm::SwitchInst>(term.inst)) {
      CycleNs c = readyOf(sw->getCondition(), r);
      c = chain(
          c,
          model_.timing(OpKind::ICmp, sw->getCondition()->getType()->getIntegerBitWidth()).delayNs +
              0.3,
          model_.clockNs);
      p = later(p, c);
    }
    return p;
  }

  // One attempt at II with the current lower bounds; false with `why` when a
  // constraint fails and cannot be met by delaying operations.
  bool attempt(int ii, bool resources, Result& r, std::string& why) {
    std::map<const llvm::Value*, int> lb;
    const int limit = 4 * int(order_.size()) + 64;
    std::string unsettled;  // the constraint that raised a bound last
    for (int round = 0; round < 400; ++round) {
      r = Result{};
      std::map<std::tuple<int, int, int>, std::vector<std::pair<OpRef, int>>>
          mrt;                                 // (bank, port, slot) -> (op, cycle)
      std::map<std::pair<int, int>, int> urt;  // (unit class, slot) -> operations placed there
      std::map<int, std::vector<OpRef>> bankOps;
      const double clock = model_.clockNs;
      for (int b : L_.blocks) {
        const CdfgBlock& block = g_.blocks[b];
        // Predicate of the block.
        if (b == L_.header) {
          r.predReady[b] = {0, 0};
        } else if (auto same = L_.samePredicate.find(b); same != L_.samePredicate.end()) {
          r.predReady[b] = r.predReady.at(same->second);
        } else {
          CycleNs in{0, 0};
          for (const llvm::BasicBlock* pred : llvm::predecessors(block.bb))
            in = later(in, edgeReady(g_.blockIndex.at(pred), r));
          r.predReady[b] = chain(in, 0.6, clock);
        }
        for (llvm::Instruction* phiInst : block.phis) {
          auto* phi = llvm::cast<llvm::PHINode>(phiInst);
          if (b == L_.header) {
            auto it = lb.find(phi);
            r.phiReady[phi] = {it == lb.end() ? 0 : it->second, 0};
          } else {
            CycleNs in{0, 0};
            for (unsigned k = 0; k < phi->getNumIncomingValues(); ++k) {
              in = later(in, readyOf(phi->getIncomingValue(k), r));
              in = later(in, edgeReady(g_.blockIndex.at(phi->getIncomingBlock(k)), r));
            }
            r.phiReady[phi] = chain(in, 0.4 * phi->getNumIncomingValues(), clock);
          }
        }
        for (size_t i = 0; i < block.ops.size(); ++i) {
          const CdfgOp& op = block.ops[i];
          OpSchedule os;
          bool isTerminator = i + 1 == block.ops.size();
          if (isTerminator) {
            CycleNs c{0, 0};
            if (auto* br = llvm::dyn_cast<llvm::BranchInst>(op.inst); br && br->isConditional())
              c = readyOf(br->getCondition(), r);
            if (auto* sw = llvm::dyn_cast<llvm::SwitchInst>(op.inst))
              c = readyOf(sw->getCondition(), r);
            os.state = os.endState = c.cycle;
            os.startNs = os.readyNs = c.ns;
            r.ops[{b, int(i)}] = os;
            if (b == L_.latch && L_.exits.empty()) r.exitAt = c.cycle;
            continue;
          }
          CycleNs in{0, 0};
          for (const llvm::Value* v : op.inst->operands()) in = later(in, readyOf(v, r));
          bool mem = op.bank >= 0;
          if (mem && needsPredicate(op)) in = later(in, r.predReady[b]);
          if (mem) {
            bool dual = L_.dualPortBanks.count(unsigned(op.bank));
            for (const OpRef& prev : bankOps[op.bank]) {
              const CdfgOp& p = g_.blocks[prev.first].ops[size_t(prev.second)];
              if (exclusive(prev.first, b)) continue;
              if (p.kind != OpKind::Store && op.kind != OpKind::Store) continue;
              int gap = (!dual || p.kind == OpKind::Store) ? 1 : 0;
              in = later(in, {r.ops[prev].state + gap, 0});
            }
          }
          if (auto it = lb.find(op.inst); it != lb.end() && it->second > in.cycle)
            in = {it->second, 0};
          OpTiming t = model_.timing(op.kind, timingWidth(op));
          int s = in.cycle;
          double start = in.ns;
          if (!(start + t.delayNs <= clock || start == 0)) {
            ++s;
            start = 0;
          }
          if (mem && resources) {
            int port = portOf(op);
            for (;; ++s, start = 0) {
              bool busy = false;
              for (auto& [other, cyc] : mrt[{op.bank, port, s % ii}])
                if (cyc != s || !exclusive(other.first, b)) busy = true;
              if (!busy) break;
            }
            mrt[{op.bank, port, s % ii}].push_back({{b, int(i)}, s});
          }
          // A unit limit of a pipelined class (unit_limits.h): at most that
          // many of its operations per slot (the binding gives every
          // operation of a slot its own unit, exclusive blocks included).
          const UnitClass cls = unitClassOf(op.kind);
          if (const int unitMax = model_.units.of(op.kind);
              resources && unitMax > 0 && !isIterativeClass(cls)) {
            while (urt[{int(cls), s % ii}] >= unitMax) {
              ++s;
              start = 0;
            }
            ++urt[{int(cls), s % ii}];
          }
          os = placeOperation(s, start, t);
          if (t.latency == 0) r.criticalNs = std::max(r.criticalNs, os.readyNs);
          r.ops[{b, int(i)}] = os;
          if (mem) bankOps[op.bank].push_back({b, int(i)});
        }
      }
      // Several exits: one decision offset for all of them, once every
      // exit edge's condition (its block's predicate included) is known.
      if (!L_.exits.empty()) {
        r.exitAt = 0;
        for (const LoopPipeline::Exit& e : L_.exits)
          r.exitAt = std::max(r.exitAt, chain(edgeReady(e.from, r), 0.6, clock).cycle);
      }
      // Constraints across iterations: raise lower bounds where violated.
      bool changed = false;
      std::string lastRaise;
      auto raise = [&](const llvm::Value* v, int cycle, const std::string& because) {
        if (cycle > limit) {
          why = because;
          return false;
        }
        int& bound = lb[v];
        if (cycle > bound) {
          lastRaise = because + " -> " + std::to_string(cycle);
          bound = cycle;
          changed = true;
        }
        return true;
      };
      const CdfgBlock& hdr = g_.blocks[L_.header];
      for (llvm::Instruction* phiInst : hdr.phis) {
        auto* phi = llvm::cast<llvm::PHINode>(phiInst);
        const llvm::Value* next = phi->getIncomingValueForBlock(g_.blocks[L_.latch].bb);
        int tp = r.phiReady[phi].cycle;
        int rv = inLoop(next) ? readyOf(next, r).cycle : tp;
        r.phiWrite[phi] = std::max(rv, tp);
        if (rv + 1 - ii > tp) {
          std::string n = sourceName(phi);
          auto* ni = llvm::dyn_cast<llvm::Instruction>(next);
          std::string because = "recurrence: the next value of '" +
                                (n.empty() ? std::string(phi->getName()) : n) + "' (" +
                                (ni ? locationOf(ni) : locationOf(phi)) + ") takes " +
                                std::to_string(rv - tp + 1) + " cycles from its previous value";
          if (!raise(phi, rv + 1 - ii, because)) return false;
        }
      }
      for (auto& [ref, os] : r.ops) {
        const CdfgOp& op = g_.blocks[ref.first].ops[size_t(ref.second)];
        if (op.bank < 0 || !needsPredicate(op)) continue;
        if (os.state < r.exitAt - ii &&
            !raise(op.inst, r.exitAt - ii,
                   "early exit: the exit decision (" +
                       locationOf(g_.blocks[exitDecider(r)].ops.back().inst) + ") comes " +
                       std::to_string(r.exitAt) +
                       " cycles into an iteration, after the memory access at " +
                       locationOf(op.inst)))
          return false;
      }
      for (auto& [bank, list] : bankOps) {
        for (const OpRef& x : list) {
          for (const OpRef& y : list) {
            const CdfgOp& ox = g_.blocks[x.first].ops[size_t(x.second)];
            const CdfgOp& oy = g_.blocks[y.first].ops[size_t(y.second)];
            if (ox.kind != OpKind::Store && oy.kind != OpKind::Store) continue;
            // NAVION_INDEPENDENT promises it for every access of the loop,
            // also for those LLVM's passes rebuilt without the loop's access
            // group (SROA splitting an inlined helper's class copy into a
            // new load and store keeps no !llvm.access.group).
            if (!L_.parallelGroups.empty()) continue;
            int gap = ox.kind == OpKind::Store && oy.kind != OpKind::Store ? 1 : 0;
            int sx = r.ops[x].state, sy = r.ops[y].state;
            if (ii + sy < sx + gap &&
                !raise(oy.inst, sx + gap - ii,
                       "memory recurrence on '" + m_.banks[unsigned(bank)].sourceName + "': the " +
                           (ox.kind == OpKind::Store ? "store" : "load") + " at " +
                           locationOf(ox.inst) + " and the next iteration's " +
                           (oy.kind == OpKind::Store ? "store" : "load") + " at " +
                           locationOf(oy.inst) + " must stay ordered"))
              return false;
          }
        }
      }
      if (changed) {
        if (std::getenv("RTL_GEN_DEBUG_MODULO") && round > 390)
          llvm::errs() << "II " << ii << " round " << round << ": " << lastRaise << "\n";
        unsettled = lastRaise.substr(0, lastRaise.rfind(" -> "));
        continue;
      }
      // Values used after the loop, captured once the iteration is known to run.
      int depth = r.exitAt + 1;
      for (auto& [ref, os] : r.ops) depth = std::max(depth, os.endState + 1);
      for (auto& [phi, w] : r.phiWrite) depth = std::max(depth, w + 1);
      for (const OpRef& ref : order_) {
        const CdfgOp& op = g_.blocks[ref.first].ops[size_t(ref.second)];
        if (op.width && op.kind != OpKind::Store && usedOutside(op.inst)) {
          int c = std::max(r.ops[ref].endState, r.exitAt - ii);
          r.captureAt[op.inst] = c;
          depth = std::max(depth, c + 2);
        }
      }
      for (int b : L_.blocks) {
        for (llvm::Instruction* phi : g_.blocks[b].phis) {
          if (!usedOutside(phi)) continue;
          int c = std::max(r.phiReady[llvm::cast<llvm::PHINode>(phi)].cycle, r.exitAt - ii);
          r.captureAt[phi] = c;
          depth = std::max(depth, c + 2);
        }
      }
      r.depth = depth;
      return true;
    }
    // A bound that keeps rising: a recurrence longer than II that no delay can meet.
    why = "the schedule does not settle" +
          (unsettled.empty() ? std::string() : " (" + unsettled + ")");
    return false;
  }

  // The block whose exit condition is known last (the one that sets exitAt).
  int exitDecider(const Result& r) const {
    if (L_.exits.empty()) return L_.latch;
    int best = L_.exits.front().from;
    for (const LoopPipeline::Exit& e : L_.exits)
      if (chain(edgeReady(e.from, r), 0.6, model_.clockNs).cycle == r.exitAt) best = e.from;
    return best;
  }

  bool usedOutside(const llvm::Instruction* inst) const {
    for (const llvm::User* u : inst->users()) {
      auto* ui = llvm::dyn_cast<llvm::Instruction>(u);
      if (ui && !inLoop(ui)) return true;
    }
    return false;
  }

 private:
  const Cdfg& g_;
  LoopPipeline& L_;
  const MemoryMap& m_;
  const DelayModel& model_;
  std::map<int, int> pos_;
  std::vector<std::vector<bool>> reach_;
  std::vector<OpRef> order_;
};

}  // namespace

// The II a loop asks for. After a partial unroll LLVM's unroller gives the
// unrolled loop the follow-up attributes clang wrote for it as one nested
// node of the new loop ID, so nested nodes are searched too, as are the
// vectorizer's follow-up attributes.
std::optional<int> pipelineRequest(const llvm::Loop* loop) {
  llvm::MDNode* id = loop->getLoopID();
  if (!id) return std::nullopt;
  std::function<std::optional<int>(const llvm::MDNode*, int)> find =
      [&](const llvm::MDNode* node, int depth) -> std::optional<int> {
    for (unsigned k = 1; k < node->getNumOperands(); ++k) {
      auto* opt = llvm::dyn_cast_or_null<llvm::MDNode>(node->getOperand(k).get());
      if (!opt || opt == node || opt->getNumOperands() == 0) continue;
      auto* name = llvm::dyn_cast_or_null<llvm::MDString>(opt->getOperand(0).get());
      if (name && name->getString() == "llvm.loop.pipeline.disable") return 0;
      if (name && name->getString() == "llvm.loop.pipeline.initiationinterval" &&
          opt->getNumOperands() > 1) {
        if (auto* c = llvm::mdconst::dyn_extract<llvm::ConstantInt>(opt->getOperand(1)))
          return int(c->getSExtValue());
      }
      if (!name && depth < 2 && opt->isDistinct() && opt->getOperand(0).get() == opt)
        if (auto r = find(opt, depth + 1)) return r;
      // vectorize(assume_safety) (NAVION_INDEPENDENT): clang moves the loop's
      // other attributes into the vectorizer's follow-up loop ID.
      if (name && name->getString().startswith("llvm.loop.vectorize.followup") && depth < 2)
        for (unsigned f = 1; f < opt->getNumOperands(); ++f)
          if (auto* fl = llvm::dyn_cast_or_null<llvm::MDNode>(opt->getOperand(f).get()))
            if (auto r = find(fl, depth + 1)) return r;
    }
    return std::nullopt;
  };
  return find(id, 0);
}

int resourceMII(const Cdfg& cdfg, const LoopPipeline& loop, const MemoryMap& memories,
                std::string* whyOut, const DelayModel& model) {
  const UnitLimits& limits = model.units;
  // Accesses per (bank, port), grouped where blocks never run in the same iteration.
  std::map<int, int> pos;
  for (size_t k = 0; k < loop.blocks.size(); ++k) pos[loop.blocks[k]] = int(k);
  size_t n = loop.blocks.size();
  std::vector<std::vector<bool>> reach(n, std::vector<bool>(n, false));
  for (size_t k = n; k-- > 0;) {
    for (int s : cdfg.blocks[loop.blocks[k]].successors) {
      if (s == loop.header || !pos.count(s)) continue;
      size_t j = size_t(pos[s]);
      reach[k][j] = true;
      for (size_t q = 0; q < n; ++q)
        if (reach[j][q]) reach[k][q] = true;
    }
  }
  std::map<std::pair<int, int>, std::vector<std::vector<int>>>
      groups;  // (bank, port) -> groups of block positions
  for (int b : loop.blocks) {
    for (const CdfgOp& op : cdfg.blocks[b].ops) {
      if (op.bank < 0) continue;
      int port = loop.dualPortBanks.count(unsigned(op.bank)) && op.kind == OpKind::Store ? 1 : 0;
      auto& gs = groups[{op.bank, port}];
      int p = pos[b];
      bool placed = false;
      for (auto& grp : gs) {
        bool ok = true;
        for (int q : grp)
          if (q == p || reach[size_t(p)][size_t(q)] || reach[size_t(q)][size_t(p)]) ok = false;
        if (ok) {
          grp.push_back(p);
          placed = true;
          break;
        }
      }
      if (!placed) gs.push_back({p});
    }
  }
  int mii = 1;
  // Unit limits of the pipelined classes: ceil(operations / units).
  int perClass[kUnitClasses] = {};
  for (int b : loop.blocks)
    for (const CdfgOp& op : cdfg.blocks[b].ops)
      if (const UnitClass c = unitClassOf(op.kind); c != UnitClass::None && !isIterativeClass(c))
        ++perClass[int(c)];
  // A binary64 divider or square root of the loop is its own unit (or C
  // copies of it, --fp64-copies, started in turn), busy for its latency: a
  // new iteration may start it only latency / C cycles later.
  const int copies = std::max(1, model.iterativeCopies);
  for (int b : loop.blocks)
    for (const CdfgOp& op : cdfg.blocks[b].ops)
      if (isIterativeClass(unitClassOf(op.kind))) {
        const int busy = int(model.fp64Unit(op.kind).latency);
        const int gap = (busy + copies - 1) / copies;
        if (gap > mii) {
          mii = gap;
          if (whyOut)
            *whyOut = std::string("the binary64 ") + unitClassName(unitClassOf(op.kind)) + " at " +
                      locationOf(op.inst) + " is busy for " + std::to_string(busy) + " cycles" +
                      (copies > 1 ? " (" + std::to_string(copies) + " copies)" : "");
        }
      }
  for (int c = 0; c < kUnitClasses; ++c) {
    const int units = limits.max[c];
    if (units <= 0 || perClass[c] == 0) continue;
    const int need = (perClass[c] + units - 1) / units;
    if (need > mii) {
      mii = need;
      if (whyOut)
        *whyOut = std::string("unit limit: ") + std::to_string(perClass[c]) + " fp64 " +
                  unitClassName(UnitClass(c)) + " operations per iteration on " +
                  std::to_string(units) + " units";
    }
  }
  for (auto& [key, gs] : groups) {
    if (int(gs.size()) > mii) {
      mii = int(gs.size());
      if (whyOut) {
        const MemoryBank& bank = memories.banks[unsigned(key.first)];
        bool dual = loop.dualPortBanks.count(unsigned(key.first));
        *whyOut = "memory port: '" + bank.sourceName + "' has " + std::to_string(gs.size()) + " " +
                  (dual ? (key.second ? "writes" : "reads") : "accesses") +
                  " per iteration on one " + (dual ? (key.second ? "write " : "read ") : "") +
                  "port";
      }
    }
  }
  return mii;
}

std::vector<LoopPipeline> pipelineLoops(const Cdfg& cdfg, const MemoryMap& memories,
                                        const DelayModel& model, Schedule& schedule) {
  std::vector<LoopPipeline> out;
  llvm::Function& fn = *cdfg.function;
  llvm::DominatorTree dt(fn);
  llvm::PostDominatorTree pdt(fn);
  llvm::LoopInfo li(dt);
  llvm::TargetLibraryInfoImpl tlii(llvm::Triple(fn.getParent()->getTargetTriple()));
  llvm::TargetLibraryInfo tli(tlii);
  llvm::AssumptionCache ac(fn);
  llvm::ScalarEvolution se(fn, tli, ac, dt, li);
  std::vector<llvm::BasicBlock*> rpo;
  for (llvm::BasicBlock* bb : llvm::ReversePostOrderTraversal<llvm::Function*>(&fn))
    rpo.push_back(bb);

  for (llvm::Loop* loop : li.getLoopsInPreorder()) {
    std::optional<int> ii = pipelineRequest(loop);
    if (!ii || *ii < 1) continue;
    LoopPipeline L;
    L.iiRequested = *ii;
    L.parallelGroups = parallelAccessGroups(loop);
    llvm::DebugLoc start = loop->getStartLoc();
    L.location = start ? locationOf(start) : locationOf(loop->getHeader()->getTerminator());
    L.name = labelAbove(start);
    L.header = cdfg.blockIndex.at(loop->getHeader());
    if (unsigned tc = se.getSmallConstantTripCount(loop)) L.tripCount = tc;
    auto fallback = [&](const std::string& reason) {
      L.iiAchieved = 0;
      L.reason = reason;
      out.push_back(L);
    };
    if (!loop->getSubLoops().empty()) {
      fallback("it contains a nested loop (flatten it or pipeline the inner loop)");
      continue;
    }
    std::string streamAt;
    for (llvm::BasicBlock* bb : loop->blocks())
      for (const CdfgOp& op : cdfg.blocks[size_t(cdfg.blockIndex.at(bb))].ops)
        if (isWaitOp(op.kind) && streamAt.empty()) streamAt = callerLocationOf(op.inst);
    if (!streamAt.empty()) {
      fallback("its stream access at " + streamAt +
               " blocks on a handshake, which a pipelined loop cannot wait for yet");
      continue;
    }
    llvm::BasicBlock* latch = loop->getLoopLatch();
    // Exits into a block that is only `unreachable` (a switch's impossible
    // default) are never taken and do not count.
    llvm::SmallVector<llvm::BasicBlock*, 4> exiting;
    for (llvm::BasicBlock* bb : loop->blocks())
      for (llvm::BasicBlock* succ : llvm::successors(bb))
        if (!loop->contains(succ) &&
            !llvm::isa<llvm::UnreachableInst>(succ->getFirstNonPHIOrDbg()) &&
            std::find(exiting.begin(), exiting.end(), bb) == exiting.end())
          exiting.push_back(bb);
    if (!latch) {
      fallback("it has several back edges");
      continue;
    }
    if (exiting.empty()) {
      fallback("it never leaves");
      continue;
    }
    L.latch = cdfg.blockIndex.at(latch);
    if (exiting.size() == 1 && exiting[0] == latch) {
      auto* br = llvm::dyn_cast<llvm::BranchInst>(latch->getTerminator());
      if (!br || !br->isConditional()) {
        fallback("its latch does not end in a conditional branch");
        continue;
      }
      L.exitOnTrue = !loop->contains(br->getSuccessor(0));
      L.exitBlock = cdfg.blockIndex.at(br->getSuccessor(L.exitOnTrue ? 0 : 1));
    } else {
      // Exits in block order; an exiting block with two edges to one target gives one exit.
      for (llvm::BasicBlock* bb : rpo) {
        if (std::find(exiting.begin(), exiting.end(), bb) == exiting.end()) continue;
        for (llvm::BasicBlock* succ : llvm::successors(bb)) {
          if (loop->contains(succ) || llvm::isa<llvm::UnreachableInst>(succ->getFirstNonPHIOrDbg()))
            continue;
          LoopPipeline::Exit e{cdfg.blockIndex.at(bb), cdfg.blockIndex.at(succ)};
          bool dup = false;
          for (const LoopPipeline::Exit& x : L.exits)
            dup = dup || (x.from == e.from && x.to == e.to);
          if (!dup) L.exits.push_back(e);
        }
      }
      L.exitBlock = L.exits.front().to;
    }
    for (llvm::BasicBlock* bb : rpo)
      if (loop->contains(bb)) L.blocks.push_back(cdfg.blockIndex.at(bb));
    // A block runs in an iteration exactly when the highest dominator in the
    // loop that it post-dominates runs: it takes that block's predicate,
    // instead of one that waits for every branch between them.
    for (int b : L.blocks) {
      if (b == L.header) continue;
      llvm::BasicBlock* bb = cdfg.blocks[size_t(b)].bb;
      const llvm::DomTreeNode* node = dt.getNode(bb);
      int top = -1;
      for (const llvm::DomTreeNode* up = node ? node->getIDom() : nullptr;
           up && loop->contains(up->getBlock()); up = up->getIDom())
        if (pdt.dominates(bb, up->getBlock())) top = cdfg.blockIndex.at(up->getBlock());
      if (top >= 0) L.samePredicate[b] = top;
    }
    std::string unsupported;
    std::map<unsigned, std::pair<bool, bool>> access;  // bank -> (read, written)
    for (int b : L.blocks) {
      for (const CdfgOp& op : cdfg.blocks[b].ops) {
        if ((op.kind == OpKind::UDiv || op.kind == OpKind::SDiv || op.kind == OpKind::URem ||
             op.kind == OpKind::SRem) &&
            op.width > 1 && unsupported.empty())
          unsupported = "the divider at " + locationOf(op.inst) + " is not pipelined";
        if (op.kind == OpKind::Ret || op.kind == OpKind::Unreachable)
          unsupported = "it contains a return";
        if (op.bank >= 0) {
          auto& a = access[unsigned(op.bank)];
          (op.kind == OpKind::Store ? a.second : a.first) = true;
        }
      }
    }
    if (!unsupported.empty()) {
      fallback(unsupported);
      continue;
    }
    for (auto& [bank, rw] : access) {
      const MemoryBank& mb = memories.banks[bank];
      const bool twoPorts = (mb.kind == MemoryKind::Ram && !mb.byteLanes) ||
                            (mb.kind == MemoryKind::Port && mb.dualPort);
      if (rw.first && rw.second && twoPorts) L.dualPortBanks.insert(bank);
    }

    LoopScheduler ls(cdfg, L, memories, model);
    std::string resWhy;
    L.resMII = resourceMII(cdfg, L, memories, &resWhy, model);
    LoopScheduler::Result r;
    std::string recWhy, lastWhy;
    L.recMII = 0;
    for (int k = 1; k <= std::max(64, L.iiRequested + 64); ++k) {
      std::string w;
      if (ls.attempt(k, /*resources=*/false, r, w)) {
        L.recMII = k;
        break;
      }
      recWhy = w;
    }
    if (L.recMII == 0) {
      fallback("no II up to 64 meets its recurrences: " + recWhy);
      continue;
    }
    int first = std::max({L.iiRequested, L.resMII, L.recMII});
    bool ok = false;
    for (int k = first; k <= first + 64; ++k) {
      std::string w;
      if (ls.attempt(k, /*resources=*/true, r, w)) {
        L.iiAchieved = k;
        ok = true;
        break;
      }
      lastWhy = w;
    }
    if (!ok) {
      fallback("no II up to " + std::to_string(first + 64) + " schedules: " + lastWhy);
      continue;
    }
    if (L.iiAchieved > L.iiRequested) {
      if (L.recMII > L.iiRequested && L.recMII >= L.resMII)
        L.reason = recWhy;
      else if (L.resMII > L.iiRequested)
        L.reason = resWhy;
      else
        L.reason = "resources and recurrences together: " + lastWhy;
    }
    L.depth = r.depth;
    L.phiReady = r.phiReady;
    L.phiWrite = r.phiWrite;
    L.predReady = r.predReady;
    L.captureAt = r.captureAt;
    L.exitAt = r.exitAt;
    for (int b : L.blocks) {
      BlockSchedule& bs = schedule.blocks[size_t(b)];
      bs.initiationInterval = L.iiAchieved;
      bs.numStates = b == L.header ? L.iiAchieved : 0;
      for (size_t i = 0; i < bs.ops.size(); ++i) bs.ops[i] = r.ops.at({b, int(i)});
    }
    schedule.criticalPathNs = std::max(schedule.criticalPathNs, r.criticalNs);
    out.push_back(L);
  }
  return out;
}

std::string loopNote(const LoopPipeline& L) {
  std::string n =
      L.location + ": note: loop" + (L.name.empty() ? std::string() : " '" + L.name + "'");
  if (L.iiAchieved == 0)
    return n + " not pipelined: " + L.reason + "; it keeps the sequential schedule";
  n += " pipelined at II=" + std::to_string(L.iiAchieved) + " (requested " +
       std::to_string(L.iiRequested) + "), depth " + std::to_string(L.depth);
  if (L.tripCount >= 0) n += ", " + std::to_string(L.tripCount) + " iterations";
  if (!L.reason.empty()) n += "; II is larger: " + L.reason;
  return n;
}

}  // namespace rtlgen
