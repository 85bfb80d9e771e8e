#include "dataflow_region.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include <llvm/IR/Constants.h>
#include <llvm/IR/DataLayout.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/MathExtras.h>

#include "diagnostics.h"
#include "expr_printer.h"
#include "kernel_compiler.h"
#include "naming.h"
#include "stream_ports.h"

namespace rtlgen {

namespace {

struct Instance {
  const KernelResult* child = nullptr;
  llvm::CallInst* call = nullptr;
  std::string name;  // instance name (the function's, made unique)
  std::string loc;
};

// One side of a stream or a buffer: a process and its port.
struct Endpoint {
  int instance = -1;
  int port = -1;  // index into the child's streams or memoryPorts
};

struct Channel {  // a stream declared in the region
  const llvm::Value* object = nullptr;
  std::string name, loc;
  unsigned bits = 0, depth = 0;
  std::vector<Endpoint> writers, readers;
};

struct Buffer {  // an array declared in the region, handed between processes
  const llvm::AllocaInst* object = nullptr;
  std::string name, loc;
  uint64_t bytes = 0;
  std::vector<Endpoint> writers, readers;
};

class RegionEmitter {
 public:
  RegionEmitter(llvm::Function& fn, const std::vector<KernelResult>& children, const EmitOptions& o)
      : fn_(fn), children_(children), o_(o), dl_(fn.getParent()->getDataLayout()) {}

  VerilogModule run(RegionStats* stats) {
    for (const char* n : {"clk", "rst", "start", "done", "idle", "dbg_wait", "profile_state",
                          "df_state", "df_started", "df_finished", "df_go", "df_done"})
      names_.reserve(n);
    collect();
    bind();
    check();
    VerilogModule out;
    out.interface.moduleName = o_.moduleName;
    emit(out);
    if (stats) *stats = stats_;
    return out;
  }

 private:
  // ---- what the region holds ------------------------------------------
  void collect() {
    if (!fn_.getReturnType()->isVoidTy())
      fail(locationOf(&fn_), "the dataflow region " + sourceName(&fn_) +
                                 " returns a value; a region returns through its parameters");
    std::map<std::string, const KernelResult*> byFunction;
    for (const KernelResult& c : children_) byFunction[c.function] = &c;
    std::map<std::string, int> nameUses;
    for (llvm::BasicBlock& bb : fn_) {
      for (llvm::Instruction& inst : bb) {
        if (llvm::isa<llvm::AllocaInst>(inst)) continue;
        if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(&inst)) {
          if (ii->isAssumeLikeIntrinsic() || ii->isLifetimeStartOrEnd() ||
              llvm::isa<llvm::DbgInfoIntrinsic>(ii))
            continue;
        }
        if (isDataflowMarker(&inst)) continue;
        if (isStreamDeclare(&inst)) {
          auto* call = llvm::cast<llvm::CallInst>(&inst);
          Channel ch;
          ch.object = call->getArgOperand(0)->stripPointerCasts();
          ch.bits = unsigned(llvm::cast<llvm::ConstantInt>(call->getArgOperand(1))->getZExtValue());
          ch.depth =
              unsigned(llvm::cast<llvm::ConstantInt>(call->getArgOperand(2))->getZExtValue());
          ch.name = sourceName(ch.object);
          if (ch.name.empty()) ch.name = "fifo" + std::to_string(channels_.size());
          ch.loc = callerLocationOf(&inst);
          channelOf_[ch.object] = channels_.size();
          channels_.push_back(ch);
          continue;
        }
        if (llvm::isa<llvm::ReturnInst>(inst)) continue;
        if (auto* call = llvm::dyn_cast<llvm::CallInst>(&inst)) {
          llvm::Function* callee = call->getCalledFunction();
          auto it = callee ? byFunction.find(callee->getName().str()) : byFunction.end();
          if (it != byFunction.end()) {
            Instance in;
            in.child = it->second;
            in.call = call;
            std::string base = verilogIdentifier(sourceName(callee), "process");
            int n = nameUses[base]++;
            in.name = n ? base + "_" + std::to_string(n) : base;
            in.loc = locationOf(&inst);
            if (in.child->verilog.interface.exits)
              fail(&inst, "the process " + sourceName(callee) +
                              " may end the kernel on exit() or abort(), which a process of a "
                              "dataflow region cannot do; return a status through a stream or "
                              "an array");
            instances_.push_back(in);
            continue;
          }
        }
        if (llvm::isa<llvm::BranchInst>(inst) && fn_.size() > 1)
          fail(&inst, "control flow in the dataflow region " + sourceName(&fn_) +
                          "; a region holds only stream and array declarations and process "
                          "calls (move the condition into a process)");
        fail(&inst, "a computation in the dataflow region " + sourceName(&fn_) +
                        "; a region holds only stream and array declarations and process calls "
                        "(move it into a process)");
      }
    }
    if (instances_.empty())
      fail(locationOf(&fn_), "the dataflow region " + sourceName(&fn_) + " calls no process");
  }

