#include "verilog_emitter.h"

#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>

#include "diagnostics.h"
#include "emit_context.h"
#include "kernel_exit.h"
#include "naming.h"
#include "pipeline_emitter.h"
#include "shared_unit_emitter.h"
#include "stream_ports.h"
#include "unit_binding.h"

namespace rtlgen {

const char* fp64Module(OpKind k) {
  switch (k) {
    case OpKind::FAdd:
    case OpKind::FSub:
      return "fp64_add";
    case OpKind::FMul:
      return "fp64_mul";
    case OpKind::FDiv:
      return "fp64_div";
    case OpKind::FSqrt:
      return "fp64_sqrt";
    case OpKind::FCmp:
      return "fp64_cmp";
    case OpKind::FFromInt:
      return "fp64_from_int";
    case OpKind::FToInt:
      return "fp64_to_int";
    case OpKind::FFromF32:
      return "fp64_from_f32";
    case OpKind::FToF32:
      return "fp64_to_f32";
    default:
      return "";
  }
}
std::vector<std::string> fp64Needs(OpKind k) {
  switch (k) {
    case OpKind::FAdd:
    case OpKind::FSub:
    case OpKind::FMul:
      return {"fp64_stage", "fp64_lzc_norm", "fp64_round_pack"};
    case OpKind::FDiv:
    case OpKind::FSqrt:
    case OpKind::FFromInt:
      return {"fp64_lzc_norm", "fp64_round_pack"};
    case OpKind::FFromF32:
      return {"fp64_lzc_norm"};
    case OpKind::FToF32:
      return {"fp64_round_pack"};
    default:
      return {};
  }
}

std::string EmitContext::ref(const llvm::Value* v, int block, int state) {
  if (auto piped = pipelines->pipeRef(v, block, state)) return *piped;
  if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(v)) return verilogLiteral(ci->getValue());
  // A double or float constant (a sub-module's argument): its bits.
  if (auto* cf = llvm::dyn_cast<llvm::ConstantFP>(v))
    return verilogLiteral(cf->getValueAPF().bitcastToAPInt());
  if (llvm::isa<llvm::UndefValue>(v)) return verilogLiteral(llvm::APInt(valueWidth(v), 0));
  if (auto* arg = llvm::dyn_cast<llvm::Argument>(v)) return argReg.at(arg);
  if (auto* phi = llvm::dyn_cast<llvm::PHINode>(v)) return valueName.at(phi);
  auto* inst = llvm::dyn_cast<llvm::Instruction>(v);
  if (!inst)
    throw CompileError(locationOf(g.function) +
                       ": error: a constant expression rtl_gen cannot build");
  auto it = g.opIndex.find(inst);
  const OpSchedule& os = s.blocks[it->second.first].ops[it->second.second];
  if (it->second.first == block && os.endState == state) return valueName.at(inst);
  return valueName.at(inst) + "_q";
}

std::string EmitContext::bitsOf(const llvm::Value* v, int block, int state, unsigned hi,
                                unsigned lo) {
  return expr.bits(v, hi, lo, [&](const llvm::Value* x) { return ref(x, block, state); });
}

std::string EmitContext::phiReg(const llvm::Instruction* phi) const {
  auto it = regs.sharedPhi.find(phi);
  return it == regs.sharedPhi.end() ? valueName.at(phi) : sharedPhiName.at(it->second);
}

namespace {

class Emitter {
 public:
  Emitter(const Cdfg& g, const Schedule& s, const MemoryMap& m, const DelayModel& model,
          const FsmPlan& fsm, const RegisterPlan& regs, const EmitOptions& o)
      : c_(g, s, m, model, o, fsm, regs), pl_(c_), units_(c_) {
    c_.pipelines = &pl_;
  }

  VerilogModule run() {
    for (const char* n : {"clk", "rst", "start", "done", "idle", "return_value", "state",
                          "exit_kind", "exit_status", "exit_kind_q", "exit_status_q", "dbg_busy"})
      c_.names.reserve(n);
    c_.names.reserve(c_.o.moduleName);
    c_.names.reserve(c_.o.moduleName + "_q");
    c_.binding = bindUnits(c_.g, c_.s, c_.model, c_.o.shareUnits);
    nameValues();
    pl_.namePipelines();
    nameSharedRegisters();
    VerilogModule out;
    out.interface.moduleName = c_.o.moduleName;
    std::ostringstream body;
    emitBody(body, out);
    std::ostringstream text;
    emitHeader(text, out);
    text << body.str();
    text << "endmodule\n`default_nettype wire\n";
    out.text = text.str();
    out.libraryModules.assign(c_.libs.begin(), c_.libs.end());
    out.stats.states = c_.fsm.numStates;
    out.stats.registerBits = c_.registerBits;
    out.stats.memoryBits = c_.m.totalBits();
    out.stats.multipliers = c_.multipliers;
    out.stats.dividers = c_.dividers;
    out.stats.fp64Units = c_.fp64Units;
    out.stats.fp64Operations = c_.fp64Operations;
    out.binding = c_.binding;
    out.stats.criticalPathNs = c_.s.criticalPathNs;
    return out;
  }

 private:
  // ---- values -------------------------------------------------------------
  // Signals derived from a value's name (register, divider outputs, unit status).
  static constexpr const char* kSuffixes[] = {"",    "_q",  "_rem", "_quo", "_valid",
                                              "_eq", "_lt", "_gt",  "_un"};

  std::string baseName(const llvm::Value* v, const std::string& fallback) {
    std::string n = v->hasName() ? v->getName().str() : fallback;
    std::string base = verilogIdentifier(n, fallback);
    std::string cand = base;
    auto taken = [&](const std::string& c) {
      for (const char* sfx : kSuffixes)
        if (c_.names.has(c + sfx)) return true;
      return false;
    };
    for (int i = 1; taken(cand); ++i) cand = base + "_" + std::to_string(i);
    for (const char* sfx : kSuffixes) c_.names.reserve(cand + sfx);
    return cand;
  }

