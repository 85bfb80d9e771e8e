#include "verilog_emitter.h"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <llvm/ADT/SmallString.h>
#include <llvm/IR/CFG.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>

#include "diagnostics.h"
#include "naming.h"
#include "unit_binding.h"

namespace rtlgen {

std::string verilogLiteral(const llvm::APInt& value) {
  unsigned w = value.getBitWidth();
  if (w == 1) return value.isZero() ? "1'b0" : "1'b1";
  llvm::SmallString<40> s;
  value.toString(s, 16, /*Signed=*/false);
  std::string hex(s.str());
  for (char& c : hex) c = char(std::tolower(static_cast<unsigned char>(c)));
  return std::to_string(w) + "'h" + hex;
}

namespace {

std::string range(unsigned w) { return w <= 1 ? std::string() : "[" + std::to_string(w - 1) + ":0] "; }

unsigned widthOf(const llvm::Value* v) {
  if (v->getType()->isFloatingPointTy()) return unsigned(v->getType()->getPrimitiveSizeInBits());  // its bits
  return v->getType()->isIntegerTy() ? v->getType()->getIntegerBitWidth() : 0;
}

// rtl_gen/lib/fp64 module of a binary64 operation, and the helpers it needs (fp64_units.json).
const char* fp64Module(OpKind k) {
  switch (k) {
    case OpKind::FAdd: case OpKind::FSub: return "fp64_add";
    case OpKind::FMul: return "fp64_mul";
    case OpKind::FDiv: return "fp64_div";
    case OpKind::FSqrt: return "fp64_sqrt";
    case OpKind::FCmp: return "fp64_cmp";
    case OpKind::FFromInt: return "fp64_from_int";
    case OpKind::FToInt: return "fp64_to_int";
    case OpKind::FFromF32: return "fp64_from_f32";
    case OpKind::FToF32: return "fp64_to_f32";
    default: return "";
  }
}
std::vector<std::string> fp64Needs(OpKind k) {
  switch (k) {
    case OpKind::FAdd: case OpKind::FSub: case OpKind::FMul: return {"fp64_stage", "fp64_lzc_norm", "fp64_round_pack"};
    case OpKind::FDiv: case OpKind::FSqrt: case OpKind::FFromInt: return {"fp64_lzc_norm", "fp64_round_pack"};
    case OpKind::FFromF32: return {"fp64_lzc_norm"};
    case OpKind::FToF32: return {"fp64_round_pack"};
    default: return {};
  }
}

class Emitter {
 public:
  Emitter(const Cdfg& g, const Schedule& s, const MemoryMap& m, const DelayModel& model, const EmitOptions& o)
      : g_(g), s_(s), m_(m), model_(model), o_(o) {}

  VerilogModule run() {
    for (const char* n : {"clk", "rst", "start", "done", "idle", "return_value", "state"}) names_.reserve(n);
    names_.reserve(o_.moduleName);
    names_.reserve(o_.moduleName + "_q");
    for (size_t k = 0; k < s_.loops.size(); ++k)
      if (s_.loops[k].iiAchieved > 0) pipes_.push_back(&s_.loops[k]);
    blockLoop_.assign(g_.blocks.size(), -1);
    for (size_t k = 0; k < pipes_.size(); ++k)
      for (int b : pipes_[k]->blocks) blockLoop_[size_t(b)] = int(k);
    assignStates();
    binding_ = bindUnits(g_, s_, model_, o_.shareUnits);
    nameValues();
    namePipelines();
    decideRegisters();
    shareRegisters();
    VerilogModule out;
    out.interface.moduleName = o_.moduleName;
    std::ostringstream body;
    emitBody(body, out);
    std::ostringstream text;
    emitHeader(text, out);
    text << body.str();
    text << "endmodule\n`default_nettype wire\n";
    out.text = text.str();
    out.libraryModules.assign(libs_.begin(), libs_.end());
    out.stats.states = numStates_;
    out.stats.registerBits = registerBits_;
    out.stats.memoryBits = m_.totalBits();
    out.stats.multipliers = multipliers_;
    out.stats.dividers = dividers_;
    out.stats.fp64Units = fp64Units_;
    out.stats.fp64Operations = fp64Operations_;
    out.binding = binding_;
    out.stats.criticalPathNs = s_.criticalPathNs;
    return out;
  }

 private:
  // ---- states -------------------------------------------------------------
  void assignStates() {
    stateNames_.push_back("S_IDLE");
    firstState_.resize(g_.blocks.size());
    NameTable stateTable;
    stateTable.reserve("S_IDLE");
    stateTable.reserve("S_DONE");
    for (size_t b = 0; b < g_.blocks.size(); ++b) {
      firstState_[b] = int(stateNames_.size());
      std::string bn = verilogIdentifier(g_.blocks[b].bb->getName().str(), "bb");
      for (int k = 0; k < s_.blocks[b].numStates; ++k) {
        stateNames_.push_back(stateTable.unique("S_" + bn + "_" + std::to_string(k)));
      }
    }
    for (const LoopPipeline* L : pipes_)
      for (int b : L->blocks) firstState_[size_t(b)] = firstState_[size_t(L->header)];
    doneState_ = int(stateNames_.size());
    stateNames_.push_back("S_DONE");
    numStates_ = int(stateNames_.size());
    stateWidth_ = 1;
    while ((1 << stateWidth_) < numStates_) ++stateWidth_;
  }
  std::string stateOf(int block, int k) const { return stateNames_[firstState_[block] + k]; }
  std::string inState(int block, int k) const { return "(state == " + stateOf(block, k) + ")"; }
  int lastState(int block) const { return s_.blocks[block].numStates - 1; }

  // ---- values -------------------------------------------------------------
  // Signals derived from a value's name (register, divider outputs, unit status).
  static constexpr const char* kSuffixes[] = {"", "_q", "_rem", "_quo", "_valid", "_eq", "_lt", "_gt", "_un"};

  std::string baseName(const llvm::Value* v, const std::string& fallback) {
    std::string n = v->hasName() ? v->getName().str() : fallback;
    std::string base = verilogIdentifier(n, fallback);
    std::string cand = base;
    auto taken = [&](const std::string& c) {
      for (const char* sfx : kSuffixes)
        if (names_.has(c + sfx)) return true;
      return false;
    };
    for (int i = 1; taken(cand); ++i) cand = base + "_" + std::to_string(i);
    for (const char* sfx : kSuffixes) names_.reserve(cand + sfx);
    return cand;
  }

  void nameValues() {
    llvm::Function* fn = g_.function;
    for (const MemoryBank& bank : m_.banks) {
      names_.reserve(bank.name);
      for (const char* sfx : {"_addr", "_ce", "_we", "_wdata", "_rdata", "_mem", "_waddr"}) names_.reserve(bank.name + sfx);
    }
    std::set<int> memArgs;
    for (const MemoryBank& bank : m_.banks)
      if (bank.kind == MemoryKind::Port) memArgs.insert(bank.argIndex);
    for (llvm::Argument& arg : fn->args()) {
      if (arg.getType()->isPointerTy()) {
        if (!memArgs.count(int(arg.getArgNo())) && !arg.use_empty()) {
          // A pointer parameter that is never dereferenced needs no port.
        }
        continue;
      }
      if (!arg.getType()->isIntegerTy() && !arg.getType()->isDoubleTy() && !arg.getType()->isFloatTy()) {
        throw CompileError(locationOf(fn) + ": error: parameter " + std::to_string(arg.getArgNo() + 1) + " of " +
                           sourceName(fn) + " has a type rtl_gen cannot pass (floating point or aggregate)");
      }
      std::string src = sourceName(&arg);
      std::string n = baseName(&arg, src.empty() ? "arg" + std::to_string(arg.getArgNo()) : src);
      if (!src.empty()) {
        // Prefer the plain C++ name for the port itself.
      }
      argPort_[&arg] = n;
      argReg_[&arg] = n + "_q";
      scalars_.push_back({n, int(arg.getArgNo()), widthOf(&arg)});
    }
    int counter = 0;
    for (const CdfgBlock& b : g_.blocks) {
      for (llvm::Instruction* phi : b.phis) valueName_[phi] = baseName(phi, "phi" + std::to_string(counter++));
      for (const CdfgOp& op : b.ops)
        if (op.width && op.kind != OpKind::Store) valueName_[op.inst] = baseName(op.inst, "t" + std::to_string(counter++));
    }
  }