  // ---- what each argument of each call connects to --------------------
  struct RegionScalar {
    std::string name;
    int argIndex;
    unsigned width;
  };

  std::string regionScalar(const llvm::Argument* a, unsigned width) {
    auto it = scalarOf_.find(a);
    if (it != scalarOf_.end()) return scalars_[it->second].name + "_q";
    std::string src = sourceName(a);
    std::string n = names_.unique(verilogIdentifier(src.empty() ? "arg" : src, "arg"));
    names_.reserve(n + "_q");
    scalarOf_[a] = scalars_.size();
    scalars_.push_back({n, int(a->getArgNo()), width});
    return n + "_q";
  }

  void bind() {
    for (size_t i = 0; i < instances_.size(); ++i) {
      Instance& in = instances_[i];
      const ModuleInterface& itf = in.child->verilog.interface;
      for (const ScalarPort& p : itf.scalars) {
        llvm::Value* v = in.call->getArgOperand(unsigned(p.argIndex));
        std::string e;
        if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(v)) {
          e = verilogLiteral(ci->getValue().zextOrTrunc(p.width));
        } else if (auto* a = llvm::dyn_cast<llvm::Argument>(v)) {
          e = regionScalar(a, p.width);
        } else if (llvm::isa<llvm::UndefValue>(v)) {
          e = verilogLiteral(llvm::APInt(p.width, 0));
        } else {
          fail(in.call, "argument " + std::to_string(p.argIndex + 1) + " of the call to " +
                            sourceName(in.call->getCalledFunction()) +
                            " is computed in the dataflow region; pass a parameter of the region "
                            "or a constant");
        }
        scalarBind_[{i, p.name}] = e;
      }
      for (size_t k = 0; k < itf.streams.size(); ++k) {
        const StreamPort& p = itf.streams[k];
        const llvm::Value* v = in.call->getArgOperand(unsigned(p.argIndex))->stripPointerCasts();
        if (auto ch = channelOf_.find(v); ch != channelOf_.end()) {
          Channel& c = channels_[ch->second];
          (p.dir == StreamDir::Out ? c.writers : c.readers).push_back({int(i), int(k)});
          if (c.bits != p.bits)
            fail(in.call, "stream '" + c.name + "' holds " + std::to_string(c.bits) +
                              "-bit words but " + sourceName(in.call->getCalledFunction()) +
                              " moves " + std::to_string(p.bits) + "-bit words");
          continue;
        }
        if (const auto* a = llvm::dyn_cast<llvm::Argument>(v)) {
          claimParameter(a, int(i));
          StreamPort rp = p;
          std::string src = sourceName(a);
          rp.sourceName = src.empty() ? p.sourceName : src;
          rp.name = uniqueStreamName(rp.sourceName);
          rp.argIndex = int(a->getArgNo());
          streamBind_[{i, k}] = rp.name;
          streamPorts_.push_back(rp);
          continue;
        }
        fail(in.call, "the stream passed as argument " + std::to_string(p.argIndex + 1) +
                          " of the call to " + sourceName(in.call->getCalledFunction()) +
                          " is neither declared in the dataflow region nor a parameter of it");
      }
      for (size_t k = 0; k < itf.memoryPorts.size(); ++k) {
        const MemoryBank& b = itf.memoryPorts[k];
        const llvm::Value* v = in.call->getArgOperand(unsigned(b.argIndex))->stripPointerCasts();
        if (const auto* a = llvm::dyn_cast<llvm::Argument>(v)) {
          claimParameter(a, int(i));
          MemoryBank rb = b;
          rb.argIndex = int(a->getArgNo());
          rb.name = uniqueBankName(b.name);
          memBind_[{i, k}] = rb.name;
          memoryPorts_.push_back(rb);
          continue;
        }
        if (const auto* al = llvm::dyn_cast<llvm::AllocaInst>(v)) {
          auto [it, fresh] = bufferOf_.try_emplace(al, buffers_.size());
          if (fresh) {
            Buffer buf;
            buf.object = al;
            buf.name = sourceName(al);
            if (buf.name.empty()) buf.name = "buffer" + std::to_string(buffers_.size());
            buf.loc = locationOf(al);
            if (auto bits = al->getAllocationSizeInBits(dl_)) buf.bytes = bits->getFixedValue() / 8;
            buffers_.push_back(buf);
          }
          Buffer& buf = buffers_[it->second];
          (b.written ? buf.writers : buf.readers).push_back({int(i), int(k)});
          continue;
        }
        fail(in.call, "argument " + std::to_string(b.argIndex + 1) + " of the call to " +
                          sourceName(in.call->getCalledFunction()) +
                          " points into an array part way; a process of a dataflow region takes "
                          "whole arrays (a parameter of the region or an array declared in it)");
      }
    }
  }

