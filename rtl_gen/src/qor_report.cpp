#include "qor_report.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <llvm/ADT/Triple.h>
#include <llvm/Analysis/AssumptionCache.h>
#include <llvm/Analysis/LoopInfo.h>
#include <llvm/Analysis/ScalarEvolution.h>
#include <llvm/Analysis/TargetLibraryInfo.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/Dominators.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Process.h>
#include <nlohmann/json.hpp>

#include "diagnostics.h"
#include "kernel_compiler.h"

namespace rtlgen {

namespace {

// Lengths of a path, each maximized independently (states with every loop
// taken once, cycles with exact trip counts, cycles with maximum trip counts),
// and `least`: the shortest path in cycles with exact trip counts.
struct Length {
  uint64_t once = 0;
  std::optional<uint64_t> exact = 0;
  std::optional<uint64_t> max = 0;
  std::optional<uint64_t> least = 0;
};

// Cycle figures saturate to "unknown" (null in qor.json) rather than wrap:
// nested loops of 32-bit maximum trip counts exceed 64 bits.
std::optional<uint64_t> add(std::optional<uint64_t> a, std::optional<uint64_t> b) {
  uint64_t sum = 0;
  if (!a || !b || __builtin_add_overflow(*a, *b, &sum)) return std::nullopt;
  return sum;
}
std::optional<uint64_t> mul(std::optional<uint64_t> a, std::optional<uint64_t> b) {
  uint64_t product = 0;
  if (!a || !b || __builtin_mul_overflow(*a, *b, &product)) return std::nullopt;
  return product;
}
std::optional<uint64_t> larger(std::optional<uint64_t> a, std::optional<uint64_t> b) {
  if (!a || !b) return std::nullopt;
  return std::max(*a, *b);
}
std::optional<uint64_t> smaller(std::optional<uint64_t> a, std::optional<uint64_t> b) {
  if (!a || !b) return std::nullopt;
  return std::min(*a, *b);
}
Length operator+(const Length& a, const Length& b) {
  return {a.once + b.once, add(a.exact, b.exact), add(a.max, b.max), add(a.least, b.least)};
}
// Either of two paths: the longest for the upper figures, the shortest for `least`.
Length either(const Length& a, const Length& b) {
  return {std::max(a.once, b.once), larger(a.exact, b.exact), larger(a.max, b.max),
          smaller(a.least, b.least)};
}

class Analyzer {
 public:
  Analyzer(const Cdfg& g, const Schedule& s)
      : g_(g),
        s_(s),
        f_(*g.function),
        dt_(f_),
        li_(dt_),
        tlii_(llvm::Triple(f_.getParent()->getTargetTriple())),
        tli_(tlii_),
        ac_(f_),
        se_(f_, tli_, ac_, dt_, li_) {}

  QorData run() {
    QorData q;
    q.fsmStates = s_.totalStates() + 2;  // idle and done
    for (llvm::Loop* l : li_.getLoopsInPreorder()) loopInfo(l);
    Length whole = region(nullptr);
    q.straightPathStates = int(whole.once);
    // One cycle from idle into the first state, one per state along the path;
    // done is seen in the cycle that enters S_DONE.
    q.scheduledCycles = add(whole.exact, 1);
    q.scheduledMaxCycles = add(whole.max, 1);
    q.scheduledMinCycles = add(whole.least, 1);
    std::map<std::string, int> used;
    for (llvm::Loop* l : li_.getLoopsInPreorder()) {
      QorLoop& ql = loops_.at(l);
      int n = ++used[ql.name];
      if (n > 1) ql.name += "_" + std::to_string(n);
    }
    std::map<const llvm::Loop*, int> loopIndex;
    for (llvm::Loop* l : li_.getLoopsInPreorder()) {
      QorLoop ql = loops_.at(l);
      if (l->getParentLoop()) ql.parent = loops_.at(l->getParentLoop()).name;
      loopIndex[l] = int(q.loops.size());
      q.loops.push_back(ql);
    }
    // The states in the emitter's order (verilog_emitter.cpp, assignStates):
    // S_IDLE, each block's states in block order, S_DONE. The body blocks of
    // a pipelined loop have none; the loop runs in its header's states.
    q.stateLoops.push_back(-1);
    for (size_t b = 0; b < g_.blocks.size(); ++b) {
      const llvm::Loop* l = li_.getLoopFor(g_.blocks[b].bb);
      for (int k = 0; k < s_.blocks[b].numStates; ++k)
        q.stateLoops.push_back(l ? loopIndex.at(l) : -1);
    }
    q.stateLoops.push_back(-1);
    std::map<std::pair<std::string, unsigned>, int> ops;
    for (const CdfgBlock& b : g_.blocks) {
      for (const CdfgOp& op : b.ops) {
        switch (op.kind) {
          case OpKind::Load:
            ++q.memoryReads;
            continue;
          case OpKind::Store:
            ++q.memoryWrites;
            continue;
          case OpKind::ZExt:
          case OpKind::SExt:
          case OpKind::Trunc:
          case OpKind::Freeze:
          case OpKind::Phi:
          case OpKind::Br:
          case OpKind::Switch:
          case OpKind::Ret:
          case OpKind::Unreachable:
          case OpKind::Exit:
            continue;  // wires and control
          default:
            ++ops[{opKindName(op.kind), timingWidth(op)}];
        }
      }
    }
    for (auto& [k, n] : ops) q.operators.push_back({k.first, k.second, n});
    return q;
  }