  // Whether a value is used anywhere it is not available as a same-state wire.
  void decideRegisters() {
    auto useAt = [&](const llvm::Value* v, int block, int state) {
      auto* inst = llvm::dyn_cast<llvm::Instruction>(v);
      if (!inst) return;
      if (llvm::isa<llvm::PHINode>(inst)) {
        reads_[inst].push_back({block, state});  // a phi is always a register
        return;
      }
      auto it = g_.opIndex.find(inst);
      if (it == g_.opIndex.end()) return;
      const OpSchedule& os = s_.blocks[it->second.first].ops[it->second.second];
      if (it->second.first == block && os.endState == state) return;
      needsReg_.insert(inst);
      // Its register is read in (block, state); state -1: anywhere in the
      // pipelined loop of `block` (see shareRegisters).
      reads_[inst].push_back({block, state});
    };
    for (size_t b = 0; b < g_.blocks.size(); ++b) {
      const CdfgBlock& block = g_.blocks[b];
      if (blockLoop_[b] >= 0) {
        // Pipelined: values of the loop travel in shift registers; values from
        // outside need their registers, values leaving it are captured.
        for (const CdfgOp& op : block.ops)
          for (const llvm::Value* v : op.inst->operands())
            if (valueLoop(v) != blockLoop_[b]) useAt(v, int(b), -1);
        for (int succ : block.successors)
          for (llvm::Instruction* phi : g_.blocks[succ].phis) {
            auto* p = llvm::cast<llvm::PHINode>(phi);
            int idx = p->getBasicBlockIndex(block.bb);
            if (idx >= 0 && valueLoop(p->getIncomingValue(unsigned(idx))) != blockLoop_[b])
              useAt(p->getIncomingValue(unsigned(idx)), int(b), -1);
          }
        continue;
      }
      for (size_t i = 0; i < block.ops.size(); ++i) {
        int st = s_.blocks[b].ops[i].state;
        for (const llvm::Value* v : block.ops[i].inst->operands()) useAt(v, int(b), st);
        // A terminator reads its operands in the block's last state (emitTerminator).
        if (i + 1 == block.ops.size() && st != lastState(int(b)))
          for (const llvm::Value* v : block.ops[i].inst->operands()) useAt(v, int(b), lastState(int(b)));
      }
      for (int succ : block.successors) {
        for (llvm::Instruction* phi : g_.blocks[succ].phis) {
          auto* p = llvm::cast<llvm::PHINode>(phi);
          int idx = p->getBasicBlockIndex(block.bb);
          if (idx >= 0) useAt(p->getIncomingValue(unsigned(idx)), int(b), lastState(int(b)));
        }
      }
    }
  }

  // Registers shared by values of the FSM's blocks (not of pipelined loops)
  // that are never live at once. A value's register is live out of a state
  // when the value is needed after that state: it is written at the end of
  // the state the value is ready in and read in later states, of its own
  // block or of others. Two values may share a register when no state has
  // both live out of it (a read in the state a value is written in is fine:
  // the write lands at the end of the state).
  //
  // Liveness runs on the graph of the FSM's blocks, a pipelined loop being
  // one node whose states are all live when a value enters it: backward
  // from every block that reads a value, up to the block that defines it.
  // Within a block the states follow one another, one per cycle: a value is
  // live from its block's first state (or the end of its ready state) to
  // the state before its last read there, or to the block's end when it is
  // live out of the block. Per width, the values are placed in order of
  // their ready state into the lowest register that none of their live
  // states uses. The value's <v>_q becomes a wire on its register.
  void shareRegisters() {
    if (!o_.shareRegisters) return;
    const size_t nb = g_.blocks.size();
    const size_t nn = nb + pipes_.size();
    auto node = [&](size_t b) { return blockLoop_[b] >= 0 ? nb + size_t(blockLoop_[b]) : b; };
    std::vector<std::vector<size_t>> preds(nn);
    for (size_t b = 0; b < nb; ++b)
      for (int succ : g_.blocks[b].successors) {
        const size_t from = node(b), to = node(size_t(succ));
        if (from == to && from >= nb) continue;  // inside a pipelined loop
        preds[to].push_back(from);
      }
    for (auto& p : preds) {
      std::sort(p.begin(), p.end());
      p.erase(std::unique(p.begin(), p.end()), p.end());
    }
    // The global state range [first, last] of a node.
    auto firstOf = [&](size_t n) { return n < nb ? firstState_[n] : firstState_[size_t(pipes_[n - nb]->header)]; };
    auto lastOf = [&](size_t n) {
      return n < nb ? firstState_[n] + lastState(int(n))
                    : firstState_[size_t(pipes_[n - nb]->header)] + pipes_[n - nb]->iiAchieved - 1;
    };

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
          hi = liveOut[n] ? lastOf(n) : firstState_[b] + lastRead[n] - 1;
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
      if (blockLoop_[b] >= 0) continue;
      for (size_t i = 0; i < g_.blocks[b].ops.size(); ++i) {
        const llvm::Instruction* inst = g_.blocks[b].ops[i].inst;
        const unsigned w = g_.blocks[b].ops[i].width;
        if (!w || !needsReg_.count(inst)) continue;
        const int ready = firstState_[b] + s_.blocks[b].ops[i].endState;
        values.push_back({inst, w, false, ready, liveOf(b, ready, reads_.at(inst))});
      }
      // A phi is written on the edges into its block, at the end of each
      // predecessor's last state (anywhere in a pipelined loop it leaves),
      // and is live from the block's first state.
      for (const llvm::Instruction* phi : g_.blocks[b].phis) {
        std::vector<std::pair<int, int>> live = liveOf(b, firstState_[b], reads_[phi]);
        for (const llvm::BasicBlock* pb : llvm::predecessors(phi->getParent())) {
          const size_t pn = node(size_t(g_.blockIndex.at(pb)));
          live.push_back({pn < nb ? lastOf(pn) : firstOf(pn), lastOf(pn)});
        }
        int ready = numStates_;
        for (const auto& [lo, hi] : live) ready = std::min(ready, lo);
        values.push_back({phi, widthOf(phi), true, ready, std::move(live)});
      }
    }
    std::stable_sort(values.begin(), values.end(), [](const Value& x, const Value& y) { return x.ready < y.ready; });
    const size_t words = (size_t(numStates_) + 63) / 64;
    // The bits of [from, to] in word k.
    auto mask = [](int from, int to, size_t k) {
      const int lo = std::max(from, int(k * 64)) - int(k * 64), hi = std::min(to, int(k * 64 + 63)) - int(k * 64);
      return (hi == 63 ? ~uint64_t(0) : (uint64_t(1) << (hi + 1)) - 1) & ~((uint64_t(1) << lo) - 1);
    };
    auto overlaps = [&](const std::vector<uint64_t>& used, const Value& v) {
      for (const auto& [from, to] : v.live)
        for (size_t k = size_t(from) / 64; k <= size_t(to) / 64; ++k)
          if (used[k] & mask(from, to, k)) return true;
      return false;
    };
    // (width, phi) -> registers' live states. Phis have registers of their
    // own: they are written in the FSM's process, the values in another.
    std::map<std::pair<unsigned, bool>, std::vector<std::vector<uint64_t>>> pools;
    for (const Value& v : values) {
      auto& regs = pools[{v.width, v.phi}];
      size_t r = 0;
      while (r < regs.size() && overlaps(regs[r], v)) ++r;
      if (r == regs.size()) regs.emplace_back(words, 0);
      for (const auto& [from, to] : v.live)
        for (size_t k = size_t(from) / 64; k <= size_t(to) / 64; ++k) regs[r][k] |= mask(from, to, k);
      (v.phi ? sharedPhi_ : sharedReg_)[v.inst] = {v.width, r};
    }
    // A register that holds one value only keeps that value's name.
    for (bool phi : {false, true}) {
      auto& shared = phi ? sharedPhi_ : sharedReg_;
      std::map<std::pair<unsigned, size_t>, int> holders;
      for (const auto& [inst, reg] : shared) ++holders[reg];
      for (auto it = shared.begin(); it != shared.end();)
        it = holders.at(it->second) == 1 ? shared.erase(it) : std::next(it);
      for (auto& [key, regs] : pools) {
        if (key.second != phi) continue;
        const unsigned w = key.first;
        int k = 0;  // the shared registers of a width are numbered from 0
        for (size_t r = 0; r < regs.size(); ++r)
          if (holders[{w, r}] > 1)
            (phi ? sharedPhiName_ : sharedRegName_)[{w, r}] =
                names_.unique((phi ? "rp_w" : "rq_w") + std::to_string(w) + "_" + std::to_string(k++));
      }
    }
  }

