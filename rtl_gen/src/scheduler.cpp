#include "scheduler.h"

#include <algorithm>
#include <map>
#include <set>

#include <llvm/IR/Instructions.h>

namespace rtlgen {

int Schedule::totalStates() const {
  int n = 0;
  for (const BlockSchedule& b : blocks) n += b.numStates;
  return n;
}

OpSchedule placeOperation(int state, double startNs, const OpTiming& t) {
  OpSchedule os;
  os.state = state;
  os.startNs = startNs;
  os.endState = state + int(t.latency);
  os.readyNs = t.latency > 0 ? t.outputNs : startNs + t.delayNs;
  return os;
}

unsigned timingWidth(const CdfgOp& op) {
  unsigned w = op.width;
  for (const llvm::Value* v : op.inst->operands())
    if (v->getType()->isIntegerTy()) w = std::max(w, v->getType()->getIntegerBitWidth());
  return w;
}

Schedule scheduleCdfg(const Cdfg& cdfg, const DelayModel& model) {
  Schedule sched;
  const double clock = model.clockNs;
  for (const CdfgBlock& block : cdfg.blocks) {
    BlockSchedule bs;
    bs.ops.resize(block.ops.size());
    std::map<int, std::set<int>> bankBusy;  // bank -> states with an access
    std::map<int, int> lastAccess;          // bank -> state of the latest access
    int lastEnd = 0;
    // A stream operator has a state of its own: everything before it has
    // finished, everything after it starts in a later state (its state is
    // held until the handshake fires, so nothing else may repeat in it).
    int floor = 0, lastUsed = -1;
    // Binary64 unit limits (unit_limits.h): starts per state of a pipelined
    // class, busy operations per state of an iterative one.
    std::map<std::pair<int, int>, int> unitUse;  // (class, state) -> operations
    for (size_t i = 0; i < block.ops.size(); ++i) {
      const CdfgOp& op = block.ops[i];
      OpTiming t = model.timing(op.kind, timingWidth(op));
      bool isTerminator = i + 1 == block.ops.size();
      int earliest = 0;
      for (int d : op.deps) earliest = std::max(earliest, bs.ops[d].endState);
      if (op.bank >= 0 && lastAccess.count(op.bank))
        earliest = std::max(earliest, lastAccess[op.bank] + 1);
      if (isTerminator) earliest = std::max(earliest, lastEnd);
      earliest = std::max(earliest, floor);
      const bool waits = isWaitOp(op.kind);
      if (waits) earliest = std::max(earliest, lastUsed + 1);
      const UnitClass cls = unitClassOf(op.kind);
      const int unitMax = model.units.of(op.kind);
      const int busyFor = isIterativeClass(cls) ? std::max(1, int(t.latency)) : 1;
      auto unitFree = [&](int s) {
        if (unitMax <= 0) return true;
        for (int k = 0; k < busyFor; ++k) {
          auto it = unitUse.find({int(cls), s + k});
          if (it != unitUse.end() && it->second >= unitMax) return false;
        }
        return true;
      };
      int s = earliest;
      double start = 0;
      for (;; ++s) {
        start = 0;
        for (int d : op.deps)
          if (bs.ops[d].endState == s) start = std::max(start, bs.ops[d].readyNs);
        bool fits = start + t.delayNs <= clock || start == 0;
        bool portFree = op.bank < 0 || !bankBusy[op.bank].count(s);
        if (fits && portFree && unitFree(s)) break;
      }
      if (unitMax > 0)
        for (int k = 0; k < busyFor; ++k) ++unitUse[{int(cls), s + k}];
      OpSchedule& os = bs.ops[i];
      os = placeOperation(s, start, t);
      if (t.latency == 0) sched.criticalPathNs = std::max(sched.criticalPathNs, os.readyNs);
      if (op.bank >= 0) {
        bankBusy[op.bank].insert(s);
        lastAccess[op.bank] = s;
      }
      lastEnd = std::max(lastEnd, os.endState);
      lastUsed = std::max(lastUsed, os.endState);
      if (waits) floor = s + 1;
    }
    bs.numStates = block.ops.empty() ? 1 : bs.ops.back().state + 1;
    sched.blocks.push_back(std::move(bs));
  }
  return sched;
}

}  // namespace rtlgen
