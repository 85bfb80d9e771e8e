#include "stream_ports.h"

#include <algorithm>
#include <map>

#include <llvm/Analysis/AssumptionCache.h>
#include <llvm/Analysis/LoopInfo.h>
#include <llvm/Analysis/ScalarEvolution.h>
#include <llvm/Analysis/TargetLibraryInfo.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Dominators.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>
#include <llvm/TargetParser/Triple.h>

#include "diagnostics.h"

namespace rtlgen {

namespace {

bool callsNamed(const llvm::Value* v, const char* name) {
  auto* call = llvm::dyn_cast<llvm::CallInst>(v);
  return call && call->getCalledFunction() && call->getCalledFunction()->getName() == name;
}

}  // namespace

bool isStreamRead(const llvm::Value* v) { return callsNamed(v, "navion_stream_read"); }
bool isStreamWrite(const llvm::Value* v) { return callsNamed(v, "navion_stream_write"); }
bool isStreamDeclare(const llvm::Value* v) { return callsNamed(v, "navion_stream_declare"); }
bool isDataflowMarker(const llvm::Value* v) { return callsNamed(v, "navion_dataflow_marker"); }

const llvm::Value* streamOf(const llvm::Value* access) {
  return llvm::cast<llvm::CallInst>(access)->getArgOperand(0)->stripPointerCasts();
}

std::vector<StreamPort> findStreamPorts(llvm::Function& fn) {
  std::map<const llvm::Argument*, StreamPort> ports;
  std::vector<llvm::CallInst*> accesses;
  for (llvm::Instruction& inst : llvm::instructions(fn)) {
    if (isStreamDeclare(&inst)) {
      fail(callerLocationOf(&inst),
           "a navion::stream declared in " + sourceName(&fn) +
               ", which is no dataflow region; declare streams in a function that starts with "
               "NAVION_DATAFLOW and pass them to its processes");
    }
    if (!isStreamRead(&inst) && !isStreamWrite(&inst)) continue;
    auto* call = llvm::cast<llvm::CallInst>(&inst);
    const auto* arg = llvm::dyn_cast<llvm::Argument>(streamOf(call));
    if (!arg) {
      fail(callerLocationOf(&inst),
           "this stream access in " + sourceName(&fn) +
               " does not go through a parameter of the function; pass each "
               "navion::stream by reference as a parameter of its own");
    }
    const StreamDir dir = isStreamRead(call) ? StreamDir::In : StreamDir::Out;
    const unsigned bits =
        unsigned(llvm::cast<llvm::ConstantInt>(call->getArgOperand(isStreamRead(call) ? 1 : 2))
                     ->getZExtValue());
    auto [it, fresh] = ports.try_emplace(arg);
    StreamPort& p = it->second;
    if (fresh) {
      p.sourceName = sourceName(arg);
      if (p.sourceName.empty()) p.sourceName = "stream" + std::to_string(arg->getArgNo());
      p.name = p.sourceName;
      p.argIndex = int(arg->getArgNo());
      p.bits = bits;
      p.dir = dir;
      p.location = callerLocationOf(&inst);
    } else if (p.dir != dir) {
      fail(callerLocationOf(&inst),
           sourceName(&fn) + " both reads and writes stream '" + p.sourceName + "' (first " +
               (p.dir == StreamDir::In ? "read" : "written") + " at " + p.location +
               "); a stream has one writer and one reader, in different processes");
    }
    accesses.push_back(call);
  }
  if (ports.empty()) return {};

  // Elements moved per call where every access runs a known number of times.
  llvm::DominatorTree dt(fn);
  llvm::LoopInfo li(dt);
  llvm::TargetLibraryInfoImpl tlii(llvm::Triple(fn.getParent()->getTargetTriple()));
  llvm::TargetLibraryInfo tli(tlii);
  llvm::AssumptionCache ac(fn);
  llvm::ScalarEvolution se(fn, tli, ac, dt, li);
  std::vector<llvm::BasicBlock*> exits;
  for (llvm::BasicBlock& bb : fn)
    if (llvm::isa<llvm::ReturnInst>(bb.getTerminator())) exits.push_back(&bb);
  std::map<const llvm::Argument*, std::optional<uint64_t>> counts;
  for (auto& [arg, p] : ports) counts[arg] = 0;
  for (llvm::CallInst* call : accesses) {
    const auto* arg = llvm::cast<llvm::Argument>(streamOf(call));
    std::optional<uint64_t>& total = counts[arg];
    if (!total) continue;
    llvm::BasicBlock* bb = call->getParent();
    uint64_t n = 1;
    bool known = true;
    for (llvm::Loop* l = li.getLoopFor(bb); l && known; l = l->getParentLoop()) {
      const unsigned tc = se.getSmallConstantTripCount(l);
      llvm::BasicBlock* latch = l->getLoopLatch();
      known = tc != 0 && latch && dt.dominates(bb, latch);
      n *= tc;
      bb = l->getHeader();
    }
    for (llvm::BasicBlock* e : exits) known = known && dt.dominates(bb, e);
    if (known)
      *total += n;
    else
      total.reset();
  }
  std::vector<StreamPort> out;
  for (auto& [arg, p] : ports) {
    p.count = counts[arg];
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(),
            [](const StreamPort& a, const StreamPort& b) { return a.argIndex < b.argIndex; });
  return out;
}

}  // namespace rtlgen