  // The register a phi's edges write: its own, or the one it shares.
  std::string phiReg(const llvm::Instruction* phi) const {
    auto it = sharedPhi_.find(phi);
    return it == sharedPhi_.end() ? valueName_.at(phi) : sharedPhiName_.at(it->second);
  }

  // The Verilog expression of a value read in (block, state).
  std::string ref(const llvm::Value* v, int block, int state) {
    if (auto piped = pipeRef(v, block, state)) return *piped;
    if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(v)) return verilogLiteral(ci->getValue());
    if (llvm::isa<llvm::UndefValue>(v)) return verilogLiteral(llvm::APInt(widthOf(v), 0));
    if (auto* arg = llvm::dyn_cast<llvm::Argument>(v)) return argReg_.at(arg);
    if (auto* phi = llvm::dyn_cast<llvm::PHINode>(v)) return valueName_.at(phi);
    auto* inst = llvm::dyn_cast<llvm::Instruction>(v);
    if (!inst) throw CompileError(locationOf(g_.function) + ": error: a constant expression rtl_gen cannot build");
    auto it = g_.opIndex.find(inst);
    const OpSchedule& os = s_.blocks[it->second.first].ops[it->second.second];
    if (it->second.first == block && os.endState == state) return valueName_.at(inst);
    return valueName_.at(inst) + "_q";
  }

  // A named signal (for bit selects); literals are folded by the caller.
  bool isLiteral(const llvm::Value* v) { return llvm::isa<llvm::Constant>(v); }