 private:
  int blockIndex(const llvm::BasicBlock* bb) const { return g_.blockIndex.at(bb); }
  uint64_t blockStates(const llvm::BasicBlock* bb) const {
    return uint64_t(s_.blocks[size_t(blockIndex(bb))].numStates);
  }

  // The node of `bb` inside the region of `loop` (nullptr: the function):
  // the block itself or the outermost inner loop containing it.
  const void* nodeOf(const llvm::BasicBlock* bb, const llvm::Loop* loop) const {
    llvm::Loop* l = li_.getLoopFor(bb);
    if (l == loop) return bb;
    if (!l) return nullptr;
    while (l && l->getParentLoop() != loop) l = l->getParentLoop();
    return l;
  }

  // Longest path through a region: a loop's body from its header to a back
  // edge or an exit (one iteration), or the function from entry to return.
  Length region(const llvm::Loop* loop) {
    std::map<const void*, Length> memo;
    std::set<const void*> active;
    std::function<Length(const void*)> from = [&](const void* node) -> Length {
      if (auto it = memo.find(node); it != memo.end()) return it->second;
      if (active.count(node))
        return Length{0, std::nullopt, std::nullopt, std::nullopt};  // irreducible: no bound
      active.insert(node);
      Length own;
      std::vector<const llvm::BasicBlock*> succs;
      bool isLoop = false;
      for (llvm::Loop* l : li_.getLoopsInPreorder()) {
        if (l == node) {
          isLoop = true;
          own = loopLength(l);
          llvm::SmallVector<llvm::BasicBlock*, 4> exits;
          l->getExitBlocks(exits);
          succs.assign(exits.begin(), exits.end());
          break;
        }
      }
      if (!isLoop) {
        auto* bb = static_cast<const llvm::BasicBlock*>(node);
        uint64_t n = blockStates(bb);
        own = Length{n, n, n, n};
        for (const llvm::BasicBlock* s : llvm::successors(bb)) succs.push_back(s);
      }
      Length rest;
      bool any = false;
      for (const llvm::BasicBlock* s : succs) {
        if (loop && (s == loop->getHeader() || !loop->contains(s))) {
          rest = any ? either(rest, Length{}) : Length{};  // iteration ends: back edge or exit
          any = true;
          continue;
        }
        const void* next = nodeOf(s, loop);
        Length r = from(next);
        rest = any ? either(rest, r) : r;
        any = true;
      }
      active.erase(node);
      Length total = own + rest;
      memo[node] = total;
      return total;
    };
    const llvm::BasicBlock* start = loop ? loop->getHeader() : &f_.getEntryBlock();
    return from(start);
  }

  Length loopLength(const llvm::Loop* l) {
    const QorLoop& ql = loops_.at(l);
    Length it = iteration_.at(l);
    Length total;
    total.once = it.once;
    auto times = [](uint64_t trips, std::optional<uint64_t> per) -> std::optional<uint64_t> {
      if (!trips) return std::nullopt;
      return mul(trips, per);
    };
    if (ql.pipelined) {
      auto pipe = [&](uint64_t trips, std::optional<uint64_t> per) -> std::optional<uint64_t> {
        if (!trips) return std::nullopt;
        return add(mul(trips - 1, uint64_t(ql.initiationInterval)), per);
      };
      total.exact = pipe(ql.tripCount, it.exact);
      total.max = pipe(ql.maxTripCount, it.max);
      total.least = pipe(ql.tripCount, it.least);
    } else {
      total.exact = times(ql.tripCount, it.exact);
      total.max = times(ql.maxTripCount, it.max);
      total.least = times(ql.tripCount, it.least);
    }
    return total;
  }