  void nameValues() {
    llvm::Function* fn = c_.g.function;
    c_.names.reserve("dbg_wait");
    for (StreamPort p : c_.o.streams) {
      p.name = c_.names.uniqueFamily(verilogIdentifier(p.sourceName, "stream"), kStreamSuffixes);
      streamIndex_[p.argIndex] = streams_.size();
      streams_.push_back(p);
    }
    for (const MemoryBank& bank : c_.m.banks) {
      c_.names.reserve(bank.name);
      for (const char* sfx : {"_addr", "_ce", "_we", "_wdata", "_rdata", "_mem", "_waddr"})
        c_.names.reserve(bank.name + sfx);
    }
    std::set<int> memArgs;
    for (const MemoryBank& bank : c_.m.banks)
      if (bank.kind == MemoryKind::Port) memArgs.insert(bank.argIndex);
    for (llvm::Argument& arg : fn->args()) {
      if (arg.getType()->isPointerTy()) {
        if (!memArgs.count(int(arg.getArgNo())) && !arg.use_empty()) {
          // A pointer parameter that is never dereferenced needs no port.
        }
        continue;
      }
      if (!arg.getType()->isIntegerTy() && !arg.getType()->isDoubleTy() &&
          !arg.getType()->isFloatTy()) {
        throw CompileError(locationOf(fn) + ": error: parameter " +
                           std::to_string(arg.getArgNo() + 1) + " of " + sourceName(fn) +
                           " has a type rtl_gen cannot pass (floating point or aggregate)");
      }
      std::string src = sourceName(&arg);
      std::string n = baseName(&arg, src.empty() ? "arg" + std::to_string(arg.getArgNo()) : src);
      if (!src.empty()) {
        // Prefer the plain C++ name for the port itself.
      }
      c_.argPort[&arg] = n;
      c_.argReg[&arg] = n + "_q";
      scalars_.push_back({n, int(arg.getArgNo()), valueWidth(&arg)});
    }
    int counter = 0;
    for (const CdfgBlock& b : c_.g.blocks) {
      for (llvm::Instruction* phi : b.phis)
        c_.valueName[phi] = baseName(phi, "phi" + std::to_string(counter++));
      for (const CdfgOp& op : b.ops)
        if (op.width && op.kind != OpKind::Store)
          c_.valueName[op.inst] = baseName(op.inst, "t" + std::to_string(counter++));
    }
  }

  // ---- the module ---------------------------------------------------------
  void emitHeader(std::ostream& os, VerilogModule& out) {
    os << "// " << c_.o.moduleName << ": generated by rtl_gen from " << c_.o.sourceDescription
       << "\n"
       << "// Target clock " << c_.model.clockNs << " ns; " << c_.fsm.numStates << " states; "
       << c_.registerBits << " register bits; " << c_.m.totalBits() << " on-chip memory bits.\n"
       << "// Handshake: pulse start while idle; done is high for one cycle when the result is "
          "ready.\n"
       << "// Memory ports: address and enables are driven in a cycle, read data is expected one "
          "cycle later.\n"
       << "`default_nettype none\n"
       << "module " << c_.o.moduleName << " (\n"
       << "  input  wire clk,\n  input  wire rst,\n  input  wire start,\n  output wire done,\n  "
          "output wire idle";
    for (const ScalarPort& p : scalars_)
      os << ",\n  input  wire " << verilogRange(p.width) << p.name;
    if (returnWidth_) os << ",\n  output wire " << verilogRange(returnWidth_) << "return_value";
    if (exits_)
      os << ",\n  output wire [1:0] exit_kind,\n  output wire " << verilogRange(kExitStatusBits)
         << "exit_status";
    for (const MemoryBank& bank : c_.m.banks) {
      if (bank.kind != MemoryKind::Port) continue;
      os << ",\n  output reg  " << verilogRange(bank.addrWidth) << bank.name
         << "_addr,\n  output reg  " << bank.name << "_ce";
      if (bank.written && bank.dualPort)
        os << ",\n  output reg  " << verilogRange(bank.addrWidth) << bank.name << "_waddr";
      if (bank.written)
        os << ",\n  output reg  " << bank.name << "_we,\n  output reg  " << verilogRange(bank.width)
           << bank.name << "_wdata";
      if (bank.written && bank.byteLanes)
        os << ",\n  output reg  " << verilogRange(unsigned(bank.storeBytes)) << bank.name << "_be";
      // A kernel may read only some bits of a port's words (a 20-bit field of a 32-bit word).
      if (bank.read)
        os << ",\n  /* verilator lint_off UNUSEDSIGNAL */\n  input  wire "
           << verilogRange(bank.width) << bank.name
           << "_rdata\n  /* verilator lint_on UNUSEDSIGNAL */";
      out.interface.memoryPorts.push_back(bank);
    }
    for (const StreamPort& p : streams_) {
      const bool in = p.dir == StreamDir::In;
      os << ",\n  " << (in ? "input  wire " : "output wire ") << verilogRange(p.bits) << p.name
         << "_data,\n  " << (in ? "input  wire " : "output wire ") << p.name << "_valid,\n  "
         << (in ? "output wire " : "input  wire ") << p.name << "_ready";
    }
    out.interface.streams = streams_;
    if (!streams_.empty() || c_.o.waitPort) {
      // Where each process waits, for the co-simulation's deadlock report.
      os << "\n`ifdef VERILATOR\n  , output wire [15:0] dbg_wait\n`endif";
      LeafProcess leaf;
      leaf.path = c_.o.processName.empty() ? c_.o.moduleName : c_.o.processName;
      for (const WaitOp& w : waits_) {
        const StreamPort& p = streams_[w.stream];
        leaf.waits.push_back({p.sourceName, p.dir == StreamDir::In, w.location, p.argIndex});
      }
      out.interface.leaves.push_back(leaf);
    }
    if (!busy_.empty()) {
      // Which gated instances run in this cycle, for the co-simulation's busy
      // counters (never synthesized).
      os << "\n`ifdef VERILATOR\n  , output wire [" << busy_.size() - 1 << ":0] dbg_busy\n`endif";
      out.interface.busyBlocks = busy_;
    }
    // The state register for the co-simulation profile (never synthesized).
    os << "\n`ifdef NAVION_PROFILE\n  , output wire [" << c_.fsm.stateWidth - 1
       << ":0] profile_state\n`endif";
    os << "\n);\n";
    out.interface.states = c_.fsm.numStates;
    out.interface.scalars = scalars_;
    out.interface.returnWidth = returnWidth_;
    out.interface.exits = exits_;
  }