  std::string bitsOf(const llvm::Value* v, int block, int state, unsigned hi, unsigned lo) {
    if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(v)) return verilogLiteral(ci->getValue().extractBits(hi - lo + 1, lo));
    if (llvm::isa<llvm::UndefValue>(v)) return verilogLiteral(llvm::APInt(hi - lo + 1, 0));
    std::string r = ref(v, block, state);
    if (widthOf(v) == 1) return r;
    if (hi == lo) return r + "[" + std::to_string(hi) + "]";
    return r + "[" + std::to_string(hi) + ":" + std::to_string(lo) + "]";
  }

  std::string helper(const std::string& kind, unsigned w) {
    std::string name = "f_" + kind + "_" + std::to_string(w);
    helpers_.insert({kind, w});
    return name;
  }

  std::string expression(const CdfgOp& op, int block, int state) {
    llvm::Instruction* inst = op.inst;
    auto a = [&](unsigned i) { return ref(inst->getOperand(i), block, state); };
    auto sa = [&](unsigned i) { return "$signed(" + a(i) + ")"; };
    unsigned w = op.width;
    switch (op.kind) {
      case OpKind::Add: return a(0) + " + " + a(1);
      case OpKind::Sub: return a(0) + " - " + a(1);
      case OpKind::Mul: return a(0) + " * " + a(1);
      case OpKind::And: return a(0) + " & " + a(1);
      case OpKind::Or: return a(0) + " | " + a(1);
      case OpKind::Xor: return a(0) + " ^ " + a(1);
      case OpKind::Shl: return a(0) + " << " + a(1);
      case OpKind::LShr: return a(0) + " >> " + a(1);
      case OpKind::AShr: return sa(0) + " >>> " + a(1);
      case OpKind::ICmp: {
        auto* c = llvm::cast<llvm::ICmpInst>(inst);
        bool s = c->isSigned();
        std::string x = s ? sa(0) : a(0), y = s ? sa(1) : a(1);
        const char* rel = "==";
        switch (c->getPredicate()) {
          case llvm::CmpInst::ICMP_EQ: rel = "=="; break;
          case llvm::CmpInst::ICMP_NE: rel = "!="; break;
          case llvm::CmpInst::ICMP_UGT: case llvm::CmpInst::ICMP_SGT: rel = ">"; break;
          case llvm::CmpInst::ICMP_UGE: case llvm::CmpInst::ICMP_SGE: rel = ">="; break;
          case llvm::CmpInst::ICMP_ULT: case llvm::CmpInst::ICMP_SLT: rel = "<"; break;
          case llvm::CmpInst::ICMP_ULE: case llvm::CmpInst::ICMP_SLE: rel = "<="; break;
          default: break;
        }
        return x + " " + rel + " " + y;
      }
      case OpKind::Select: return a(0) + " ? " + a(1) + " : " + a(2);
      case OpKind::ZExt: {
        unsigned from = widthOf(inst->getOperand(0));
        return "{" + std::to_string(w - from) + "'d0, " + a(0) + "}";
      }
      case OpKind::SExt: {
        unsigned from = widthOf(inst->getOperand(0));
        std::string sign = bitsOf(inst->getOperand(0), block, state, from - 1, from - 1);
        if (from == 1) return "{" + std::to_string(w) + "{" + sign + "}}";
        return "{{" + std::to_string(w - from) + "{" + sign + "}}, " + a(0) + "}";
      }
      case OpKind::Trunc: return bitsOf(inst->getOperand(0), block, state, w - 1, 0);
      case OpKind::Freeze: return a(0);
      case OpKind::BitCast: return a(0);
      case OpKind::UDiv:
      case OpKind::SDiv: return a(0);  // 1-bit: the divisor can only be 1
      case OpKind::URem:
      case OpKind::SRem: return "1'b0";
      case OpKind::Min:
      case OpKind::Max: {
        std::string x = op.isSigned ? sa(0) : a(0), y = op.isSigned ? sa(1) : a(1);
        return "(" + x + (op.kind == OpKind::Min ? " < " : " > ") + y + ") ? " + a(0) + " : " + a(1);
      }
      case OpKind::Abs:
        if (w == 1) return a(0);
        return bitsOf(inst->getOperand(0), block, state, w - 1, w - 1) + " ? (" + verilogLiteral(llvm::APInt(w, 0)) +
               " - " + a(0) + ") : " + a(0);
      case OpKind::Ctlz: return helper("ctlz", w) + "(" + a(0) + ")";
      case OpKind::Cttz: return helper("cttz", w) + "(" + a(0) + ")";
      case OpKind::Ctpop: return helper("ctpop", w) + "(" + a(0) + ")";
      case OpKind::Bitreverse: return helper("bitreverse", w) + "(" + a(0) + ")";
      case OpKind::Bswap: {
        std::string s = "{";
        for (unsigned byte = 0; byte < w / 8; ++byte) {
          s += (byte ? ", " : "") + bitsOf(inst->getOperand(0), block, state, byte * 8 + 7, byte * 8);
        }
        return s + "}";
      }
      case OpKind::Fshl: return helper("fshl", w) + "(" + a(0) + ", " + a(1) + ", " + a(2) + ")";
      case OpKind::Fshr: return helper("fshr", w) + "(" + a(0) + ", " + a(1) + ", " + a(2) + ")";
      case OpKind::UAddSat: return helper("uaddsat", w) + "(" + a(0) + ", " + a(1) + ")";
      case OpKind::USubSat: return helper("usubsat", w) + "(" + a(0) + ", " + a(1) + ")";
      case OpKind::SAddSat: return helper("saddsat", w) + "(" + a(0) + ", " + a(1) + ")";
      case OpKind::SSubSat: return helper("ssubsat", w) + "(" + a(0) + ", " + a(1) + ")";
      default:
        break;
    }
    fail(inst, std::string("no Verilog form for '") + opKindName(op.kind) + "'");
  }

  void emitHelpers(std::ostream& os) {
    for (auto& [kind, w] : helpers_) {
      std::string n = "f_" + kind + "_" + std::to_string(w), r = range(w), ws = std::to_string(w);
      std::string one = verilogLiteral(llvm::APInt(w, 1)), zero = verilogLiteral(llvm::APInt(w, 0));
      if (kind == "ctlz" || kind == "cttz" || kind == "ctpop") {
        os << "  function automatic " << r << n << "(input " << r << "x);\n"
           << "    integer i;\n    reg stop;\n    begin\n      " << n << " = " << zero << ";\n      stop = 1'b0;\n";
        if (kind == "ctlz") {
          os << "      for (i = " << w - 1 << "; i >= 0; i = i - 1) begin\n"
             << "        if (x[i]) stop = 1'b1;\n        if (!stop) " << n << " = " << n << " + " << one << ";\n"
             << "      end\n";
        } else if (kind == "cttz") {
          os << "      for (i = 0; i < " << w << "; i = i + 1) begin\n"
             << "        if (x[i]) stop = 1'b1;\n        if (!stop) " << n << " = " << n << " + " << one << ";\n"
             << "      end\n";
        } else {
          os << "      for (i = 0; i < " << w << "; i = i + 1) if (x[i] && !stop) " << n << " = " << n << " + " << one
             << ";\n";
        }
        os << "    end\n  endfunction\n";
      } else if (kind == "bitreverse") {
        os << "  function automatic " << r << n << "(input " << r << "x);\n    integer i;\n    begin\n"
           << "      " << n << " = " << zero << ";\n      for (i = 0; i < " << w << "; i = i + 1) " << n << "[i] = x["
           << w - 1 << " - i];\n    end\n  endfunction\n";
      } else if (kind == "fshl" || kind == "fshr") {
        std::string r2 = range(2 * w);
        os << "  function automatic " << r << n << "(input " << r << "a, input " << r << "b, input " << r << "s);\n"
           << "    reg " << r2 << "t;\n    begin\n";
        if (kind == "fshl") {
          os << "      t = {a, b} << (s % " << ws << "'d" << w << ");\n      " << n << " = t[" << 2 * w - 1 << ":" << w << "];\n";
        } else {
          os << "      t = {a, b} >> (s % " << ws << "'d" << w << ");\n      " << n << " = t[" << w - 1 << ":0];\n";
        }
        os << "    end\n  endfunction\n";
      } else {
        // saturating add/sub, one bit wider internally
        std::string r1 = range(w + 1);
        os << "  function automatic " << r << n << "(input " << r << "a, input " << r << "b);\n    reg " << r1
           << "t;\n    begin\n";
        if (kind == "uaddsat") {
          os << "      t = {1'b0, a} + {1'b0, b};\n      " << n << " = t[" << w << "] ? {" << w << "{1'b1}} : t[" << w - 1
             << ":0];\n";
        } else if (kind == "usubsat") {
          os << "      t = {1'b0, a} - {1'b0, b};\n      " << n << " = t[" << w << "] ? " << zero << " : t[" << w - 1
             << ":0];\n";
        } else {
          std::string op = kind == "saddsat" ? " + " : " - ";
          os << "      t = {a[" << w - 1 << "], a}" << op << "{b[" << w - 1 << "], b};\n      if (t[" << w << "] != t["
             << w - 1 << "]) " << n << " = t[" << w << "] ? {1'b1, {" << w - 1 << "{1'b0}}} : {1'b0, {" << w - 1
             << "{1'b1}}};\n      else " << n << " = t[" << w - 1 << ":0];\n";
        }
        os << "    end\n  endfunction\n";
      }
    }
  }

  // ---- the module ---------------------------------------------------------
  void emitHeader(std::ostream& os, VerilogModule& out) {
    os << "// " << o_.moduleName << ": generated by rtl_gen from " << o_.sourceDescription << "\n"
       << "// Target clock " << model_.clockNs << " ns; " << numStates_ << " states; " << registerBits_
       << " register bits; " << m_.totalBits() << " on-chip memory bits.\n"
       << "// Handshake: pulse start while idle; done is high for one cycle when the result is ready.\n"
       << "// Memory ports: address and enables are driven in a cycle, read data is expected one cycle later.\n"
       << "`default_nettype none\n"
       << "module " << o_.moduleName << " (\n"
       << "  input  wire clk,\n  input  wire rst,\n  input  wire start,\n  output wire done,\n  output wire idle";
    for (const ScalarPort& p : scalars_) os << ",\n  input  wire " << range(p.width) << p.name;
    if (returnWidth_) os << ",\n  output wire " << range(returnWidth_) << "return_value";
    for (const MemoryBank& bank : m_.banks) {
      if (bank.kind != MemoryKind::Port) continue;
      os << ",\n  output reg  " << range(bank.addrWidth) << bank.name << "_addr,\n  output reg  " << bank.name << "_ce";
      if (bank.written && bank.dualPort) os << ",\n  output reg  " << range(bank.addrWidth) << bank.name << "_waddr";
      if (bank.written) os << ",\n  output reg  " << bank.name << "_we,\n  output reg  " << range(bank.width) << bank.name << "_wdata";
      if (bank.written && bank.byteLanes) os << ",\n  output reg  " << range(unsigned(bank.storeBytes)) << bank.name << "_be";
      // A kernel may read only some bits of a port's words (a 20-bit field of a 32-bit word).
      if (bank.read)
        os << ",\n  /* verilator lint_off UNUSEDSIGNAL */\n  input  wire " << range(bank.width) << bank.name
           << "_rdata\n  /* verilator lint_on UNUSEDSIGNAL */";
      out.interface.memoryPorts.push_back(bank);
    }
    // The state register for the co-simulation profile (never synthesized).
    os << "\n`ifdef NAVION_PROFILE\n  , output wire [" << stateWidth_ - 1
       << ":0] profile_state\n`endif";
    os << "\n);\n";
    out.interface.states = numStates_;
    out.interface.scalars = scalars_;
    out.interface.returnWidth = returnWidth_;
  }

  void emitBody(std::ostream& os, VerilogModule& out) {
    (void)out;
    llvm::Type* rt = g_.function->getReturnType();
    if (rt->isIntegerTy()) returnWidth_ = rt->getIntegerBitWidth();
    else if (rt->isDoubleTy() || rt->isFloatTy()) returnWidth_ = unsigned(rt->getPrimitiveSizeInBits());
    else if (!rt->isVoidTy()) {
      throw CompileError(locationOf(g_.function) + ": error: the top function returns a type rtl_gen cannot pass "
                         "(floating point or aggregate); return through a pointer parameter");
    }
    std::ostringstream decl, logic;
    // State register.
    decl << "  // ---- control\n";
    for (int i = 0; i < numStates_; ++i) {
      decl << "  localparam [" << stateWidth_ - 1 << ":0] " << stateNames_[i] << " = " << stateWidth_ << "'d" << i << ";\n";
    }
    decl << "  reg [" << stateWidth_ - 1 << ":0] state;\n";
    registerBits_ += stateWidth_;
    logic << "  assign done = (state == S_DONE);\n  assign idle = (state == S_IDLE);\n";
    logic << "`ifdef NAVION_PROFILE\n  assign profile_state = state;\n`endif\n";
    if (returnWidth_) {
      decl << "  reg " << range(returnWidth_) << "return_value_q;\n";
      logic << "  assign return_value = return_value_q;\n";
      registerBits_ += returnWidth_;
    }
    for (const ScalarPort& p : scalars_) {
      // Unused upper bits of a scalar parameter are trimmed by synthesis.
      decl << "  /* verilator lint_off UNUSEDSIGNAL */\n  reg " << range(p.width) << p.name
           << "_q;\n  /* verilator lint_on UNUSEDSIGNAL */\n";
      registerBits_ += p.width;
    }

    // Internal memories.
    std::ostringstream mems;
    for (const MemoryBank& bank : m_.banks) {
      if (bank.kind == MemoryKind::Port) continue;
      std::string n = bank.name;
      decl << "  // " << (bank.kind == MemoryKind::Rom ? "ROM" : "RAM") << " '" << bank.sourceName << "': " << bank.depth
           << " x " << bank.width << " bits\n";
      decl << "  reg " << range(bank.width) << n << "_mem [0:" << bank.depth - 1 << "];\n";
      if (bank.depth > 1) decl << "  reg " << range(bank.addrWidth) << n << "_addr;\n";
      const bool dual = isDualPort(bank.id);
      if (dual && bank.depth > 1) decl << "  reg " << range(bank.addrWidth) << n << "_waddr;\n";
      decl << "  reg " << n << "_ce;\n";
      if (bank.written) decl << "  reg " << n << "_we;\n  reg " << range(bank.width) << n << "_wdata;\n";
      if (bank.written && bank.byteLanes) decl << "  reg " << range(unsigned(bank.storeBytes)) << n << "_be;\n";
      if (bank.read) {
        // Byte-lane banks may never read some lanes back, other banks some bits.
        decl << "  /* verilator lint_off UNUSEDSIGNAL */\n";
        decl << "  reg " << range(bank.width) << n << "_rdata;\n";
        decl << "  /* verilator lint_on UNUSEDSIGNAL */\n";
        registerBits_ += bank.width;
      }
      std::string at = bank.depth > 1 ? n + "_addr" : "0";
      if (bank.written && bank.byteLanes) {
        // Byte-enabled writes, one lane per generate iteration.
        mems << "  generate\n    genvar " << n << "_lane;\n    for (" << n << "_lane = 0; " << n << "_lane < "
             << bank.storeBytes << "; " << n << "_lane = " << n << "_lane + 1) begin : g_" << n << "_lanes\n"
             << "      always @(posedge clk) begin\n        if (" << n << "_ce && " << n << "_we && " << n << "_be[" << n
             << "_lane]) " << n << "_mem[" << at << "][" << n << "_lane * 8 +: 8] <= " << n << "_wdata[" << n
             << "_lane * 8 +: 8];\n      end\n    end\n  endgenerate\n";
        if (bank.read) {
          mems << "  always @(posedge clk) begin\n    if (" << n << "_ce && !" << n << "_we) " << n << "_rdata <= " << n
               << "_mem[" << at << "];\n  end\n";
        }
      } else if (dual) {
        // One read port and one write port (a loop pipelined across iterations).
        std::string wat = bank.depth > 1 ? n + "_waddr" : "0";
        mems << "  always @(posedge clk) begin\n    if (" << n << "_we) " << n << "_mem[" << wat << "] <= " << n
             << "_wdata;\n    if (" << n << "_ce) " << n << "_rdata <= " << n << "_mem[" << at << "];\n  end\n";
      } else {
      mems << "  always @(posedge clk) begin\n    if (" << n << "_ce) begin\n";
      if (bank.written && bank.read) {
        mems << "      if (" << n << "_we) " << n << "_mem[" << at << "] <= " << n << "_wdata;\n      else " << n
             << "_rdata <= " << n << "_mem[" << at << "];\n";
      } else if (bank.written) {
        mems << "      if (" << n << "_we) " << n << "_mem[" << at << "] <= " << n << "_wdata;\n";
      } else {
        mems << "      " << n << "_rdata <= " << n << "_mem[" << at << "];\n";
      }
      mems << "    end\n  end\n";
      }
      if (!bank.init.empty()) {
        mems << "  initial begin\n";
        for (size_t j = 0; j < bank.init.size(); ++j)
          mems << "    " << n << "_mem[" << j << "] = " << verilogLiteral(bank.init[j]) << ";\n";
        mems << "  end\n";
      }
    }

    // Datapath: one wire per operation result, registers where needed.
    std::ostringstream wires, regs, units, aliases;
    for (const auto* shared : {&sharedRegName_, &sharedPhiName_})
      for (const auto& [key, name] : *shared) {
        regs << "  reg " << range(key.first) << name << ";\n";
        registerBits_ += key.first;
      }
    std::map<int, std::vector<std::string>> regWrites;  // global state index -> statements
    struct MemAccess { int state; std::string addr, wdata, be; bool write; std::string cond; };
    std::map<unsigned, std::vector<MemAccess>> bankAccesses;
    for (size_t b = 0; b < g_.blocks.size(); ++b) {
      const CdfgBlock& block = g_.blocks[b];
      const bool piped = blockLoop_[b] >= 0;
      const LoopPipeline* pl = piped ? pipes_[size_t(blockLoop_[b])] : nullptr;
      if (piped && int(b) != pl->header) {
        emitPipelineMerge(wires, int(b));
      } else {
      for (llvm::Instruction* phi : block.phis) {
        if (sharedPhi_.count(phi)) {
          aliases << "  wire " << range(widthOf(phi)) << valueName_.at(phi) << " = " << phiReg(phi) << ";\n";
          continue;
        }
        regs << "  reg " << range(widthOf(phi)) << valueName_.at(phi) << ";\n";
        registerBits_ += widthOf(phi);
      }
      }
      for (size_t i = 0; i < block.ops.size(); ++i) {
        const CdfgOp& op = block.ops[i];
        const OpSchedule& os2 = s_.blocks[b].ops[i];
        int st = os2.state, gs = firstState_[b] + os2.endState;
        const int accessState = piped ? firstState_[b] + st % pl->iiAchieved : firstState_[b] + st;
        llvm::Instruction* inst = op.inst;
        if (op.kind == OpKind::Br || op.kind == OpKind::Switch || op.kind == OpKind::Ret || op.kind == OpKind::Unreachable)
          continue;
        if (op.kind == OpKind::Load || op.kind == OpKind::Store) {
          const MemoryBank& bank = m_.banks[unsigned(op.bank)];
          auto* call = llvm::cast<llvm::CallInst>(inst);
          MemAccess acc{accessState, "", "", "", op.kind == OpKind::Store, ""};
          if (piped) acc.cond = pipelineAccessCond(op, int(b), st);
          unsigned lane = memoryLaneOf(call);
          if (bank.kind == MemoryKind::Port || bank.depth > 1) {
            llvm::Value* idx = memoryIndexOf(call);
            acc.addr = bank.addrWidth >= 32 ? ref(idx, int(b), st) : bitsOf(idx, int(b), st, bank.addrWidth - 1, 0);
          }
          if (acc.write) {
            acc.wdata = ref(memoryStoredValue(call), int(b), st);
            if (bank.byteLanes) {
              // Place the value at its byte lane; enable the bytes it covers.
              unsigned lo = lane * 8, w = op.width, total = bank.width;
              unsigned bytes = (w + 7) / 8;
              std::string v = acc.wdata;
              std::string hi = total > lo + w ? std::to_string(total - lo - w) + "'d0, " : "";
              acc.wdata = "{" + hi + v + (lo ? ", " + std::to_string(lo) + "'d0" : "") + "}";
              llvm::APInt be(unsigned(bank.storeBytes), 0);
              for (unsigned k = lane; k < lane + bytes && k < bank.storeBytes; ++k) be.setBit(k);
              acc.be = verilogLiteral(be);
            }
          }
          bankAccesses[bank.id].push_back(acc);
          if (op.kind == OpKind::Load) {
            std::string src = bank.name + "_rdata";
            if (bank.byteLanes && (lane != 0 || op.width != bank.width)) {
              unsigned lo = lane * 8, hi = lo + op.width - 1;
              src += hi == lo ? "[" + std::to_string(lo) + "]" : "[" + std::to_string(hi) + ":" + std::to_string(lo) + "]";
            }
            wires << "  wire " << range(op.width) << valueName_.at(inst) << " = " << src << ";\n";
          }
        } else if (sharedUnit(int(b), int(i))) {
          emitSharedUse(int(b), int(i), wires, units);
          if (isFp64Kind(op.kind)) ++fp64Operations_;
        } else if (op.kind == OpKind::Mul && op.width >= model_.mulPipelineWidth) {
          unsigned stages = unsigned(os2.endState - os2.state);
          wires << "  wire " << range(op.width) << valueName_.at(inst) << ";\n";
          units << "  navion_mul #(.W(" << op.width << "), .STAGES(" << stages << ")) u_" << valueName_.at(inst)
                << " (.clk(clk), .a(" << ref(inst->getOperand(0), int(b), st) << "), .b("
                << ref(inst->getOperand(1), int(b), st) << "), .p(" << valueName_.at(inst) << "));\n";
          libs_.insert("navion_mul");
          registerBits_ += uint64_t(stages) * op.width;
          ++multipliers_;
        } else if ((op.kind == OpKind::UDiv || op.kind == OpKind::SDiv || op.kind == OpKind::URem || op.kind == OpKind::SRem) &&
                   op.width > 1) {
          std::string v = valueName_.at(inst);
          bool quotient = op.kind == OpKind::UDiv || op.kind == OpKind::SDiv;
          wires << "  wire " << range(op.width) << v << ";\n  wire " << range(op.width) << v << (quotient ? "_rem" : "_quo")
                << ";\n";
          units << "  navion_div #(.W(" << op.width << "), .SIGNED(" << (op.isSigned ? 1 : 0) << ")) u_" << v
                << " (.clk(clk), .start(" << inState(int(b), st) << "), .a(" << ref(inst->getOperand(0), int(b), st)
                << "), .b(" << ref(inst->getOperand(1), int(b), st) << "), .q(" << v << (quotient ? "" : "_quo")
                << "), .r(" << v << (quotient ? "_rem" : "") << "));\n";
          libs_.insert("navion_div");
          registerBits_ += 3ull * op.width + 8;
          ++dividers_;
        } else if (isFp64Kind(op.kind)) {
          emitFp64Unit(op, int(b), st, os2, wires, units);
        } else {
          wires << "  wire " << range(op.width) << valueName_.at(inst) << " = " << expression(op, int(b), st) << ";";
          if (inst->getDebugLoc()) {
            std::string loc = locationOf(inst);
            wires << "  // " << loc.substr(loc.find_last_of('/') + 1);
          }
          wires << "\n";
        }
        if (op.width && needsReg_.count(inst) && !piped) {
          auto sh = sharedReg_.find(inst);
          if (sh != sharedReg_.end()) {
            const std::string& r = sharedRegName_.at(sh->second);
            aliases << "  wire " << range(op.width) << valueName_.at(inst) << "_q = " << r << ";\n";
            regWrites[gs].push_back(r + " <= " + valueName_.at(inst) + ";");
          } else {
            regs << "  reg " << range(op.width) << valueName_.at(inst) << "_q;\n";
            regWrites[gs].push_back(valueName_.at(inst) + "_q <= " + valueName_.at(inst) + ";");
            registerBits_ += op.width;
          }
        }
      }
    }

    // Memory access multiplexers.
    std::ostringstream muxes;
    for (const MemoryBank& bank : m_.banks) {
      auto it = bankAccesses.find(bank.id);
      std::string n = bank.name;
      bool hasAddr = bank.kind == MemoryKind::Port || bank.depth > 1;
      muxes << "  always @(*) begin\n";
      if (hasAddr) muxes << "    " << n << "_addr = " << verilogLiteral(llvm::APInt(bank.addrWidth, 0)) << ";\n";
      muxes << "    " << n << "_ce = 1'b0;\n";
      if (bank.written) {
        muxes << "    " << n << "_we = 1'b0;\n    " << n << "_wdata = " << verilogLiteral(llvm::APInt(bank.width, 0)) << ";\n";
        if (bank.byteLanes) muxes << "    " << n << "_be = " << verilogLiteral(llvm::APInt(unsigned(bank.storeBytes), 0)) << ";\n";
      }
      const bool dual = isDualPort(bank.id) || (bank.dualPort && bank.written);
      if (dual && hasAddr) muxes << "    " << n << "_waddr = " << verilogLiteral(llvm::APInt(bank.addrWidth, 0)) << ";\n";
      muxes << "    case (state)\n";
      if (it != bankAccesses.end()) {
        // Accesses grouped by state; in a pipelined loop several (of blocks
        // that exclude each other, or of both ports) share a state.
        std::vector<int> order;
        std::map<int, std::vector<const MemAccess*>> byState;
        for (const MemAccess& a : it->second) {
          if (!byState.count(a.state)) order.push_back(a.state);
          byState[a.state].push_back(&a);
        }
        for (int st : order) {
          muxes << "      " << stateNames_[st] << ": begin";
          for (int port = 0; port < (dual ? 2 : 1); ++port) {
            bool first = true;
            for (const MemAccess* ap : byState[st]) {
              const MemAccess& a = *ap;
              if (dual && int(a.write) != port) continue;
              if (!a.cond.empty()) muxes << (first ? " if (" : " else if (") << a.cond << ") begin";
              if (dual && a.write) {
                if (hasAddr) muxes << " " << n << "_waddr = " << a.addr << ";";
              } else {
                if (hasAddr) muxes << " " << n << "_addr = " << a.addr << ";";
                muxes << " " << n << "_ce = 1'b1;";
              }
              if (a.write) muxes << " " << n << "_we = 1'b1; " << n << "_wdata = " << a.wdata << ";";
              if (a.write && bank.byteLanes) muxes << " " << n << "_be = " << a.be << ";";
              if (!a.cond.empty()) muxes << " end";
              first = false;
            }
          }
          muxes << " end\n";
        }
      }
      muxes << "      default: ;\n    endcase\n  end\n";
    }

    // FSM with phi copies on the edges.
    std::ostringstream fsm;
    fsm << "  always @(posedge clk) begin\n    if (rst) begin\n      state <= S_IDLE;\n    end else begin\n"
        << "      case (state)\n        S_IDLE: if (start) begin\n";
    for (const ScalarPort& p : scalars_) fsm << "          " << p.name << "_q <= " << p.name << ";\n";
    fsm << "          state <= " << stateOf(0, 0) << ";\n        end\n";
    for (size_t b = 0; b < g_.blocks.size(); ++b) {
      if (blockLoop_[b] >= 0) {
        if (int(b) == pipes_[size_t(blockLoop_[b])]->header) emitPipelineStates(fsm, blockLoop_[b]);
        continue;
      }
      int last = lastState(int(b));
      for (int k = 0; k < last; ++k) fsm << "        " << stateOf(int(b), k) << ": state <= " << stateOf(int(b), k + 1) << ";\n";
      fsm << "        " << stateOf(int(b), last) << ": begin\n";
      emitTerminator(fsm, int(b), "          ");
      fsm << "        end\n";
    }
    fsm << "        S_DONE: state <= S_IDLE;\n        default: state <= S_IDLE;\n      endcase\n    end\n  end\n";

    std::ostringstream rw;
    if (!regWrites.empty()) {
      rw << "  always @(posedge clk) begin\n    case (state)\n";
      for (auto& [gs, stmts] : regWrites) {
        rw << "      " << stateNames_[gs] << ": begin";
        for (const std::string& s : stmts) rw << " " << s;
        rw << " end\n";
      }
      rw << "      default: ;\n    endcase\n  end\n";
    }

    std::ostringstream pipeDecl, pipeLogic;
    emitPipelineControl(pipeDecl, pipeLogic);
    os << decl.str();
    std::ostringstream fns;
    emitHelpers(fns);
    if (!fns.str().empty()) {
      os << "  /* verilator lint_off UNUSEDSIGNAL */\n" << fns.str() << "  /* verilator lint_on UNUSEDSIGNAL */\n";
    }
    os << "  // ---- datapath (wires whose upper bits are unused are trimmed by synthesis)\n"
       << "  /* verilator lint_off UNUSEDSIGNAL */\n"
       << regs.str() << aliases.str() << pipeDecl.str() << wires.str() << pipeLogic.str() << "  /* verilator lint_on UNUSEDSIGNAL */\n";
    os << units.str() << mems.str() << muxes.str() << logic.str() << rw.str() << fsm.str();
  }

  // A binary64 operator with a unit of its own.
  void emitFp64Unit(const CdfgOp& op, int b, int st, const OpSchedule& os2, std::ostream& wires, std::ostream& units) {
    llvm::Instruction* inst = op.inst;
    std::string v = valueName_.at(inst);
    DelayModel::Fp64Unit cfg = model_.fp64Unit(op.kind);
    if (unsigned(os2.endState - os2.state) != cfg.latency) fail(inst, "internal: binary64 unit scheduled with the wrong latency");
    std::string mod = fp64Module(op.kind);
    libs_.insert("fp64/" + mod);
    for (const std::string& n : fp64Needs(op.kind)) libs_.insert("fp64/" + n);
    auto arg = [&](unsigned i) { return ref(inst->getOperand(i), b, st); };
    wires << "  wire " << range(op.width) << v << ";\n";
    std::string params, ports = ".clk(clk)";
    switch (op.kind) {
      case OpKind::FAdd:
      case OpKind::FSub:
        params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
        ports += ", .a(" + arg(0) + "), .b(" + arg(1) + "), .sub(" + (op.kind == OpKind::FSub ? "1'b1" : "1'b0") + ")";
        break;
      case OpKind::FMul:
        params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
        ports += ", .a(" + arg(0) + "), .b(" + arg(1) + ")";
        break;
      case OpKind::FDiv:
      case OpKind::FSqrt:
        params = " #(.BITS(" + std::to_string(cfg.param) + "))";
        // In a pipelined loop the iteration at offset st starts it (its own
        // unit, II >= its latency: modulo_scheduler.cpp).
        ports += ", .start(" + (blockLoop_[size_t(b)] >= 0 ? enable(blockLoop_[size_t(b)], st) : inState(b, st)) +
                 "), .a(" + arg(0) + ")";
        if (op.kind == OpKind::FDiv) ports += ", .b(" + arg(1) + ")";
        wires << "  wire " << v << "_valid;\n";
        break;
      case OpKind::FCmp: {
        unsigned pred = unsigned(llvm::cast<llvm::ConstantInt>(inst->getOperand(2))->getZExtValue());
        ports += ", .a(" + arg(0) + "), .b(" + arg(1) + "), .pred(4'd" + std::to_string(pred) + ")";
        wires << "  wire " << v << "_eq, " << v << "_lt, " << v << "_gt, " << v << "_un;\n";
        break;
      }
      case OpKind::FFromInt:
        params = " #(.W(" + std::to_string(widthOf(inst->getOperand(0))) + "), .SIGNED(" + (op.isSigned ? "1" : "0") + "))";
        ports += ", .x(" + arg(0) + ")";
        break;
      case OpKind::FToInt:
        params = " #(.W(" + std::to_string(op.width) + "), .SIGNED(" + (op.isSigned ? "1" : "0") + "))";
        ports += ", .a(" + arg(0) + ")";
        break;
      default:
        ports += ", .a(" + arg(0) + ")";
        break;
    }
    // A divider / square root of a loop pipelined below its latency (--fp64-
    // copies): C copies, started in turn; the result of the iteration that
    // started `latency` cycles ago comes from the copy it started.
    const bool iterative = op.kind == OpKind::FDiv || op.kind == OpKind::FSqrt;
    const int loop = blockLoop_[size_t(b)];
    const int ii = loop >= 0 ? pipes_[size_t(loop)]->iiAchieved : 0;
    const int copies = iterative && ii > 0 ? int((cfg.latency + unsigned(ii) - 1) / unsigned(ii)) : 1;
    if (copies > 1) {
      const std::string start = enable(loop, st);
      unsigned sb = 1;
      while ((1 << sb) < copies) ++sb;
      const std::string sel = v + "_sel", ds = v + "_csel";
      wires << "  reg " << range(sb) << sel << ";\n";
      registerBits_ += sb + uint64_t(cfg.latency) * sb;
      units << "  always @(posedge clk) if (rst) " << sel << " <= " << sb << "'d0; else if (" << start << ") " << sel
            << " <= (" << sel << " == " << sb << "'d" << copies - 1 << ") ? " << sb << "'d0 : " << sel << " + " << sb
            << "'d1;\n";
      // The copy of each cycle's start, `latency` cycles later.
      units << "  always @(posedge clk) begin";
      for (unsigned d = 1; d <= cfg.latency; ++d) {
        wires << "  reg " << range(sb) << ds << d << ";\n";
        units << " " << ds << d << " <= " << (d == 1 ? sel : ds + std::to_string(d - 1)) << ";";
      }
      units << " end\n";
      std::string mux = v + "_c" + std::to_string(copies - 1), vmux = v + "_c" + std::to_string(copies - 1) + "_valid";
      for (int k = 0; k < copies; ++k) {
        const std::string c = v + "_c" + std::to_string(k);
        wires << "  wire " << range(op.width) << c << ";\n  wire " << c << "_valid;\n";
        std::string pk = ports;
        const std::string from = ".start(" + start + ")";
        pk.replace(pk.find(from), from.size(),
                   ".start(" + start + " && " + sel + " == " + std::to_string(sb) + "'d" + std::to_string(k) + ")");
        pk += ", .r(" + c + "), .valid(" + c + "_valid)";
        units << "  " << mod << params << " u_" << c << " (" << pk << ");\n";
        if (k + 1 < copies) {
          const std::string at = ds + std::to_string(cfg.latency) + " == " + std::to_string(sb) + "'d" + std::to_string(k);
          mux = "(" + at + ") ? " + c + " : " + mux;
          vmux = "(" + at + ") ? " + c + "_valid : " + vmux;
        }
      }
      units << "  assign " << v << " = " << mux << ";\n  assign " << v << "_valid = " << vmux << ";";
      if (inst->getDebugLoc()) {
        std::string loc = locationOf(inst);
        units << "  // " << loc.substr(loc.find_last_of('/') + 1) << ", " << copies << " copies";
      }
      units << "\n";
      registerBits_ += uint64_t(copies) * cfg.latency * op.width;
      fp64Units_ += copies;
      ++fp64Operations_;
      return;
    }
    ports += ", .r(" + v + ")";
    if (iterative) ports += ", .valid(" + v + "_valid)";
    if (op.kind == OpKind::FCmp) ports += ", .eq(" + v + "_eq), .lt(" + v + "_lt), .gt(" + v + "_gt), .un(" + v + "_un)";
    units << "  " << mod << params << " u_" << v << " (" << ports << ");";
    if (inst->getDebugLoc()) {
      std::string loc = locationOf(inst);
      units << "  // " << loc.substr(loc.find_last_of('/') + 1);
    }
    units << "\n";
    registerBits_ += uint64_t(cfg.latency) * op.width;
    ++fp64Units_;
    ++fp64Operations_;
  }

  void emitEdge(std::ostream& os, int from, int to, const std::string& indent) {
    const CdfgBlock& target = g_.blocks[to];
    int last = lastState(from);
    for (llvm::Instruction* phi : target.phis) {
      auto* p = llvm::cast<llvm::PHINode>(phi);
      llvm::Value* in = p->getIncomingValueForBlock(g_.blocks[from].bb);
      os << indent << phiReg(phi) << " <= " << ref(in, from, last) << ";\n";
    }
    if (blockLoop_[size_t(to)] >= 0 && blockLoop_[size_t(from)] != blockLoop_[size_t(to)])
      os << indent << pipeNames_[size_t(blockLoop_[size_t(to)])].run << " <= 1'b1;\n";
    os << indent << "state <= " << stateOf(to, 0) << ";\n";
  }