  void claimParameter(const llvm::Argument* a, int instance) {
    auto [it, fresh] = paramUser_.try_emplace(a, instance);
    if (!fresh && it->second != instance) {
      const Instance& first = instances_[size_t(it->second)];
      fail(instances_[size_t(instance)].call,
           "parameter '" + sourceName(a) + "' of the dataflow region " + sourceName(&fn_) +
               " is passed to two processes (" + first.name + " at " + first.loc + " and " +
               instances_[size_t(instance)].name +
               "); each array or stream parameter goes to one process");
    }
  }
  std::string uniqueStreamName(const std::string& src) {
    return names_.uniqueFamily(verilogIdentifier(src, "stream"), kStreamSuffixes);
  }
  std::string uniqueBankName(const std::string& want) {
    return names_.uniqueFamily(verilogIdentifier(want, "mem"), {"", "_addr", "_ce", "_we", "_wdata",
                                                                "_rdata", "_waddr", "_be", "_mem"});
  }

  // ---- the checks that need both ends ---------------------------------
  const StreamPort& streamPort(const Endpoint& e) const {
    return instances_[size_t(e.instance)].child->verilog.interface.streams[size_t(e.port)];
  }
  const MemoryBank& bankPort(const Endpoint& e) const {
    return instances_[size_t(e.instance)].child->verilog.interface.memoryPorts[size_t(e.port)];
  }
  const std::string& nameOf(const Endpoint& e) const { return instances_[size_t(e.instance)].name; }
  llvm::CallInst* callOf(const Endpoint& e) const { return instances_[size_t(e.instance)].call; }