  void emitBody(std::ostream& os, VerilogModule& out) {
    (void)out;
    llvm::Type* rt = c_.g.function->getReturnType();
    if (rt->isIntegerTy())
      returnWidth_ = rt->getIntegerBitWidth();
    else if (rt->isDoubleTy() || rt->isFloatTy())
      returnWidth_ = unsigned(rt->getPrimitiveSizeInBits());
    else if (!rt->isVoidTy()) {
      throw CompileError(locationOf(c_.g.function) +
                         ": error: the top function returns a type rtl_gen cannot pass "
                         "(floating point or aggregate); return through a pointer parameter");
    }
    std::ostringstream decl, logic;
    // State register.
    decl << "  // ---- control\n";
    for (int i = 0; i < c_.fsm.numStates; ++i) {
      decl << "  localparam [" << c_.fsm.stateWidth - 1 << ":0] " << c_.fsm.stateNames[i] << " = "
           << c_.fsm.stateWidth << "'d" << i << ";\n";
    }
    decl << "  reg [" << c_.fsm.stateWidth - 1 << ":0] state;\n";
    c_.registerBits += c_.fsm.stateWidth;
    logic << "  assign done = (state == S_DONE);\n  assign idle = (state == S_IDLE);\n";
    logic << "`ifdef NAVION_PROFILE\n  assign profile_state = state;\n`endif\n";
    if (returnWidth_) {
      decl << "  reg " << verilogRange(returnWidth_) << "return_value_q;\n";
      logic << "  assign return_value = return_value_q;\n";
      c_.registerBits += returnWidth_;
    }
    for (const ScalarPort& p : scalars_) {
      // Unused upper bits of a scalar parameter are trimmed by synthesis.
      decl << "  /* verilator lint_off UNUSEDSIGNAL */\n  reg " << verilogRange(p.width) << p.name
           << "_q;\n  /* verilator lint_on UNUSEDSIGNAL */\n";
      c_.registerBits += p.width;
    }

    // Internal memories.
    std::ostringstream mems;
    for (const MemoryBank& bank : c_.m.banks) {
      if (bank.kind == MemoryKind::Port) continue;
      std::string n = bank.name;
      decl << "  // " << (bank.kind == MemoryKind::Rom ? "ROM" : "RAM") << " '" << bank.sourceName
           << "': " << bank.depth << " x " << bank.width << " bits\n";
      decl << "  reg " << verilogRange(bank.width) << n << "_mem [0:" << bank.depth - 1 << "];\n";
      if (bank.depth > 1) decl << "  reg " << verilogRange(bank.addrWidth) << n << "_addr;\n";
      const bool dual = c_.fsm.isDualPort(bank.id);
      if (dual && bank.depth > 1)
        decl << "  reg " << verilogRange(bank.addrWidth) << n << "_waddr;\n";
      decl << "  reg " << n << "_ce;\n";
      if (bank.written)
        decl << "  reg " << n << "_we;\n  reg " << verilogRange(bank.width) << n << "_wdata;\n";
      if (bank.written && bank.byteLanes)
        decl << "  reg " << verilogRange(unsigned(bank.storeBytes)) << n << "_be;\n";
      if (bank.read) {
        // Byte-lane banks may never read some lanes back, other banks some bits.
        decl << "  /* verilator lint_off UNUSEDSIGNAL */\n";
        decl << "  reg " << verilogRange(bank.width) << n << "_rdata;\n";
        decl << "  /* verilator lint_on UNUSEDSIGNAL */\n";
        c_.registerBits += bank.width;
      }
      std::string at = bank.depth > 1 ? n + "_addr" : "0";
      if (bank.written && bank.byteLanes) {
        // Byte-enabled writes, one lane per generate iteration.
        mems << "  generate\n    genvar " << n << "_lane;\n    for (" << n << "_lane = 0; " << n
             << "_lane < " << bank.storeBytes << "; " << n << "_lane = " << n
             << "_lane + 1) begin : g_" << n << "_lanes\n"
             << "      always @(posedge clk) begin\n        if (" << n << "_ce && " << n
             << "_we && " << n << "_be[" << n << "_lane]) " << n << "_mem[" << at << "][" << n
             << "_lane * 8 +: 8] <= " << n << "_wdata[" << n
             << "_lane * 8 +: 8];\n      end\n    end\n  endgenerate\n";
        if (bank.read) {
          mems << "  always @(posedge clk) begin\n    if (" << n << "_ce && !" << n << "_we) " << n
               << "_rdata <= " << n << "_mem[" << at << "];\n  end\n";
        }
      } else if (dual) {
        // One read port and one write port (a loop pipelined across iterations).
        std::string wat = bank.depth > 1 ? n + "_waddr" : "0";
        mems << "  always @(posedge clk) begin\n    if (" << n << "_we) " << n << "_mem[" << wat
             << "] <= " << n << "_wdata;\n    if (" << n << "_ce) " << n << "_rdata <= " << n
             << "_mem[" << at << "];\n  end\n";
      } else {
        mems << "  always @(posedge clk) begin\n    if (" << n << "_ce) begin\n";
        if (bank.written && bank.read) {
          mems << "      if (" << n << "_we) " << n << "_mem[" << at << "] <= " << n
               << "_wdata;\n      else " << n << "_rdata <= " << n << "_mem[" << at << "];\n";
        } else if (bank.written) {
          mems << "      if (" << n << "_we) " << n << "_mem[" << at << "] <= " << n << "_wdata;\n";
        } else {
          mems << "      " << n << "_rdata <= " << n << "_mem[" << at << "];\n";
        }
        mems << "    end\n  end\n";
      }
      if (!bank.init.empty()) {
        // Runs of one value (a zero-initialized frame buffer) as loops, so the
        // text stays proportional to the distinct contents.
        constexpr size_t kRun = 8;
        std::ostringstream body;
        bool loops = false;
        for (size_t j = 0; j < bank.init.size();) {
          size_t e = j + 1;
          while (e < bank.init.size() && bank.init[e] == bank.init[j]) ++e;
          if (e - j >= kRun) {
            body << "    for (i = " << j << "; i < " << e << "; i = i + 1) " << n
                 << "_mem[i] = " << verilogLiteral(bank.init[j]) << ";\n";
            loops = true;
          } else {
            for (size_t k = j; k < e; ++k)
              body << "    " << n << "_mem[" << k << "] = " << verilogLiteral(bank.init[k])
                   << ";\n";
          }
          j = e;
        }
        mems << (loops ? "  initial begin : " + n + "_init\n    integer i;\n"
                       : std::string("  initial begin\n"))
             << body.str() << "  end\n";
      }
    }

    // Datapath: one wire per operation result, registers where needed.
    std::ostringstream wires, regs, units, aliases;
    for (const auto* shared : {&c_.sharedRegName, &c_.sharedPhiName})
      for (const auto& [key, name] : *shared) {
        regs << "  reg " << verilogRange(key.first) << name << ";\n";
        c_.registerBits += key.first;
      }
    std::map<int, std::vector<std::string>> regWrites;  // global state index -> statements
    struct MemAccess {
      int state;
      std::string addr, wdata, be;
      bool write;
      std::string cond;
    };
    std::map<unsigned, std::vector<MemAccess>> bankAccesses;
    for (size_t b = 0; b < c_.g.blocks.size(); ++b) {
      const CdfgBlock& block = c_.g.blocks[b];
      const bool piped = c_.fsm.blockLoop[b] >= 0;
      const LoopPipeline* pl = piped ? c_.fsm.pipes[size_t(c_.fsm.blockLoop[b])] : nullptr;
      if (piped && int(b) != pl->header) {
        pl_.emitPipelineMerge(wires, int(b));
      } else {
        for (llvm::Instruction* phi : block.phis) {
          if (c_.regs.sharedPhi.count(phi)) {
            aliases << "  wire " << verilogRange(valueWidth(phi)) << c_.valueName.at(phi) << " = "
                    << c_.phiReg(phi) << ";\n";
            continue;
          }
          regs << "  reg " << verilogRange(valueWidth(phi)) << c_.valueName.at(phi) << ";\n";
          c_.registerBits += valueWidth(phi);
        }
      }
      for (size_t i = 0; i < block.ops.size(); ++i) {
        const CdfgOp& op = block.ops[i];
        const OpSchedule& os2 = c_.s.blocks[b].ops[i];
        int st = os2.state, gs = c_.fsm.firstState[b] + os2.endState;
        const int accessState =
            piped ? c_.fsm.firstState[b] + st % pl->iiAchieved : c_.fsm.firstState[b] + st;
        llvm::Instruction* inst = op.inst;
        if (op.kind == OpKind::Br || op.kind == OpKind::Switch || op.kind == OpKind::Ret ||
            op.kind == OpKind::Unreachable)
          continue;
        if (op.kind == OpKind::Load || op.kind == OpKind::Store) {
          const MemoryBank& bank = c_.m.banks[unsigned(op.bank)];
          auto* call = llvm::cast<llvm::CallInst>(inst);
          MemAccess acc{accessState, "", "", "", op.kind == OpKind::Store, ""};
          if (piped) acc.cond = pl_.pipelineAccessCond(op, int(b), st);
          unsigned lane = memoryLaneOf(call);
          if (bank.kind == MemoryKind::Port || bank.depth > 1) {
            llvm::Value* idx = memoryIndexOf(call);
            acc.addr = bank.addrWidth >= 32 ? c_.ref(idx, int(b), st)
                                            : c_.bitsOf(idx, int(b), st, bank.addrWidth - 1, 0);
          }
          if (acc.write) {
            acc.wdata = c_.ref(memoryStoredValue(call), int(b), st);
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
              src += hi == lo ? "[" + std::to_string(lo) + "]"
                              : "[" + std::to_string(hi) + ":" + std::to_string(lo) + "]";
            }
            wires << "  wire " << verilogRange(op.width) << c_.valueName.at(inst) << " = " << src
                  << ";\n";
          }
        } else if (op.kind == OpKind::Exit) {
          if (piped)
            throw CompileError(callerLocationOf(inst) +
                               ": internal error: exit() inside a pipelined loop");
          const auto& call = *llvm::cast<llvm::CallInst>(inst);
          exits_ = true;
          regWrites[c_.fsm.firstState[b] + st].push_back(
              "exit_kind_q <= 2'd" + std::to_string(int(kernelExitKind(call))) +
              "; exit_status_q <= " + c_.ref(kernelExitStatus(call), int(b), st) + ";");
        } else if (op.kind == OpKind::SubCall) {
          const std::string callee =
              llvm::cast<llvm::CallInst>(inst)->getCalledFunction()->getName().str();
          if (!subCalls_.count(callee)) subCallOrder_.push_back(callee);
          subCalls_[callee].push_back({&op, int(b), st});
        } else if (isWaitOp(op.kind)) {
          auto* call = llvm::cast<llvm::CallInst>(inst);
          const auto* arg = llvm::cast<llvm::Argument>(streamOf(call));
          const size_t si = streamIndex_.at(int(arg->getArgNo()));
          const StreamPort& p = streams_[si];
          const int ws = c_.fsm.firstState[b] + st;
          waits_.push_back({si, ws, callerLocationOf(inst)});
          if (op.kind == OpKind::StreamRead) {
            waitCond_[ws] = p.name + "_valid";
            wires << "  wire " << verilogRange(op.width) << c_.valueName.at(inst) << " = "
                  << (op.width > p.bits
                          ? "{" + std::to_string(op.width - p.bits) + "'d0, " + p.name + "_data}"
                          : p.name + "_data")
                  << ";\n";
          } else {
            waitCond_[ws] = p.name + "_ready";
            streamWrites_[si].push_back(
                {ws, c_.bitsOf(call->getArgOperand(1), int(b), st, p.bits - 1, 0)});
          }
        } else if (units_.sharedUnit(int(b), int(i))) {
          units_.emitSharedUse(int(b), int(i), wires, units);
          if (isFp64Kind(op.kind)) ++c_.fp64Operations;
        } else if (op.kind == OpKind::Mul && op.width >= c_.model.mulPipelineWidth) {
          unsigned stages = unsigned(os2.endState - os2.state);
          wires << "  wire " << verilogRange(op.width) << c_.valueName.at(inst) << ";\n";
          units << "  navion_mul #(.W(" << op.width << "), .STAGES(" << stages << ")) u_"
                << c_.valueName.at(inst) << " (.clk(clk), .a("
                << c_.ref(inst->getOperand(0), int(b), st) << "), .b("
                << c_.ref(inst->getOperand(1), int(b), st) << "), .p(" << c_.valueName.at(inst)
                << "));\n";
          c_.libs.insert("navion_mul");
          c_.registerBits += uint64_t(stages) * op.width;
          ++c_.multipliers;
        } else if ((op.kind == OpKind::UDiv || op.kind == OpKind::SDiv || op.kind == OpKind::URem ||
                    op.kind == OpKind::SRem) &&
                   op.width > 1) {
          std::string v = c_.valueName.at(inst);
          bool quotient = op.kind == OpKind::UDiv || op.kind == OpKind::SDiv;
          wires << "  wire " << verilogRange(op.width) << v << ";\n  wire "
                << verilogRange(op.width) << v << (quotient ? "_rem" : "_quo") << ";\n";
          units << "  navion_div #(.W(" << op.width << "), .SIGNED(" << (op.isSigned ? 1 : 0)
                << ")) u_" << v << " (.clk(clk), .start(" << c_.inState(int(b), st) << "), .a("
                << c_.ref(inst->getOperand(0), int(b), st) << "), .b("
                << c_.ref(inst->getOperand(1), int(b), st) << "), .q(" << v
                << (quotient ? "" : "_quo") << "), .r(" << v << (quotient ? "_rem" : "") << "));\n";
          c_.libs.insert("navion_div");
          c_.registerBits += 3ull * op.width + 8;
          ++c_.dividers;
        } else if (isFp64Kind(op.kind)) {
          units_.emitFp64Unit(op, int(b), st, os2, wires, units);
        } else {
          wires << "  wire " << verilogRange(op.width) << c_.valueName.at(inst) << " = "
                << c_.expr.expression(op,
                                      [&](const llvm::Value* v) { return c_.ref(v, int(b), st); })
                << ";";
          if (inst->getDebugLoc()) {
            std::string loc = locationOf(inst);
            wires << "  // " << loc.substr(loc.find_last_of('/') + 1);
          }
          wires << "\n";
        }
        if (op.width && c_.regs.needsReg.count(inst) && !piped) {
          auto sh = c_.regs.sharedValue.find(inst);
          if (sh != c_.regs.sharedValue.end()) {
            const std::string& r = c_.sharedRegName.at(sh->second);
            aliases << "  wire " << verilogRange(op.width) << c_.valueName.at(inst) << "_q = " << r
                    << ";\n";
            regWrites[gs].push_back(r + " <= " + c_.valueName.at(inst) + ";");
          } else {
            regs << "  reg " << verilogRange(op.width) << c_.valueName.at(inst) << "_q;\n";
            regWrites[gs].push_back(c_.valueName.at(inst) + "_q <= " + c_.valueName.at(inst) + ";");
            c_.registerBits += op.width;
          }
        }
      }
    }