  // Inner loops first (getLoopsInPreorder lists parents first, so recurse).
  void loopInfo(llvm::Loop* l) {
    if (loops_.count(l)) return;
    for (llvm::Loop* sub : l->getSubLoops()) loopInfo(sub);
    QorLoop q;
    q.depth = int(l->getLoopDepth());
    q.header = l->getHeader()->getName().str();
    q.blocks = int(l->getNumBlocks());
    q.tripCount = se_.getSmallConstantTripCount(l);
    q.maxTripCount = se_.getSmallConstantMaxTripCount(l);
    if (q.tripCount && !q.maxTripCount) q.maxTripCount = q.tripCount;
    llvm::DebugLoc loc = l->getStartLoc();
    if (loc) {
      std::string file = loc->getFilename().str();
      std::string dir = loc->getDirectory().str();
      std::string path =
          (!file.empty() && file[0] != '/' && !dir.empty()) ? dir + "/" + file : file;
      q.location = file.substr(file.find_last_of('/') + 1) + ":" + std::to_string(loc.getLine());
      q.name = sourceLabel(path, loc.getLine());
      if (q.name.empty()) q.name = "loop_" + std::to_string(loc.getLine());
    } else {
      q.name = "loop_" + q.header;
    }
    // A single-block loop the scheduler pipelined (rtlperf's modulo schedule).
    const BlockSchedule& hs = s_.blocks[size_t(blockIndex(l->getHeader()))];
    if (l->getNumBlocks() == 1 && hs.initiationInterval > 0) {
      q.pipelined = true;
      q.initiationInterval = hs.initiationInterval;
    }
    loops_[l] = q;  // region() reads the inner loops' entries
    Length it = region(l);
    iteration_[l] = it;
    QorLoop& stored = loops_[l];
    stored.iterationStates = int(it.once);
    stored.iterationCycles = it.exact ? int(*it.exact) : 0;
    stored.iterationMinCycles = it.least ? int(*it.least) : 0;
    if (!stored.pipelined)
      stored.initiationInterval = stored.iterationCycles ? stored.iterationCycles : int(it.once);
    Length total = loopLength(l);
    stored.cycles = total.exact;
    stored.maxCycles = total.max;
    stored.minCycles = total.least;
  }

