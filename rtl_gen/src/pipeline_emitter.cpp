#include "pipeline_emitter.h"

#include <algorithm>
#include <set>
#include <sstream>

#include <llvm/IR/CFG.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Instructions.h>

#include "diagnostics.h"

namespace rtlgen {

namespace {
std::string conj(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return "(" + a + " & " + b + ")";
}
}  // namespace

void PipelineEmitter::namePipelines() {
  for (size_t k = 0; k < c_.fsm.pipes.size(); ++k) {
    const LoopPipeline& L = *c_.fsm.pipes[k];
    std::string base = c_.names.unique("pl" + std::to_string(k) +
                                       (L.name.empty() ? "" : "_" + verilogIdentifier(L.name)));
    PipeNames pn;
    pn.run = c_.names.unique(base + "_run");
    pn.valid = c_.names.unique(base + "_valid");
    pn.exit = c_.names.unique(base + "_exit");
    pn.done = c_.names.unique(base + "_done");
    pn.prefix = base;
    for (int t = 0; t < L.depth; ++t) c_.names.reserve(base + "_en" + std::to_string(t));
    for (size_t e = 0; e < L.exits.size(); ++e) {
      exitTaken_[k].push_back(c_.names.unique(base + "_x" + std::to_string(e)));
      c_.names.reserve(exitTaken_[k].back() + "_q");
      c_.names.reserve(exitTaken_[k].back() + "_take");
    }
    for (int b : L.blocks)
      if (b != L.header)
        pn.preds[b] = c_.names.unique(
            base + "_pred_" + verilogIdentifier(c_.g.blocks[size_t(b)].bb->getName().str(), "bb"));
    pipeNames_.push_back(pn);
  }
}

std::string PipelineEmitter::enable(int loop, int t) const {
  return pipeNames_[size_t(loop)].prefix + "_en" + std::to_string(t);
}

// The signal holding `key` (ready at offset `ready`) at offset `use`.
std::string PipelineEmitter::delayed(int loop, const void* key, const std::string& name, int ready,
                                     int use) {
  if (use < ready)
    throw CompileError(locationOf(c_.g.function) +
                       ": error: internal: a pipelined value is read before it is ready");
  if (use == ready) return name;
  auto& chain = pipeNames_[size_t(loop)].chains[key];
  chain.first = name;
  chain.second = std::max(chain.second, use - ready);
  pipeNames_[size_t(loop)].chainReady[key] = ready;
  const int ii = c_.fsm.pipes[size_t(loop)]->iiAchieved;
  if (ii == 1) return name + "_s" + std::to_string(use - ready);
  // II > 1: one register per stage (see the chains in emitPipelineLogic).
  return name + "_t" + std::to_string((use - ready + ii - 1) / ii);
}

std::string PipelineEmitter::timed(const llvm::Value* v, int use) {
  int loop = valueLoop(v);
  const LoopPipeline& L = *c_.fsm.pipes[size_t(loop)];
  int ready = 0;
  if (auto* phi = llvm::dyn_cast<llvm::PHINode>(v)) {
    ready = L.phiReady.at(phi).cycle;
  } else {
    auto it = c_.g.opIndex.at(llvm::cast<llvm::Instruction>(v));
    ready = c_.s.blocks[size_t(it.first)].ops[size_t(it.second)].endState;
  }
  return delayed(loop, v, c_.valueName.at(v), ready, use);
}

std::string PipelineEmitter::predAt(int loop, int block, int use) {
  const LoopPipeline& L = *c_.fsm.pipes[size_t(loop)];
  if (auto same = L.samePredicate.find(block); same != L.samePredicate.end())
    block = same->second;  // runs exactly when that block runs
  if (block == L.header) return "";
  return delayed(loop, c_.g.blocks[size_t(block)].bb, pipeNames_[size_t(loop)].preds.at(block),
                 L.predReady.at(block).cycle, use);
}

std::optional<std::string> PipelineEmitter::pipeRef(const llvm::Value* v, int block, int state) {
  if (c_.fsm.pipes.empty() || llvm::isa<llvm::Constant>(v)) return std::nullopt;
  int lv = valueLoop(v);
  if (lv < 0) return std::nullopt;
  int lb =
      block >= 0 && size_t(block) < c_.fsm.blockLoop.size() ? c_.fsm.blockLoop[size_t(block)] : -1;
  if (lv != lb) return c_.valueName.at(v) + "_q";  // captured for use after the loop
  return timed(v, state);
}

// Condition, at offset t, that block `from` runs in this iteration and goes to `to`.
std::string PipelineEmitter::edgeAt(int loop, int from, int to, int t) {
  std::string p = predAt(loop, from, t);
  llvm::Instruction* term = c_.g.blocks[size_t(from)].ops.back().inst;
  const llvm::BasicBlock* target = c_.g.blocks[size_t(to)].bb;
  if (auto* br = llvm::dyn_cast<llvm::BranchInst>(term)) {
    if (br->isUnconditional() || br->getSuccessor(0) == br->getSuccessor(1))
      return p.empty() ? "1'b1" : p;
    std::string c = c_.ref(br->getCondition(), from, t);
    return conj(p, br->getSuccessor(0) == target ? c : "!" + c);
  }
  auto* sw = llvm::cast<llvm::SwitchInst>(term);
  std::string c = c_.ref(sw->getCondition(), from, t);
  std::string any, mine;
  for (auto& cs : sw->cases()) {
    std::string eq = "(" + c + " == " + verilogLiteral(cs.getCaseValue()->getValue()) + ")";
    any += (any.empty() ? "" : " | ") + eq;
    if (cs.getCaseSuccessor() == target) mine += (mine.empty() ? "" : " | ") + eq;
  }
  if (sw->getDefaultDest() == target)
    mine += (mine.empty() ? "" : " | ") + std::string("!(") + any + ")";
  return conj(p, "(" + mine + ")");
}

// Predicate wire and phi multiplexers of a non-header block of a pipelined loop.
void PipelineEmitter::emitPipelineMerge(std::ostream& wires, int b) {
  int loop = c_.fsm.blockLoop[size_t(b)];
  const LoopPipeline& L = *c_.fsm.pipes[size_t(loop)];
  const CdfgBlock& block = c_.g.blocks[size_t(b)];
  std::set<int> from;
  for (const llvm::BasicBlock* p : llvm::predecessors(block.bb)) from.insert(c_.g.blockIndex.at(p));
  int t = L.predReady.at(b).cycle;
  if (!L.samePredicate.count(b)) {  // otherwise predAt names the dominator's
    std::string e;
    for (int a : from) e += (e.empty() ? "" : " | ") + edgeAt(loop, a, b, t);
    wires << "  wire " << pipeNames_[size_t(loop)].preds.at(b) << " = " << e << ";\n";
  }
  for (llvm::Instruction* phiInst : block.phis) {
    auto* phi = llvm::cast<llvm::PHINode>(phiInst);
    int tm = L.phiReady.at(phi).cycle;
    std::string mux;
    unsigned n = phi->getNumIncomingValues();
    for (unsigned k = 0; k + 1 < n; ++k)
      mux += edgeAt(loop, c_.g.blockIndex.at(phi->getIncomingBlock(k)), b, tm) + " ? " +
             c_.ref(phi->getIncomingValue(k), b, tm) + " : ";
    mux += c_.ref(phi->getIncomingValue(n - 1), b, tm);
    wires << "  wire " << verilogRange(valueWidth(phi)) << c_.valueName.at(phi) << " = " << mux
          << ";\n";
  }
}

bool PipelineEmitter::needsPredicate(const CdfgOp& op) const {
  return op.kind == OpKind::Store ||
         (op.kind == OpKind::Load && c_.m.banks[unsigned(op.bank)].kind == MemoryKind::Port);
}

std::string PipelineEmitter::pipelineAccessCond(const CdfgOp& op, int b, int t) {
  int loop = c_.fsm.blockLoop[size_t(b)];
  std::string c = enable(loop, t);
  if (needsPredicate(op)) c = conj(c, predAt(loop, b, t));
  return c;
}

// The FSM states of a pipelined loop (one per cycle of the II).
void PipelineEmitter::emitPipelineStates(std::ostream& fsm, int loop) {
  const LoopPipeline& L = *c_.fsm.pipes[size_t(loop)];
  const PipeNames& pn = pipeNames_[size_t(loop)];
  const int ii = L.iiAchieved;
  const CdfgBlock& latch = c_.g.blocks[size_t(L.latch)];
  for (int k = 0; k < ii; ++k) {
    fsm << "        " << c_.stateOf(L.header, k) << ": begin\n";
    for (llvm::Instruction* phiInst : c_.g.blocks[size_t(L.header)].phis) {
      auto* phi = llvm::cast<llvm::PHINode>(phiInst);
      int w = L.phiWrite.at(phi);
      if (w % ii != k) continue;
      fsm << "          if (" << enable(loop, w) << ") " << c_.valueName.at(phi)
          << " <= " << c_.ref(phi->getIncomingValueForBlock(latch.bb), L.latch, w) << ";\n";
    }
    fsm << "          if (" << pn.exit << ") " << pn.run << " <= 1'b0;\n";
    if (!L.exits.empty()) {
      // Several exits: the edge the leaving iteration took.
      fsm << "          if (" << pn.done << ") begin\n";
      const std::vector<std::string>& xs = exitTaken_.at(size_t(loop));
      for (size_t e = 0; e < L.exits.size(); ++e) {
        const LoopPipeline::Exit& x = L.exits[e];
        bool last = e + 1 == L.exits.size();
        fsm << "            " << (e ? "end else " : "")
            << (last ? "begin" : "if (" + xs[e] + "_take) begin") << "\n";
        for (llvm::Instruction* phiInst : c_.g.blocks[size_t(x.to)].phis) {
          auto* phi = llvm::cast<llvm::PHINode>(phiInst);
          fsm << "              " << c_.phiReg(phi) << " <= "
              << c_.ref(phi->getIncomingValueForBlock(c_.g.blocks[size_t(x.from)].bb), x.to, 0)
              << ";\n";
        }
        if (c_.fsm.blockLoop[size_t(x.to)] >= 0)
          fsm << "              " << pipeNames_[size_t(c_.fsm.blockLoop[size_t(x.to)])].run
              << " <= 1'b1;\n";
        fsm << "              state <= " << c_.stateOf(x.to, 0) << ";\n";
      }
      fsm << "            end\n";
      fsm << "          end else begin\n            state <= " << c_.stateOf(L.header, (k + 1) % ii)
          << ";\n          end\n";
      fsm << "        end\n";
      continue;
    }
    fsm << "          if (" << pn.done << ") begin\n";
    for (llvm::Instruction* phiInst : c_.g.blocks[size_t(L.exitBlock)].phis) {
      auto* phi = llvm::cast<llvm::PHINode>(phiInst);
      fsm << "            " << c_.phiReg(phi)
          << " <= " << c_.ref(phi->getIncomingValueForBlock(latch.bb), L.exitBlock, 0) << ";\n";
    }
    if (c_.fsm.blockLoop[size_t(L.exitBlock)] >= 0)
      fsm << "            " << pipeNames_[size_t(c_.fsm.blockLoop[size_t(L.exitBlock)])].run
          << " <= 1'b1;\n";
    fsm << "            state <= " << c_.stateOf(L.exitBlock, 0) << ";\n";
    fsm << "          end else begin\n            state <= " << c_.stateOf(L.header, (k + 1) % ii)
        << ";\n          end\n";
    fsm << "        end\n";
  }
}

// Control registers, shift registers and captures of every pipelined loop.
void PipelineEmitter::emitPipelineControl(std::ostream& decl, std::ostream& logic) {
  for (size_t k = 0; k < c_.fsm.pipes.size(); ++k) {
    const LoopPipeline& L = *c_.fsm.pipes[k];
    PipeNames& pn = pipeNames_[k];
    const int D = L.depth;
    // Captures first: they may extend the shift registers. In the order of
    // their names: captureAt is keyed by address, which differs run to run.
    std::vector<std::pair<const llvm::Value*, int>> captures(L.captureAt.begin(),
                                                             L.captureAt.end());
    std::sort(captures.begin(), captures.end(), [&](const auto& x, const auto& y) {
      return c_.valueName.at(x.first) < c_.valueName.at(y.first);
    });
    std::ostringstream cap;
    for (auto& [v, c] : captures) {
      unsigned w = valueWidth(v);
      decl << "  reg " << verilogRange(w) << c_.valueName.at(v) << "_q;\n";
      c_.registerBits += w;
      cap << "  always @(posedge clk) if (" << enable(int(k), c) << ") " << c_.valueName.at(v)
          << "_q <= " << timed(v, c) << ";\n";
    }
    // The exit condition at the decision offset: the latch's branch, or any exit edge.
    std::string leave;
    if (L.exits.empty()) {
      const llvm::BranchInst* br =
          llvm::cast<llvm::BranchInst>(c_.g.blocks[size_t(L.latch)].ops.back().inst);
      leave = std::string(L.exitOnTrue ? "" : "!") + c_.ref(br->getCondition(), L.latch, L.exitAt);
    } else {
      const std::vector<std::string>& xs = exitTaken_.at(k);
      for (size_t e = 0; e < L.exits.size(); ++e) {
        logic << "  wire " << xs[e] << " = "
              << edgeAt(int(k), L.exits[e].from, L.exits[e].to, L.exitAt) << ";\n";
        leave += (e ? " | " : "(") + xs[e];
      }
      leave += ")";
    }
    decl << "  // pipelined loop " << (L.name.empty() ? std::string() : "'" + L.name + "' ") << "("
         << L.location << "): II " << L.iiAchieved << ", depth " << D << "\n";
    decl << "  reg " << pn.run << ";\n  reg " << verilogRange(unsigned(D)) << pn.valid << ";\n";
    c_.registerBits += 1 + unsigned(D);
    logic << "  wire " << pn.prefix << "_v0 = (state == " << c_.stateOf(L.header, 0) << ") && "
          << pn.run << ";\n";
    auto valid = [&](int t) {
      return t == 0 ? pn.prefix + "_v0" : pn.valid + (D > 1 ? "[" + std::to_string(t) + "]" : "");
    };
    logic << "  wire " << pn.exit << " = " << valid(L.exitAt) << " && " << leave << ";\n";
    if (!L.exits.empty()) {
      // Which edge the leaving iteration takes, held until the older iterations drain.
      const std::vector<std::string>& xs = exitTaken_.at(k);
      for (const std::string& x : xs) {
        decl << "  reg " << x << "_q;\n";
        c_.registerBits += 1;
        logic << "  always @(posedge clk) if (" << pn.exit << ") " << x << "_q <= " << x << ";\n";
        logic << "  wire " << x << "_take = " << pn.exit << " ? " << x << " : " << x << "_q;\n";
      }
    }
    for (int t = 0; t < D; ++t) {
      logic << "  wire " << enable(int(k), t) << " = " << valid(t);
      if (t < L.exitAt) logic << " && !" << pn.exit;
      logic << ";\n";
    }
    logic << "  wire " << pn.done << " = !(" << pn.run << " && !" << pn.exit << ")";
    for (int t = 0; t + 1 < D; ++t) logic << " && !" << enable(int(k), t);
    logic << ";\n";
    logic << "  always @(posedge clk) begin\n    if (rst) " << pn.valid << " <= " << D
          << "'d0;\n    else begin\n";
    logic << "      " << pn.valid << (D > 1 ? "[0]" : "") << " <= 1'b0;\n";
    for (int t = 1; t < D; ++t)
      logic << "      " << pn.valid << "[" << t << "] <= " << enable(int(k), t - 1) << ";\n";
    logic << "    end\n  end\n";
    logic << cap.str();
  }
  if (c_.o.shareRegisters)
    emitSharedChains(decl, logic);
  else
    for (size_t k = 0; k < c_.fsm.pipes.size(); ++k) emitChains(decl, logic, int(k));
}

// The chains of a loop in the order of their registers' names, not of the
// values' addresses, so that the same source gives the same Verilog text.
std::vector<PipelineEmitter::ChainUse> PipelineEmitter::chainsOf(int loop) const {
  const LoopPipeline& L = *c_.fsm.pipes[size_t(loop)];
  const PipeNames& pn = pipeNames_[size_t(loop)];
  const int ii = L.iiAchieved;
  std::vector<ChainUse> out;
  for (const auto& [key, chain] : pn.chains) {
    ChainUse u;
    u.loop = loop;
    u.name = chain.first;
    u.width =
        std::max(1u, valueWidth(static_cast<const llvm::Value*>(key)));  // block predicates: 1 bit
    u.length = ii == 1 ? chain.second : (chain.second + ii - 1) / ii;
    u.shiftState = c_.stateOf(L.header, ii == 1 ? 0 : pn.chainReady.at(key) % ii);
    out.push_back(u);
  }
  std::sort(out.begin(), out.end(),
            [](const ChainUse& a, const ChainUse& b) { return a.name < b.name; });
  return out;
}

std::string PipelineEmitter::tapName(const ChainUse& u, int j) const {
  return u.name + (c_.fsm.pipes[size_t(u.loop)]->iiAchieved == 1 ? "_s" : "_t") + std::to_string(j);
}

// Values read after the cycle they are produced in: at II 1 a register per
// cycle (<v>_s<d>, d cycles later); at II > 1 a register per stage (<v>_t<j>),
// all shifting at the end of the cycle the value is ready in (its slot of the
// II), so <v>_t<j> holds it for the j-th II cycles after that: ceil(d / II)
// registers instead of d.
//
// Every chain with registers of its own (--no-share-registers).
void PipelineEmitter::emitChains(std::ostream& decl, std::ostream& logic, int loop) {
  const bool ii1 = c_.fsm.pipes[size_t(loop)]->iiAchieved == 1;
  for (const ChainUse& u : chainsOf(loop)) {
    logic << "  always @(posedge clk)" << (ii1 ? "" : " if (state == " + u.shiftState + ")")
          << " begin";
    for (int j = 1; j <= u.length; ++j) {
      decl << "  reg " << verilogRange(u.width) << tapName(u, j) << ";\n";
      c_.registerBits += u.width;
      logic << " " << tapName(u, j) << " <= " << (j == 1 ? u.name : tapName(u, j - 1)) << ";";
    }
    logic << " end\n";
  }
}

// Chains of different loops share registers: two pipelined loops never run
// at the same time (one FSM state at a time), an iteration lives only in its
// loop's states, and values leaving a loop are captured (<v>_q), so a chain
// is only read while its loop runs, from what that run shifted in. Per width
// and kind (II 1: shifting every cycle; II > 1: in the slot states), the
// i-th longest chain of every loop goes into the i-th shared chain, as long
// as the longest of them; its first register takes the value of the loop
// whose state it is (a multiplexer by state), the others shift. The taps
// <v>_s<d> / <v>_t<j> become wires on the shared registers.
void PipelineEmitter::emitSharedChains(std::ostream& decl, std::ostream& logic) {
  struct Shared {
    int length = 0;
    std::vector<ChainUse> uses;
  };
  std::map<std::pair<bool, unsigned>, std::vector<Shared>> pools;  // (II 1, width) -> shared chains
  for (size_t k = 0; k < c_.fsm.pipes.size(); ++k) {
    const bool ii1 = c_.fsm.pipes[k]->iiAchieved == 1;
    std::vector<ChainUse> chains = chainsOf(int(k));
    std::stable_sort(chains.begin(), chains.end(),
                     [](const ChainUse& a, const ChainUse& b) { return a.length > b.length; });
    std::map<unsigned, size_t> next;  // width -> next shared chain of the pool
    for (ChainUse& u : chains) {
      std::vector<Shared>& pool = pools[{ii1, u.width}];
      size_t& i = next[u.width];
      if (i == pool.size()) pool.emplace_back();
      pool[i].length = std::max(pool[i].length, u.length);
      pool[i].uses.push_back(std::move(u));
      ++i;
    }
  }
  std::ostringstream aliases;
  for (auto& [key, pool] : pools) {
    const auto [ii1, w] = key;
    for (size_t i = 0; i < pool.size(); ++i) {
      const Shared& sh = pool[i];
      const std::string base =
          "sr" + std::string(ii1 ? "1" : "n") + "_w" + std::to_string(w) + "_" + std::to_string(i);
      std::vector<std::string> r(size_t(sh.length) + 1);
      for (int j = 1; j <= sh.length; ++j) {
        r[size_t(j)] = c_.names.unique(base + "_" + std::to_string(j));
        decl << "  reg " << verilogRange(w) << r[size_t(j)] << ";\n";
        c_.registerBits += w;
      }
      std::string head = sh.uses.back().name, any;
      for (size_t u = sh.uses.size() - 1; u-- > 0;)
        head = "(state == " + sh.uses[u].shiftState + ") ? " + sh.uses[u].name + " : " + head;
      for (size_t u = 0; u < sh.uses.size(); ++u)
        any += (u ? " || " : "") + std::string("state == ") + sh.uses[u].shiftState;
      logic << "  always @(posedge clk)" << (ii1 ? "" : " if (" + any + ")") << " begin";
      for (int j = 1; j <= sh.length; ++j)
        logic << " " << r[size_t(j)] << " <= " << (j == 1 ? head : r[size_t(j) - 1]) << ";";
      logic << " end\n";
      for (const ChainUse& u : sh.uses)
        for (int j = 1; j <= u.length; ++j)
          aliases << "  wire " << verilogRange(w) << tapName(u, j) << " = " << r[size_t(j)]
                  << ";\n";
    }
  }
  decl << aliases.str();
}

}  // namespace rtlgen