    for (const std::string& callee : subCallOrder_)
      emitSubCalls(subCalls_.at(callee), wires, units);

    if (exits_) {
      // How the latest call ended: cleared at start, set by exit()/abort().
      decl << "  reg [1:0] exit_kind_q;\n  reg " << verilogRange(kExitStatusBits)
           << "exit_status_q;\n";
      logic << "  assign exit_kind = exit_kind_q;\n  assign exit_status = exit_status_q;\n";
      regWrites[0].insert(regWrites[0].begin(), "if (start) exit_kind_q <= 2'd0;");
      c_.registerBits += 2 + kExitStatusBits;
    }

    // Memory access multiplexers.
    std::ostringstream muxes;
    for (const MemoryBank& bank : c_.m.banks) {
      auto it = bankAccesses.find(bank.id);
      std::string n = bank.name;
      bool hasAddr = bank.kind == MemoryKind::Port || bank.depth > 1;
      muxes << "  always @(*) begin\n";
      if (hasAddr)
        muxes << "    " << n << "_addr = " << verilogLiteral(llvm::APInt(bank.addrWidth, 0))
              << ";\n";
      muxes << "    " << n << "_ce = 1'b0;\n";
      if (bank.written) {
        muxes << "    " << n << "_we = 1'b0;\n    " << n
              << "_wdata = " << verilogLiteral(llvm::APInt(bank.width, 0)) << ";\n";
        if (bank.byteLanes)
          muxes << "    " << n
                << "_be = " << verilogLiteral(llvm::APInt(unsigned(bank.storeBytes), 0)) << ";\n";
      }
      const bool dual = c_.fsm.isDualPort(bank.id) || (bank.dualPort && bank.written);
      if (dual && hasAddr)
        muxes << "    " << n << "_waddr = " << verilogLiteral(llvm::APInt(bank.addrWidth, 0))
              << ";\n";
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
          muxes << "      " << c_.fsm.stateNames[st] << ": begin";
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
              if (a.write)
                muxes << " " << n << "_we = 1'b1; " << n << "_wdata = " << a.wdata << ";";
              if (a.write && bank.byteLanes) muxes << " " << n << "_be = " << a.be << ";";
              if (!a.cond.empty()) muxes << " end";
              first = false;
            }
          }
          muxes << " end\n";
        }
      }
      for (const Forward& fw : forwards_) {
        if (fw.bank != bank.id) continue;
        // A sub-module's port in the state of its call (no other access to the bank there).
        muxes << "      " << c_.fsm.stateNames[size_t(fw.state)] << ": begin";
        const std::string a =
            bank.addrWidth < 32 ? fw.prefix + "_addr[" + std::to_string(bank.addrWidth - 1) + ":0]"
                                : fw.prefix + "_addr";
        if (hasAddr) muxes << " " << n << "_addr = " << a << ";";
        muxes << " " << n << "_ce = " << fw.prefix << "_ce;";
        if (fw.written) {
          if (dual && hasAddr) muxes << " " << n << "_waddr = " << a << ";";
          // A port narrower than the bank's words writes them zero-extended.
          const std::string wdata =
              fw.width < bank.width
                  ? "{" + std::to_string(bank.width - fw.width) + "'b0, " + fw.prefix + "_wdata}"
                  : fw.prefix + "_wdata";
          muxes << " " << n << "_we = " << fw.prefix << "_we; " << n << "_wdata = " << wdata << ";";
          if (bank.byteLanes)
            muxes << " " << n << "_be = "
                  << (!fw.lanes ? verilogLiteral(llvm::APInt::getAllOnes(unsigned(bank.storeBytes)))
                      : fw.storeBytes < bank.storeBytes
                          ? "{" + std::to_string(bank.storeBytes - fw.storeBytes) + "'b0, " +
                                fw.prefix + "_be}"
                          : fw.prefix + "_be")
                  << ";";
        }
        muxes << " end\n";
      }
      muxes << "      default: ;\n    endcase\n  end\n";
    }

    // FSM with phi copies on the edges.
    std::ostringstream fsm;
    fsm << "  always @(posedge clk) begin\n    if (rst) begin\n      state <= S_IDLE;\n    end "
           "else begin\n"
        << "      case (state)\n        S_IDLE: if (start) begin\n";
    for (const ScalarPort& p : scalars_)
      fsm << "          " << p.name << "_q <= " << p.name << ";\n";
    fsm << "          state <= " << c_.stateOf(0, 0) << ";\n        end\n";
    for (size_t b = 0; b < c_.g.blocks.size(); ++b) {
      if (c_.fsm.blockLoop[b] >= 0) {
        if (int(b) == c_.fsm.pipes[size_t(c_.fsm.blockLoop[b])]->header)
          pl_.emitPipelineStates(fsm, c_.fsm.blockLoop[b]);
        continue;
      }
      int last = c_.lastState(int(b));
      for (int k = 0; k < last; ++k) {
        auto w = waitCond_.find(c_.fsm.firstState[b] + k);
        fsm << "        " << c_.stateOf(int(b), k) << ": "
            << (w != waitCond_.end() ? "if (" + w->second + ") " : "")
            << "state <= " << c_.stateOf(int(b), k + 1) << ";\n";
      }
      if (waitCond_.count(c_.fsm.firstState[b] + last))
        throw CompileError(locationOf(c_.g.function) +
                           ": internal error: a stream access scheduled in a block's last state");
      fsm << "        " << c_.stateOf(int(b), last) << ": begin\n";
      emitTerminator(fsm, int(b), "          ");
      fsm << "        end\n";
    }
    fsm << "        S_DONE: state <= S_IDLE;\n        default: state <= S_IDLE;\n      endcase\n   "
           " end\n  end\n";

    std::ostringstream rw;
    if (!regWrites.empty()) {
      rw << "  always @(posedge clk) begin\n    case (state)\n";
      for (auto& [gs, stmts] : regWrites) {
        rw << "      " << c_.fsm.stateNames[gs] << ": begin";
        for (const std::string& s : stmts) rw << " " << s;
        rw << " end\n";
      }
      rw << "      default: ;\n    endcase\n  end\n";
    }

    emitStreamLogic(logic);

    std::ostringstream pipeDecl, pipeLogic;
    pl_.emitPipelineControl(pipeDecl, pipeLogic);
    os << decl.str();
    std::ostringstream fns;
    c_.expr.emitHelpers(fns);
    if (!fns.str().empty()) {
      os << "  /* verilator lint_off UNUSEDSIGNAL */\n"
         << fns.str() << "  /* verilator lint_on UNUSEDSIGNAL */\n";
    }
    os << "  // ---- datapath (wires whose upper bits are unused are trimmed by synthesis)\n"
       << "  /* verilator lint_off UNUSEDSIGNAL */\n"
       << regs.str() << aliases.str() << pipeDecl.str() << wires.str() << pipeLogic.str()
       << "  /* verilator lint_on UNUSEDSIGNAL */\n";
    os << units.str() << mems.str() << muxes.str() << logic.str() << rw.str() << fsm.str();
  }

  // Handshakes of the stream ports, and where the FSM waits (dbg_wait).
  void emitStreamLogic(std::ostream& os) {
    auto anyState = [&](size_t si) {
      std::string e;
      for (const WaitOp& w : waits_)
        if (w.stream == si) e += (e.empty() ? "" : " || ") + inStateNamed(w.state);
      return e.empty() ? std::string("1'b0") : e;
    };
    for (size_t si = 0; si < streams_.size(); ++si) {
      const StreamPort& p = streams_[si];
      if (p.dir == StreamDir::In) {
        os << "  assign " << p.name << "_ready = " << anyState(si) << ";\n";
        continue;
      }
      os << "  assign " << p.name << "_valid = " << anyState(si) << ";\n  assign " << p.name
         << "_data = ";
      for (const auto& [ws, value] : streamWrites_[si])
        os << inStateNamed(ws) << " ? " << value << " : ";
      os << verilogLiteral(llvm::APInt(p.bits, 0)) << ";\n";
    }
    if (streams_.empty() && !c_.o.waitPort) return;
    os << "`ifdef VERILATOR\n  assign dbg_wait = (state == S_IDLE || state == S_DONE) ? 16'hffff";
    for (size_t k = 0; k < waits_.size(); ++k)
      os << "\n                  : " << inStateNamed(waits_[k].state) << " ? 16'd" << k + 1;
    os << "\n                  : 16'd0;\n`endif\n";
  }
  // One instance per called function, shared by its call sites (the FSM is in
  // one call's state at a time): started in a call's state, which waits for
  // its done; the arguments, and the banks the callee's ports reach, are
  // those of the call whose state the FSM is in.
  struct SubCallSite {
    const CdfgOp* op;
    int block;
    int state;  // within the block
  };
  void emitSubCalls(const std::vector<SubCallSite>& sites, std::ostream& wires,
                    std::ostream& units) {
    auto* first = llvm::cast<llvm::CallInst>(sites.front().op->inst);
    llvm::Function* callee = first->getCalledFunction();
    const Submodule* sub = nullptr;
    for (const Submodule& s : c_.o.submodules)
      if (s.function == callee->getName()) sub = &s;
    if (!sub)
      throw CompileError(callerLocationOf(first) + ": internal error: no module compiled for " +
                         sourceName(callee));
    const ModuleInterface& itf = *sub->interface;
    if (itf.exits)
      fail(callerLocationOf(first), "the call to " + sourceName(callee) +
                                        " may end the kernel on exit() or abort(), which a "
                                        "NAVION_NO_INLINE function cannot do; return a status to "
                                        "the caller and exit there");
    if (!itf.streams.empty())
      fail(callerLocationOf(first), "the call to " + sourceName(callee) +
                                        " passes streams; a NAVION_NO_INLINE function called "
                                        "outside a dataflow region takes integers and arrays");
    std::vector<int> states;  // each site's global state
    std::string anyCall;
    for (const SubCallSite& site : sites) {
      states.push_back(c_.fsm.firstState[size_t(site.block)] + site.state);
      anyCall += (anyCall.empty() ? "" : " || ") + inStateNamed(states.back());
    }
    if (sites.size() > 1) anyCall = "(" + anyCall + ")";
    // One value per site, chosen by the state the FSM is in.
    auto bySite = [&](const std::function<std::string(size_t)>& valueAt) {
      std::string e;
      for (size_t k = 0; k + 1 < sites.size(); ++k)
        e += inStateNamed(states[k]) + " ? " + valueAt(k) + " : ";
      return e + valueAt(sites.size() - 1);
    };
    const std::string u = c_.names.unique("call_" + verilogIdentifier(sourceName(callee), "f"));
    for (const char* sfx : {"_busy", "_start", "_done", "_ret"}) c_.names.reserve(u + sfx);
    for (int ws : states) waitCond_[ws] = u + "_done";
    wires << "  wire " << u << "_done;\n  reg " << u << "_busy;\n  wire " << u
          << "_start = " << anyCall << " && !" << u << "_busy;\n";
    c_.registerBits += 1;
    if (itf.returnWidth) {
      wires << "  wire " << verilogRange(itf.returnWidth) << u << "_ret;\n";
      for (const SubCallSite& site : sites) {
        if (!site.op->width) continue;
        wires << "  wire " << verilogRange(site.op->width) << c_.valueName.at(site.op->inst)
              << " = " << u << "_ret"
              << (site.op->width < itf.returnWidth
                      ? "[" + std::to_string(site.op->width - 1) + ":0]"
                      : "")
              << ";\n";
      }
    }
    units << "  always @(posedge clk) begin\n    if (rst) " << u << "_busy <= 1'b0;\n    else if "
          << anyCall << " " << u << "_busy <= !" << u << "_done;\n  end\n";
    std::string clock = "clk", idle =
                                   "/* verilator lint_off PINCONNECTEMPTY */ .idle() /* "
                                   "verilator lint_on PINCONNECTEMPTY */";
    if (c_.o.gateSubmoduleClocks) {
      // The instance's clock runs while it is reset, started or not idle (done
      // included: its last edge returns it to idle), so its state and the logic
      // behind it change only in those cycles, as without the gate.
      c_.names.reserve(u + "_idle");
      c_.names.reserve(u + "_gclk");
      c_.libs.insert("navion_clock_gate");
      wires << "  wire " << u << "_idle;\n  wire " << u << "_gclk;\n";
      units << "  navion_clock_gate u_" << u << "_cg (.clk(clk), .en(rst || " << u << "_start || !"
            << u << "_idle), .gclk(" << u << "_gclk));\n";
      units << "`ifdef VERILATOR\n  assign dbg_busy[" << busy_.size() << "] = " << u
            << "_start || !" << u << "_idle;\n`endif\n";
      busy_.push_back(sourceName(callee));
      clock = u + "_gclk";
      idle = ".idle(" + u + "_idle)";
    }
    units << "  " << itf.moduleName << " u_" << u << " (.clk(" << clock << "), .rst(rst), .start("
          << u << "_start), .done(" << u << "_done),\n    " << idle;
    for (const ScalarPort& p : itf.scalars)
      units << ", ." << p.name << "(" << bySite([&](size_t k) {
        const SubCallSite& site = sites[k];
        auto* call = llvm::cast<llvm::CallInst>(site.op->inst);
        return c_.bitsOf(call->getArgOperand(unsigned(p.argIndex)), site.block, site.state,
                         p.width - 1, 0);
      }) << ")";
    if (itf.returnWidth) units << ", .return_value(" << u << "_ret)";
    // One memory per array parameter at each call: two of the callee's ports on
    // one bank would drive its single port in the same states.
    for (const SubCallSite& site : sites) {
      auto* call = llvm::cast<llvm::CallInst>(site.op->inst);
      std::map<unsigned, unsigned> argOfBank;
      for (const CallBinding& cb : c_.m.calls) {
        if (cb.call != call) continue;
        auto [it, fresh] = argOfBank.emplace(cb.bank, cb.argNo);
        if (!fresh && it->second != cb.argNo)
          fail(callerLocationOf(call),
               "the call to " + sourceName(callee) + " passes one array as parameters " +
                   std::to_string(std::min(it->second, cb.argNo) + 1) + " and " +
                   std::to_string(std::max(it->second, cb.argNo) + 1) +
                   "; a NAVION_NO_INLINE function reaches each array parameter through its own "
                   "port, so give it distinct arrays (copy one first)");
      }
    }
    // Arrays: the callee's port drives the bank of the call whose state the FSM is in.
    for (const MemoryBank& p : itf.memoryPorts) {
      std::vector<const MemoryBank*> banks;
      std::vector<unsigned> bankIndex;
      for (const SubCallSite& site : sites) {
        auto* call = llvm::cast<llvm::CallInst>(site.op->inst);
        const CallBinding* bind = nullptr;
        for (const CallBinding& cb : c_.m.calls)
          if (cb.call == call && cb.argNo == unsigned(p.argIndex) && cb.portResidue == p.residue)
            bind = &cb;
        if (!bind)
          throw CompileError(callerLocationOf(call) + ": internal error: no memory bound to port " +
                             p.name + " of " + sourceName(callee));
        banks.push_back(&c_.m.banks[bind->bank]);
        bankIndex.push_back(bind->bank);
      }
      const std::string f = c_.names.unique(u + "_" + p.name);
      wires << "  /* verilator lint_off UNUSEDSIGNAL */\n  wire " << verilogRange(p.addrWidth) << f
            << "_addr;\n  wire " << f << "_ce;\n";
      const bool lanes = p.written && p.byteLanes;  // the callee drives byte enables
      if (p.written)
        wires << "  wire " << f << "_we;\n  wire " << verilogRange(p.width) << f << "_wdata;\n";
      if (lanes) wires << "  wire " << verilogRange(unsigned(p.storeBytes)) << f << "_be;\n";
      wires << "  /* verilator lint_on UNUSEDSIGNAL */\n";
      units << ",\n    ." << p.name << "_addr(" << f << "_addr), ." << p.name << "_ce(" << f
            << "_ce)";
      if (p.written)
        units << ", ." << p.name << "_we(" << f << "_we), ." << p.name << "_wdata(" << f
              << "_wdata)";
      if (lanes) units << ", ." << p.name << "_be(" << f << "_be)";
      if (p.read) {
        // Read data comes a cycle after the address, in the same (held) call state.
        bool oneBank = true;
        for (const MemoryBank* bank : banks) oneBank = oneBank && bank == banks.front();
        auto rdataOf = [&](size_t k) {
          return banks[k]->name + "_rdata" +
                 (p.width < banks[k]->width ? "[" + std::to_string(p.width - 1) + ":0]" : "");
        };
        units << ", ." << p.name << "_rdata(" << (oneBank ? rdataOf(0) : bySite(rdataOf)) << ")";
      }
      for (size_t k = 0; k < sites.size(); ++k)
        forwards_.push_back({bankIndex[k], states[k], f, p.written, lanes, p.width, p.storeBytes});
    }
    if (!itf.leaves.empty())
      units << "\n`ifdef VERILATOR\n    , /* verilator lint_off PINCONNECTEMPTY */ .dbg_wait() /* "
               "verilator lint_on PINCONNECTEMPTY */\n`endif";
    if (!itf.busyBlocks.empty())  // a child's own blocks are counted within it, not here
      units << "\n`ifdef VERILATOR\n    , /* verilator lint_off PINCONNECTEMPTY */ .dbg_busy() /* "
               "verilator lint_on PINCONNECTEMPTY */\n`endif";
    units << ");\n";
  }

  std::string inStateNamed(int globalState) const {
    return "(state == " + c_.fsm.stateNames[size_t(globalState)] + ")";
  }

  void emitEdge(std::ostream& os, int from, int to, const std::string& indent) {
    const CdfgBlock& target = c_.g.blocks[to];
    int last = c_.lastState(from);
    for (llvm::Instruction* phi : target.phis) {
      auto* p = llvm::cast<llvm::PHINode>(phi);
      llvm::Value* in = p->getIncomingValueForBlock(c_.g.blocks[from].bb);
      os << indent << c_.phiReg(phi) << " <= " << c_.ref(in, from, last) << ";\n";
    }
    if (c_.fsm.blockLoop[size_t(to)] >= 0 &&
        c_.fsm.blockLoop[size_t(from)] != c_.fsm.blockLoop[size_t(to)])
      os << indent << pl_.runSignal(c_.fsm.blockLoop[size_t(to)]) << " <= 1'b1;\n";
    os << indent << "state <= " << c_.stateOf(to, 0) << ";\n";
  }
  void emitTerminator(std::ostream& os, int b, const std::string& indent) {
    const CdfgOp& term = c_.g.blocks[b].ops.back();
    int last = c_.lastState(b);
    llvm::Instruction* inst = term.inst;
    if (auto* br = llvm::dyn_cast<llvm::BranchInst>(inst)) {
      if (br->isUnconditional()) {
        emitEdge(os, b, c_.g.blockIndex.at(br->getSuccessor(0)), indent);
      } else {
        os << indent << "if (" << c_.ref(br->getCondition(), b, last) << ") begin\n";
        emitEdge(os, b, c_.g.blockIndex.at(br->getSuccessor(0)), indent + "  ");
        os << indent << "end else begin\n";
        emitEdge(os, b, c_.g.blockIndex.at(br->getSuccessor(1)), indent + "  ");
        os << indent << "end\n";
      }
    } else if (auto* sw = llvm::dyn_cast<llvm::SwitchInst>(inst)) {
      os << indent << "case (" << c_.ref(sw->getCondition(), b, last) << ")\n";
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
        emitEdge(os, b, c_.g.blockIndex.at(s), indent + "    ");
        os << indent << "  end\n";
      }
      os << indent << "  default: begin\n";
      emitEdge(os, b, c_.g.blockIndex.at(sw->getDefaultDest()), indent + "    ");
      os << indent << "  end\n" << indent << "endcase\n";
    } else if (auto* ret = llvm::dyn_cast<llvm::ReturnInst>(inst)) {
      if (ret->getReturnValue() && returnWidth_) {
        os << indent << "return_value_q <= " << c_.ref(ret->getReturnValue(), b, last) << ";\n";
      }
      os << indent << "state <= S_DONE;\n";
    } else {
      os << indent << "state <= S_DONE;\n";
    }
  }

  // The names of the registers several values share (register_sharing.h).
  void nameSharedRegisters() {
    for (const SharedRegister& r : c_.regs.shared)
      (r.phi ? c_.sharedPhiName : c_.sharedRegName)[{r.width, r.index}] = c_.names.unique(
          (r.phi ? "rp_w" : "rq_w") + std::to_string(r.width) + "_" + std::to_string(r.ordinal));
  }

  EmitContext c_;
  PipelineEmitter pl_;
  SharedUnitEmitter units_;
  std::vector<ScalarPort> scalars_;
  unsigned returnWidth_ = 0;
  bool exits_ = false;
  std::vector<std::string> busy_;  // gated instances, by dbg_busy bit  // the kernel may end on
                                   // exit()/abort(): exit_kind, exit_status
  // Streams: the ports, the states that wait on them, and what they write.
  struct WaitOp {
    size_t stream;
    int state;
    std::string location;
  };
  struct Forward {  // a sub-module's memory port driving a bank in its call's state
    unsigned bank;
    int state;
    std::string prefix;
    bool written;
    bool lanes;           // the sub-module drives byte enables (else it writes whole words)
    unsigned width;       // the port's word bits (at most the bank's)
    uint64_t storeBytes;  // the port's byte lanes (at most the bank's)
  };
  std::vector<Forward> forwards_;
  std::map<std::string, std::vector<SubCallSite>> subCalls_;  // callee's LLVM name -> its calls
  std::vector<std::string> subCallOrder_;                     // callees in order of first call
  std::vector<StreamPort> streams_;
  std::map<int, size_t> streamIndex_;  // argument index -> streams_
  std::vector<WaitOp> waits_;
  std::map<int, std::string> waitCond_;  // state -> the handshake that lets it go on
  std::map<size_t, std::vector<std::pair<int, std::string>>> streamWrites_;
};

}  // namespace

VerilogModule emitVerilog(const Cdfg& cdfg, const Schedule& schedule, const MemoryMap& memories,
                          const DelayModel& model, const FsmPlan& fsm,
                          const RegisterPlan& registers, const EmitOptions& options) {
  return Emitter(cdfg, schedule, memories, model, fsm, registers, options).run();
}

VerilogModule emitVerilog(const Cdfg& cdfg, const Schedule& schedule, const MemoryMap& memories,
                          const DelayModel& model, const EmitOptions& options) {
  const FsmPlan fsm = buildFsm(cdfg, schedule);
  const RegisterPlan registers = planRegisters(cdfg, schedule, fsm, options.shareRegisters);
  return emitVerilog(cdfg, schedule, memories, model, fsm, registers, options);
}

}  // namespace rtlgen