#include "pipeline_emitter.inc"
#include "shared_unit_emitter.inc"

  void emitTerminator(std::ostream& os, int b, const std::string& indent) {
    const CdfgOp& term = g_.blocks[b].ops.back();
    int last = lastState(b);
    llvm::Instruction* inst = term.inst;
    if (auto* br = llvm::dyn_cast<llvm::BranchInst>(inst)) {
      if (br->isUnconditional()) {
        emitEdge(os, b, g_.blockIndex.at(br->getSuccessor(0)), indent);
      } else {
        os << indent << "if (" << ref(br->getCondition(), b, last) << ") begin\n";
        emitEdge(os, b, g_.blockIndex.at(br->getSuccessor(0)), indent + "  ");
        os << indent << "end else begin\n";
        emitEdge(os, b, g_.blockIndex.at(br->getSuccessor(1)), indent + "  ");
        os << indent << "end\n";
      }
    } else if (auto* sw = llvm::dyn_cast<llvm::SwitchInst>(inst)) {
      os << indent << "case (" << ref(sw->getCondition(), b, last) << ")\n";
      std::map<llvm::BasicBlock*, std::vector<std::string>> bySucc;
      std::vector<llvm::BasicBlock*> order;
      for (auto& c : sw->cases()) {
        llvm::BasicBlock* s = c.getCaseSuccessor();
        if (!bySucc.count(s)) order.push_back(s);
        bySucc[s].push_back(verilogLiteral(c.getCaseValue()->getValue()));
      }
      for (llvm::BasicBlock* s : order) {
        os << indent << "  ";
        for (size_t i = 0; i < bySucc[s].size(); ++i) os << (i ? ", " : "") << bySucc[s][i];
        os << ": begin\n";
        emitEdge(os, b, g_.blockIndex.at(s), indent + "    ");
        os << indent << "  end\n";
      }
      os << indent << "  default: begin\n";
      emitEdge(os, b, g_.blockIndex.at(sw->getDefaultDest()), indent + "    ");
      os << indent << "  end\n" << indent << "endcase\n";
    } else if (auto* ret = llvm::dyn_cast<llvm::ReturnInst>(inst)) {
      if (ret->getReturnValue() && returnWidth_) {
        os << indent << "return_value_q <= " << ref(ret->getReturnValue(), b, last) << ";\n";
      }
      os << indent << "state <= S_DONE;\n";
    } else {
      os << indent << "state <= S_DONE;\n";
    }
  }

  const Cdfg& g_;
  const Schedule& s_;
  std::vector<const LoopPipeline*> pipes_;  // pipelined loops
  std::vector<int> blockLoop_;              // block -> index in pipes_, or -1
  struct PipeNames {
    std::string prefix, run, valid, exit, done;
    std::map<const void*, std::pair<std::string, int>> chains;  // value -> (name, longest delay)
    std::map<const void*, int> chainReady;                       // value -> cycle its chain starts from
    std::map<int, std::string> preds;                            // block -> predicate wire
  };
  std::vector<PipeNames> pipeNames_;
  const MemoryMap& m_;
  const DelayModel& model_;
  const EmitOptions& o_;
  NameTable names_;
  std::vector<std::string> stateNames_;
  std::vector<int> firstState_;
  int doneState_ = 0, numStates_ = 0, stateWidth_ = 1;
  std::map<const llvm::Value*, std::string> valueName_, argPort_, argReg_;
  std::vector<ScalarPort> scalars_;
  std::set<const llvm::Instruction*> needsReg_;
  // value or phi -> the (block, state) its register is read in; state -1: the pipelined loop of block
  std::map<const llvm::Instruction*, std::vector<std::pair<int, int>>> reads_;
  std::map<const llvm::Instruction*, std::pair<unsigned, size_t>> sharedReg_;  // value -> (width, register)
  std::map<std::pair<unsigned, size_t>, std::string> sharedRegName_;
  std::map<const llvm::Instruction*, std::pair<unsigned, size_t>> sharedPhi_;  // phi -> (width, register)
  std::map<std::pair<unsigned, size_t>, std::string> sharedPhiName_;
  std::set<std::pair<std::string, unsigned>> helpers_;
  std::set<std::string> libs_;
  unsigned returnWidth_ = 0;
  uint64_t registerBits_ = 0;
  int multipliers_ = 0, dividers_ = 0, fp64Units_ = 0, fp64Operations_ = 0;
  UnitBinding binding_;                      // library units shared by several operations
  std::map<int, std::string> sharedNames_;   // unit index -> signal base name
};

}  // namespace

VerilogModule emitVerilog(const Cdfg& cdfg, const Schedule& schedule, const MemoryMap& memories,
                          const DelayModel& model, const EmitOptions& options) {
  return Emitter(cdfg, schedule, memories, model, options).run();
}

}  // namespace rtlgen