  void check() {
    for (Channel& c : channels_) {
      const std::string what = "stream '" + c.name + "' (declared at " + c.loc + ")";
      if (c.writers.size() > 1)
        fail(callOf(c.writers[1]), what + " has a second writer, " + nameOf(c.writers[1]) +
                                       " (the first is " + nameOf(c.writers[0]) +
                                       "); a stream has one writer and one reader");
      if (c.readers.size() > 1)
        fail(callOf(c.readers[1]), what + " has a second reader, " + nameOf(c.readers[1]) +
                                       " (the first is " + nameOf(c.readers[0]) +
                                       "); a stream has one writer and one reader");
      if (c.writers.empty() && c.readers.empty()) fail(c.loc, what + " is passed to no process");
      if (c.writers.empty())
        fail(callOf(c.readers[0]), what + " is read by " + nameOf(c.readers[0]) +
                                       " but written by no process: the read would wait forever");
      if (c.readers.empty())
        fail(callOf(c.writers[0]),
             what + " is written by " + nameOf(c.writers[0]) + " but read by no process");
      const StreamPort& w = streamPort(c.writers[0]);
      const StreamPort& r = streamPort(c.readers[0]);
      if (w.count && r.count) {
        if (*r.count > *w.count)
          fail(callOf(c.readers[0]), nameOf(c.readers[0]) + " reads " + std::to_string(*r.count) +
                                         " elements of " + what + " but " + nameOf(c.writers[0]) +
                                         " writes " + std::to_string(*w.count) +
                                         ": the read past the end would wait forever");
        if (*w.count - *r.count > c.depth)
          fail(callOf(c.writers[0]),
               nameOf(c.writers[0]) + " writes " + std::to_string(*w.count) + " elements of " +
                   what + " but " + nameOf(c.readers[0]) + " reads " + std::to_string(*r.count) +
                   ": the " + std::to_string(*w.count - *r.count) +
                   " left over do not fit its depth of " + std::to_string(c.depth));
      }
    }
    for (Buffer& b : buffers_) {
      const std::string what = "array '" + b.name + "' (declared at " + b.loc + ")";
      if (b.writers.size() > 1)
        fail(callOf(b.writers[1]), what + " is written by two processes (" + nameOf(b.writers[0]) +
                                       " and " + nameOf(b.writers[1]) +
                                       "); an array handed between processes has one writer");
      if (b.readers.size() > 1)
        fail(callOf(b.readers[1]), what + " is read by two processes (" + nameOf(b.readers[0]) +
                                       " and " + nameOf(b.readers[1]) +
                                       "); an array handed between processes has one reader");
      if (b.writers.empty())
        fail(callOf(b.readers[0]), what + " is read by " + nameOf(b.readers[0]) +
                                       " but written by no process of the region");
      if (b.readers.empty())
        fail(callOf(b.writers[0]), what + " is written by " + nameOf(b.writers[0]) +
                                       " but read by no other process; declare it in " +
                                       nameOf(b.writers[0]) + " instead");
      if (b.readers[0].instance < b.writers[0].instance)
        fail(callOf(b.readers[0]), nameOf(b.readers[0]) + " reads " + what + " before " +
                                       nameOf(b.writers[0]) + " writes it (program order)");
      const MemoryBank& w = bankPort(b.writers[0]);
      const MemoryBank& r = bankPort(b.readers[0]);
      auto single = [&](const Endpoint& e) {
        const ModuleInterface& itf = instances_[size_t(e.instance)].child->verilog.interface;
        int n = 0;
        for (const MemoryBank& x : itf.memoryPorts)
          if (x.argIndex == bankPort(e).argIndex) ++n;
        return n == 1;
      };
      if (!single(b.writers[0]) || !single(b.readers[0]) || w.byteLanes || r.byteLanes ||
          w.dualPort || r.dualPort || w.width != r.width || w.stride != r.stride)
        fail(callOf(b.readers[0]),
             what + " is accessed as " + std::to_string(w.width) + "-bit words by " +
                 nameOf(b.writers[0]) + " and " + std::to_string(r.width) + "-bit words by " +
                 nameOf(b.readers[0]) +
                 "; an array handed between processes is one bank of one word type in both");
    }
  }

  // ---- the module -------------------------------------------------------
  std::string wires(const std::string& n) { return names_.unique(n); }