  const Cdfg& g_;
  const Schedule& s_;
  llvm::Function& f_;
  llvm::DominatorTree dt_;
  llvm::LoopInfo li_;
  llvm::TargetLibraryInfoImpl tlii_;
  llvm::TargetLibraryInfo tli_;
  llvm::AssumptionCache ac_;
  llvm::ScalarEvolution se_;
  std::map<const llvm::Loop*, QorLoop> loops_;
  std::map<const llvm::Loop*, Length> iteration_;
};

nlohmann::ordered_json optional(std::optional<uint64_t> v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

QorData analyzeQor(const Cdfg& cdfg, const Schedule& schedule) {
  return Analyzer(cdfg, schedule).run();
}

std::string reportJson(const KernelResult& r, const KernelOptions& o, double compileSeconds) {
  using J = nlohmann::ordered_json;
  const QorData& q = r.qor;
  const ModuleStats& s = r.verilog.stats;
  const double criticalPathNs = std::round(s.criticalPathNs * 1000) / 1000;
  J j;
  j["format"] = "navion-qor-1";
  J srcs = J::array();
  for (const std::string& src : o.sources) srcs.push_back(src);
  j["kernel"] = {{"module", o.name},
                 {"top", o.top},
                 {"clock_ns", o.delay.clockNs},
                 {"sources", srcs},
                 {"compile_seconds", std::round(compileSeconds * 1000) / 1000}};
  // The module's figures at the top level (the keys of the former .stats.json).
  j["module"] = o.name;
  j["top"] = o.top;
  j["clock_ns"] = o.delay.clockNs;
  j["states"] = s.states;
  j["register_bits"] = s.registerBits;
  j["memory_bits"] = s.memoryBits;
  j["multipliers"] = s.multipliers;
  j["dividers"] = s.dividers;
  j["fp64_units"] = s.fp64Units;
  j["fp64_operations"] = s.fp64Operations;
  j["critical_path_ns"] = criticalPathNs;
  j["latency"] = {{"fsm_states", q.fsmStates},
                  {"straight_path_states", q.straightPathStates},
                  {"scheduled_cycles", optional(q.scheduledCycles)},
                  {"scheduled_min_cycles", optional(q.scheduledMinCycles)},
                  {"scheduled_max_cycles", optional(q.scheduledMaxCycles)}};
  J loops = J::array();
  for (const QorLoop& l : q.loops) {
    loops.push_back(
        {{"name", l.name},
         {"location", l.location},
         {"depth", l.depth},
         {"parent", l.parent},
         {"header", l.header},
         {"blocks", l.blocks},
         {"iteration_states", l.iterationStates},
         {"iteration_min_cycles", l.iterationMinCycles ? J(l.iterationMinCycles) : J(nullptr)},
         {"trip_count", l.tripCount ? J(l.tripCount) : J(nullptr)},
         {"max_trip_count", l.maxTripCount ? J(l.maxTripCount) : J(nullptr)},
         {"ii_achieved", l.initiationInterval},
         {"pipelined", l.pipelined},
         {"reason", l.pipelined ? "" : "not pipelined"},
         {"cycles", optional(l.cycles)},
         {"min_cycles", optional(l.minCycles)},
         {"max_cycles", optional(l.maxCycles)}});
  }
  j["loops"] = loops;
  J pipelines = J::array();
  for (const LoopPipeline& l : r.schedule.loops) {
    long long line = 0;
    if (size_t c = l.location.find_last_of(':'); c != std::string::npos)
      line = std::strtoll(l.location.c_str() + c + 1, nullptr, 10);
    pipelines.push_back({{"name", l.name},
                         {"location", l.location},
                         {"line", line},
                         {"ii_requested", l.iiRequested},
                         {"ii_achieved", l.iiAchieved},
                         {"pipelined", l.iiAchieved > 0},
                         {"res_mii", l.resMII},
                         {"rec_mii", l.recMII},
                         {"depth", l.depth},
                         {"trip_count", l.tripCount >= 0 ? J(l.tripCount) : J(nullptr)},
                         {"reason", l.reason}});
  }
  j["pipelines"] = pipelines;
  J flatten = J::array();
  for (const FlattenNote& n : r.flattened) {
    flatten.push_back({{"name", n.name},
                       {"location", n.location},
                       {"flattened", n.flattened},
                       {"inner_trip_count", n.innerTripCount},
                       {"reason", n.reason}});
  }
  j["flatten"] = flatten;
  j["state_loops"] = q.stateLoops;
  j["registers"] = {{"bits", s.registerBits}};
  J ops = J::array();
  for (const QorOperator& op : q.operators)
    ops.push_back({{"kind", op.kind}, {"width", op.width}, {"count", op.count}});
  j["operators"] = ops;
  j["units"] = {{"multipliers", s.multipliers}, {"dividers", s.dividers}};
  j["memory_accesses"] = {{"reads", q.memoryReads}, {"writes", q.memoryWrites}};
  J mems = J::array();
  for (const MemoryBank& b : r.memories.banks) {
    const char* kind = b.kind == MemoryKind::Port  ? "port"
                       : b.kind == MemoryKind::Rom ? "rom"
                                                   : "ram";
    uint64_t bits = b.kind == MemoryKind::Port ? 0 : b.depth * b.width;
    mems.push_back({{"name", b.name},
                    {"source", b.sourceName},
                    {"kind", kind},
                    {"words", b.depth ? J(b.depth) : J(nullptr)},
                    {"depth", b.depth},
                    {"width", b.width},
                    {"bits", bits}});
  }
  j["memories"] = mems;
  if (r.region) {
    j["dataflow"] = {{"processes", r.regionStats.processes},
                     {"fifos", r.regionStats.fifos},
                     {"fifo_bits", r.regionStats.fifoBits},
                     {"buffer_bits", r.regionStats.bufferBits}};
  }
  // The modules the top instantiates, each with its own report.
  if (!r.children.empty()) {
    J subs = J::array();
    for (const KernelResult& c : r.children) {
      KernelOptions co = o;
      co.name = c.verilog.interface.moduleName;
      co.top = c.function;
      subs.push_back(J::parse(reportJson(c, co, 0)));
    }
    j["submodules"] = subs;
  }
  j["gates"] = nullptr;
  j["measured"] = nullptr;
  return j.dump(2) + "\n";
}

void writeFileAtomically(const std::string& path, const std::string& text, bool keepUnchanged) {
  if (keepUnchanged) {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::stringstream ss;
      ss << in.rdbuf();
      if (ss.str() == text) return;
    }
  }
  const std::string tmp = path + ".tmp" + std::to_string(llvm::sys::Process::getProcessId());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw CompileError("rtl_gen: error: cannot write " + tmp);
    out << text;
    out.close();
    if (!out) throw CompileError("rtl_gen: error: cannot write " + tmp);
  }
  if (std::error_code ec = llvm::sys::fs::rename(tmp, path)) {
    llvm::sys::fs::remove(tmp);
    throw CompileError("rtl_gen: error: cannot write " + path + ": " + ec.message());
  }
}

void writeReport(const KernelResult& r, const KernelOptions& o, const std::string& dir,
                 double compileSeconds) {
  llvm::sys::fs::create_directories(dir);
  const std::string text = reportJson(r, o, compileSeconds);
  writeFileAtomically(dir + "/" + o.name + ".qor.json", text, false);
}

}  // namespace rtlgen