  void emit(VerilogModule& out) {
    std::ostringstream os, body;
    const size_t P = instances_.size();
    ModuleInterface& itf = out.interface;
    uint64_t regBits = 2 + 2 * P, memBits = 0;

    // Leaves (deadlock report) and the dbg_wait slices.
    std::vector<std::pair<size_t, size_t>> slice(P);  // (low leaf, leaves)
    for (size_t i = 0; i < P; ++i) {
      const ModuleInterface& ci = instances_[i].child->verilog.interface;
      slice[i] = {itf.leaves.size(), ci.leaves.size()};
      for (const LeafProcess& leaf : ci.leaves) {
        LeafProcess l;
        l.path = ci.leaves.size() == 1 &&
                         leaf.path == sourceName(instances_[i].call->getCalledFunction())
                     ? instances_[i].name
                     : instances_[i].name + "." + leaf.path;
        for (LeafWait w : leaf.waits) {
          if (w.portArg >= 0) {
            const llvm::Value* v =
                instances_[i].call->getArgOperand(unsigned(w.portArg))->stripPointerCasts();
            if (auto ch = channelOf_.find(v); ch != channelOf_.end()) {
              w.channel = channels_[ch->second].name;
              w.portArg = -1;
            } else if (const auto* a = llvm::dyn_cast<llvm::Argument>(v)) {
              w.channel = sourceName(a).empty() ? w.channel : sourceName(a);
              w.portArg = int(a->getArgNo());
            }
          }
          l.waits.push_back(w);
        }
        itf.leaves.push_back(l);
      }
    }
    const size_t L = itf.leaves.size();

    body << "  // ---- control: start every process, done when all are\n"
         << "  localparam [1:0] DF_IDLE = 2'd0, DF_RUN = 2'd1, DF_DONE = 2'd2;\n"
         << "  reg [1:0] df_state;\n  reg [" << P - 1 << ":0] df_started, df_finished;\n"
         << "  wire [" << P - 1 << ":0] df_go, df_done;\n"
         << "  assign done = (df_state == DF_DONE);\n  assign idle = (df_state == DF_IDLE);\n"
         << "`ifdef NAVION_PROFILE\n  assign profile_state = df_state;\n`endif\n";
    for (const RegionScalar& s : scalars_) {
      body << "  /* verilator lint_off UNUSEDSIGNAL */\n  reg " << verilogRange(s.width) << s.name
           << "_q;\n  /* verilator lint_on UNUSEDSIGNAL */\n";
      regBits += s.width;
    }
    // Which instances wait for which (arrays handed from a writer to a reader).
    std::vector<std::set<int>> after(P);
    for (const Buffer& b : buffers_)
      after[size_t(b.readers[0].instance)].insert(b.writers[0].instance);
    for (size_t i = 0; i < P; ++i) {
      body << "  assign df_go[" << i << "] = (df_state == DF_RUN) && !df_started[" << i << "]";
      for (int w : after[i]) body << " && df_finished[" << w << "]";
      body << ";  // " << instances_[i].name << "\n";
    }
    body << "  always @(posedge clk) begin\n    if (rst) begin\n      df_state <= DF_IDLE;\n"
         << "      df_started <= " << P << "'d0;\n      df_finished <= " << P << "'d0;\n"
         << "    end else begin\n      case (df_state)\n        DF_IDLE: if (start) begin\n";
    for (const RegionScalar& s : scalars_)
      body << "          " << s.name << "_q <= " << s.name << ";\n";
    body << "          df_started <= " << P << "'d0;\n          df_finished <= " << P << "'d0;\n"
         << "          df_state <= DF_RUN;\n        end\n"
         << "        DF_RUN: begin\n          df_started <= df_started | df_go;\n"
         << "          df_finished <= df_finished | df_done;\n"
         << "          if (&(df_finished | df_done)) df_state <= DF_DONE;\n        end\n"
         << "        DF_DONE: df_state <= DF_IDLE;\n        default: df_state <= DF_IDLE;\n"
         << "      endcase\n    end\n  end\n";

    // FIFOs.
    std::map<std::pair<size_t, size_t>, std::string> fifoSide;  // (instance, stream port) -> prefix
    for (const Channel& c : channels_) {
      const std::string n = wires("fifo_" + verilogIdentifier(c.name, "s"));
      for (const char* sfx :
           {"_in_valid", "_in_data", "_in_ready", "_out_valid", "_out_data", "_out_ready"})
        names_.reserve(n + sfx);
      body << "  // stream '" << c.name << "' (" << c.loc << "): " << c.depth << " x " << c.bits
           << " bits\n  wire " << n << "_in_valid, " << n << "_in_ready, " << n << "_out_valid, "
           << n << "_out_ready;\n  wire " << verilogRange(c.bits) << n << "_in_data, " << n
           << "_out_data;\n  navion_fifo #(.W(" << c.bits << "), .DEPTH(" << c.depth << ")) u_" << n
           << " (.clk(clk), .rst(rst), .in_valid(" << n << "_in_valid), .in_data(" << n
           << "_in_data), .in_ready(" << n << "_in_ready), .out_valid(" << n
           << "_out_valid), .out_data(" << n << "_out_data), .out_ready(" << n << "_out_ready));\n";
      fifoSide[{size_t(c.writers[0].instance), size_t(c.writers[0].port)}] = n + "_in";
      fifoSide[{size_t(c.readers[0].instance), size_t(c.readers[0].port)}] = n + "_out";
      stats_.fifos++;
      stats_.fifoBits += uint64_t(c.depth) * c.bits;
      const unsigned aw = c.depth > 1 ? unsigned(llvm::Log2_64_Ceil(c.depth)) : 1;
      regBits += uint64_t(c.depth) * c.bits + 3 * aw + 1;
    }

    // Buffers: one port, the writer's until it is done, then the reader's.
    std::map<std::pair<size_t, size_t>, std::string> bufSide;  // (instance, bank port) -> prefix
    for (const Buffer& b : buffers_) {
      const MemoryBank& wb = bankPort(b.writers[0]);
      const MemoryBank& rb = bankPort(b.readers[0]);
      const uint64_t depth = wb.stride ? b.bytes / wb.stride : 1;
      const std::string n = wires("buf_" + verilogIdentifier(b.name, "b"));
      const std::string w = n + "_w", r = n + "_r";
      for (const std::string& p : {w, r})
        for (const char* sfx : {"_addr", "_ce", "_we", "_wdata", "_rdata"}) names_.reserve(p + sfx);
      names_.reserve(n + "_mem");
      names_.reserve(n + "_rdata");
      const unsigned aw = std::max(wb.addrWidth, rb.addrWidth);
      body << "  // array '" << b.name << "' (" << b.loc << "): " << depth << " x " << wb.width
           << " bits, written by " << nameOf(b.writers[0]) << ", then read by "
           << nameOf(b.readers[0]) << "\n";
      body << "  reg " << verilogRange(wb.width) << n << "_mem [0:" << depth - 1 << "];\n";
      body << "  reg " << verilogRange(wb.width) << n << "_rdata;\n";
      for (const auto& [p, bank] : {std::pair<std::string, const MemoryBank*>{w, &wb}, {r, &rb}}) {
        body << "  /* verilator lint_off UNUSEDSIGNAL */\n  wire " << verilogRange(bank->addrWidth)
             << p << "_addr;\n  wire " << p << "_ce;\n  /* verilator lint_on UNUSEDSIGNAL */\n";
        if (bank->written)
          body << "  /* verilator lint_off UNUSEDSIGNAL */\n  wire " << p << "_we;\n  wire "
               << verilogRange(bank->width) << p
               << "_wdata;\n  /* verilator lint_on UNUSEDSIGNAL */\n";
      }
      const std::string sel = "df_finished[" + std::to_string(b.writers[0].instance) + "]";
      auto addrOf = [&](const std::string& p, const MemoryBank& bank) {
        std::string a = p + "_addr";
        if (bank.addrWidth < aw) a = "{" + std::to_string(aw - bank.addrWidth) + "'d0, " + a + "}";
        return a;
      };
      body << "  /* verilator lint_off UNUSEDSIGNAL */\n  wire " << verilogRange(aw) << n
           << "_addr = " << sel << " ? " << addrOf(r, rb) << " : " << addrOf(w, wb) << ";\n";
      body << "  /* verilator lint_on UNUSEDSIGNAL */\n  wire " << n << "_ce = " << sel << " ? "
           << r << "_ce : " << w << "_ce;\n";
      body << "  wire " << n << "_we = " << sel << " ? "
           << (rb.written ? r + "_we" : std::string("1'b0")) << " : " << w << "_we;\n";
      body << "  wire " << verilogRange(wb.width) << n << "_wdata = " << sel << " ? "
           << (rb.written ? r + "_wdata" : verilogLiteral(llvm::APInt(wb.width, 0))) << " : " << w
           << "_wdata;\n";
      const unsigned abits = depth > 1 ? unsigned(llvm::Log2_64_Ceil(depth)) : 0;
      const std::string at =
          abits ? n + "_addr[" + (abits > 1 ? std::to_string(abits - 1) + ":0]" : "0]") : "0";
      body << "  always @(posedge clk) begin\n    if (" << n << "_ce) begin\n      if (" << n
           << "_we) " << n << "_mem[" << at << "] <= " << n << "_wdata;\n      else " << n
           << "_rdata <= " << n << "_mem[" << at << "];\n    end\n  end\n";
      bufSide[{size_t(b.writers[0].instance), size_t(b.writers[0].port)}] = w;
      bufSide[{size_t(b.readers[0].instance), size_t(b.readers[0].port)}] = r;
      bufRdata_[w] = n + "_rdata";
      bufRdata_[r] = n + "_rdata";
      regBits += wb.width;
      memBits += depth * wb.width;
      stats_.bufferBits += depth * wb.width;
    }

    // Instances.
    for (size_t i = 0; i < P; ++i) {
      const Instance& in = instances_[i];
      const ModuleInterface& ci = in.child->verilog.interface;
      body << "  // " << in.name << " (" << in.loc << ")\n  " << ci.moduleName << " u_" << in.name
           << " (\n    .clk(clk), .rst(rst), .start(df_go[" << i << "]), .done(df_done[" << i
           << "]),\n    /* verilator lint_off PINCONNECTEMPTY */ .idle() /* verilator lint_on "
              "PINCONNECTEMPTY */";
      for (const ScalarPort& p : ci.scalars)
        body << ",\n    ." << p.name << "(" << scalarBind_.at({i, p.name}) << ")";
      for (size_t k = 0; k < ci.streams.size(); ++k) {
        const StreamPort& p = ci.streams[k];
        std::string to;
        if (auto f = fifoSide.find({i, k}); f != fifoSide.end())
          to = f->second;
        else
          to = streamBind_.at({i, k});
        body << ",\n    ." << p.name << "_data(" << to << "_data), ." << p.name << "_valid(" << to
             << "_valid), ." << p.name << "_ready(" << to << "_ready)";
      }
      for (size_t k = 0; k < ci.memoryPorts.size(); ++k) {
        const MemoryBank& b = ci.memoryPorts[k];
        std::string to;
        bool buffer = false;
        if (auto f = bufSide.find({i, k}); f != bufSide.end()) {
          to = f->second;
          buffer = true;
        } else {
          to = memBind_.at({i, k});
        }
        body << ",\n    ." << b.name << "_addr(" << to << "_addr), ." << b.name << "_ce(" << to
             << "_ce)";
        if (b.written && b.dualPort) body << ", ." << b.name << "_waddr(" << to << "_waddr)";
        if (b.written)
          body << ", ." << b.name << "_we(" << to << "_we), ." << b.name << "_wdata(" << to
               << "_wdata)";
        if (b.written && b.byteLanes) body << ", ." << b.name << "_be(" << to << "_be)";
        if (b.read)
          body << ", ." << b.name << "_rdata(" << (buffer ? bufRdata_.at(to) : to + "_rdata")
               << ")";
      }
      if (slice[i].second)
        body << "\n`ifdef VERILATOR\n    , .dbg_wait(dbg_wait["
             << 16 * (slice[i].first + slice[i].second) - 1 << ":" << 16 * slice[i].first
             << "])\n`endif";
      body << "\n  );\n";
    }

    // The header, now that the ports are known.
    os << "// " << o_.moduleName << ": dataflow region generated by rtl_gen from "
       << o_.sourceDescription << "\n// " << P << " processes, " << channels_.size() << " streams, "
       << buffers_.size() << " arrays handed between processes.\n"
       << "// Handshake: pulse start while idle; done is high for one cycle when every process "
          "is done.\n`default_nettype none\nmodule "
       << o_.moduleName << " (\n  input  wire clk,\n  input  wire rst,\n  input  wire start,\n"
       << "  output wire done,\n  output wire idle";
    for (const RegionScalar& s : scalars_) {
      os << ",\n  input  wire " << verilogRange(s.width) << s.name;
      itf.scalars.push_back({s.name, s.argIndex, s.width});
    }
    for (const MemoryBank& b : memoryPorts_) {
      os << ",\n  output wire " << verilogRange(b.addrWidth) << b.name << "_addr,\n  output wire "
         << b.name << "_ce";
      if (b.written && b.dualPort)
        os << ",\n  output wire " << verilogRange(b.addrWidth) << b.name << "_waddr";
      if (b.written)
        os << ",\n  output wire " << b.name << "_we,\n  output wire " << verilogRange(b.width)
           << b.name << "_wdata";
      if (b.written && b.byteLanes)
        os << ",\n  output wire " << verilogRange(unsigned(b.storeBytes)) << b.name << "_be";
      if (b.read) os << ",\n  input  wire " << verilogRange(b.width) << b.name << "_rdata";
      itf.memoryPorts.push_back(b);
    }
    for (const StreamPort& p : streamPorts_) {
      const bool inp = p.dir == StreamDir::In;
      os << ",\n  " << (inp ? "input  wire " : "output wire ") << verilogRange(p.bits) << p.name
         << "_data,\n  " << (inp ? "input  wire " : "output wire ") << p.name << "_valid,\n  "
         << (inp ? "output wire " : "input  wire ") << p.name << "_ready";
      itf.streams.push_back(p);
    }
    if (L) os << "\n`ifdef VERILATOR\n  , output wire [" << 16 * L - 1 << ":0] dbg_wait\n`endif";
    os << "\n`ifdef NAVION_PROFILE\n  , output wire [1:0] profile_state\n`endif\n);\n";
    os << body.str() << "endmodule\n`default_nettype wire\n";

    // The processes' modules, libraries and figures are added by addSubmodules (hierarchy.h).
    out.text = os.str();
    if (!channels_.empty()) out.libraryModules = {"navion_fifo"};
    itf.states = 3;
    out.stats.states = 3;
    out.stats.registerBits = regBits;
    out.stats.memoryBits = memBits;
    stats_.processes = int(P);
  }

  llvm::Function& fn_;
  const std::vector<KernelResult>& children_;
  const EmitOptions& o_;
  const llvm::DataLayout& dl_;
  NameTable names_;
  std::vector<Instance> instances_;
  std::vector<Channel> channels_;
  std::vector<Buffer> buffers_;
  std::map<const llvm::Value*, size_t> channelOf_;
  std::map<const llvm::AllocaInst*, size_t> bufferOf_;
  std::map<const llvm::Argument*, size_t> scalarOf_;
  std::map<const llvm::Argument*, int> paramUser_;
  std::vector<RegionScalar> scalars_;
  std::vector<MemoryBank> memoryPorts_;
  std::vector<StreamPort> streamPorts_;
  std::map<std::pair<size_t, std::string>, std::string> scalarBind_;
  std::map<std::pair<size_t, size_t>, std::string> streamBind_, memBind_;
  std::map<std::string, std::string> bufRdata_;
  RegionStats stats_;
};

}  // namespace

VerilogModule emitDataflowRegion(llvm::Function& region, const std::vector<KernelResult>& children,
                                 const EmitOptions& options, RegionStats* stats) {
  return RegionEmitter(region, children, options).run(stats);
}

}  // namespace rtlgen
