#include "pass_registry.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <set>

#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/Format.h>
#include <llvm/Support/raw_ostream.h>

#include "array_partition.h"
#include "dead_bit_uses.h"
#include "div_by_constant.h"
#include "fp_lowering.h"
#include "hierarchy.h"
#include "legality.h"
#include "loop_flatten.h"
#include "memory_sharing.h"
#include "mul_by_constant.h"
#include "pass_pipeline.h"
#include "stream_ports.h"

namespace rtlgen {

namespace {

// The pipeline array-partition's cleanup runs when it split an array.
constexpr char kPartitionCleanupPipeline[] =
    "function(sroa,instcombine,simplifycfg<no-switch-to-lookup>,adce)";

const char* kindName(MemoryKind k) {
  return k == MemoryKind::Port ? "port" : k == MemoryKind::Rom ? "rom" : "ram";
}

void printMemories(const CompileState& s, llvm::raw_ostream& os) {
  os << "memories: " << s.result.memories.banks.size() << " banks, "
     << s.result.memories.totalBits() << " on-chip bits\n";
  for (const MemoryBank& b : s.result.memories.banks) {
    os << "  bank " << b.id << " " << b.name << " (" << b.sourceName << "): " << kindName(b.kind)
       << " " << b.width << " x " << b.depth << (b.read ? " read" : "")
       << (b.written ? " written" : "") << (b.byteLanes ? " byte-lanes" : "")
       << (b.dualPort ? " dual-port" : "") << "\n";
  }
}

void printStreams(const CompileState& s, llvm::raw_ostream& os) {
  os << "streams: " << s.result.streams.size() << "\n";
  for (const StreamPort& p : s.result.streams) {
    os << "  " << p.sourceName << " (parameter " << p.argIndex + 1
       << "): " << (p.dir == StreamDir::In ? "read" : "written") << ", " << p.bits << " bits, "
       << (p.count ? std::to_string(*p.count) : std::string("?")) << " elements per call, first at "
       << p.location << "\n";
  }
}

void printCdfg(const CompileState& s, llvm::raw_ostream& os) {
  const Cdfg& g = s.result.cdfg;
  os << "cdfg: " << g.blocks.size() << " blocks, " << g.opCount() << " ops\n";
  for (size_t b = 0; b < g.blocks.size(); ++b) {
    const CdfgBlock& blk = g.blocks[b];
    os << "  block " << b << " %" << blk.bb->getName() << ": " << blk.phis.size() << " phis, "
       << blk.ops.size() << " ops, successors [";
    for (size_t i = 0; i < blk.successors.size(); ++i) os << (i ? " " : "") << blk.successors[i];
    os << "]\n";
    for (size_t i = 0; i < blk.ops.size(); ++i) {
      const CdfgOp& op = blk.ops[i];
      os << "    op " << i << " " << opKindName(op.kind) << " i" << op.width
         << (op.isSigned ? " signed" : "");
      if (op.bank >= 0) os << " bank " << op.bank;
      if (!op.deps.empty()) {
        os << " deps [";
        for (size_t d = 0; d < op.deps.size(); ++d) os << (d ? " " : "") << op.deps[d];
        os << "]";
      }
      os << "\n";
    }
  }
}

void printSchedule(const CompileState& s, llvm::raw_ostream& os) {
  const Schedule& sc = s.result.schedule;
  os << "schedule: " << sc.totalStates() << " states, critical path "
     << llvm::format("%.3f", sc.criticalPathNs) << " ns\n";
  for (size_t b = 0; b < sc.blocks.size(); ++b) {
    const BlockSchedule& bs = sc.blocks[b];
    os << "  block " << b << " %" << s.result.cdfg.blocks[b].bb->getName() << ": " << bs.numStates
       << " states";
    if (bs.initiationInterval > 0) os << ", II " << bs.initiationInterval;
    os << "\n";
    for (size_t i = 0; i < bs.ops.size(); ++i) {
      const OpSchedule& o = bs.ops[i];
      os << "    op " << i << " " << opKindName(s.result.cdfg.blocks[b].ops[i].kind) << ": state "
         << o.state;
      if (o.endState != o.state) os << " -> " << o.endState;
      os << " at " << llvm::format("%.3f", o.startNs) << " ns\n";
    }
  }
}

void printLoops(const CompileState& s, llvm::raw_ostream& os) {
  os << "loop pipelines: " << s.result.schedule.loops.size() << "\n";
  os << "  name                 location              II req  II  resMII  recMII  depth  trip  "
        "reason\n";
  for (const LoopPipeline& l : s.result.schedule.loops) {
    os << "  " << llvm::left_justify(l.name.empty() ? "-" : l.name, 20) << " "
       << llvm::left_justify(l.location, 20) << " "
       << llvm::right_justify(std::to_string(l.iiRequested), 6) << " "
       << llvm::right_justify(std::to_string(l.iiAchieved), 3) << " "
       << llvm::right_justify(std::to_string(l.resMII), 7) << " "
       << llvm::right_justify(std::to_string(l.recMII), 7) << " "
       << llvm::right_justify(std::to_string(l.depth), 6) << " "
       << llvm::right_justify(l.tripCount >= 0 ? std::to_string(l.tripCount) : std::string("?"), 5)
       << "  " << l.reason << "\n";
  }
}

std::string cycles(const std::optional<uint64_t>& c) {
  return c ? std::to_string(*c) : std::string("?");
}

void printQor(const CompileState& s, llvm::raw_ostream& os) {
  const QorData& q = s.result.qor;
  os << "qor: " << q.fsmStates << " FSM states, straight path " << q.straightPathStates
     << " states, cycles " << cycles(q.scheduledCycles) << " (min " << cycles(q.scheduledMinCycles)
     << ", max " << cycles(q.scheduledMaxCycles) << "), " << q.memoryReads << " memory reads, "
     << q.memoryWrites << " writes\n";
  for (const QorLoop& l : q.loops) {
    os << "  loop " << l.name << " (" << l.location << ") depth " << l.depth << ", " << l.blocks
       << " blocks, trip " << (l.tripCount ? std::to_string(l.tripCount) : std::string("?"))
       << ", II " << l.initiationInterval << (l.pipelined ? " pipelined" : "") << ", cycles "
       << cycles(l.cycles) << "\n";
  }
  for (const QorOperator& op : q.operators)
    os << "  operator " << op.kind << " i" << op.width << " x " << op.count << "\n";
}

void printVerilog(const CompileState& s, llvm::raw_ostream& os) {
  const ModuleStats& st = s.result.verilog.stats;
  os << "verilog: " << st.states << " states, " << st.registerBits << " register bits, "
     << st.memoryBits << " memory bits, " << st.multipliers << " multipliers, " << st.dividers
     << " dividers, " << st.fp64Units << " fp64 units\n"
     << s.result.verilog.text;
}

void printFsm(const CompileState& s, llvm::raw_ostream& os) {
  const FsmPlan& f = s.fsm;
  os << "fsm: " << f.numStates << " states in a " << f.stateWidth << "-bit register, "
     << f.pipes.size() << " pipelined loops, " << f.nodeCount() << " nodes\n";
  for (size_t b = 0; b < f.firstState.size(); ++b) {
    os << "  block " << b << ": states " << f.firstState[b] << ".."
       << f.firstState[b] + f.blockStates[b] - 1;
    if (f.blockLoop[b] >= 0)
      os << " (pipelined loop " << f.pipes[size_t(f.blockLoop[b])]->name << ")";
    os << "\n";
  }
}

void printRegisters(const CompileState& s, llvm::raw_ostream& os) {
  const RegisterPlan& r = s.registers;
  os << "registers: " << r.needsReg.size() << " values held, " << r.registerCount()
     << " registers, " << r.registerBits() << " bits, " << r.shared.size() << " shared\n";
  for (const auto& [key, regs] : r.pools)
    os << "  pool i" << key.first << (key.second ? " phis" : " values") << ": " << regs.size()
       << " registers\n";
}

void printSignature(const CompileState& s, llvm::raw_ostream& os) {
  const CppSignature& sig = s.result.signature;
  os << "signature: " << sig.returnType << " " << sig.name << "(";
  for (size_t i = 0; i < sig.params.size(); ++i)
    os << (i ? ", " : "") << sig.params[i].type << " " << sig.params[i].name;
  os << ")\n";
  for (const std::string& inc : sig.includes) os << "  " << inc << "\n";
}

void printWrapper(const CompileState& s, llvm::raw_ostream& os) {
  os << "// " << s.options->name << "_rtl.h\n"
     << s.result.wrapper.header << "// " << s.options->name << "_rtl.cpp\n"
     << s.result.wrapper.source;
}

void printFlatten(const CompileState& s, llvm::raw_ostream& os) {
  for (const FlattenNote& n : s.result.flattened) os << "; " << flattenNoteText(n) << "\n";
}

// The registry: every pass, in the order of the default pipeline. A new pass
// is one entry here and one name in kDefaultPipeline (and a test directory
// rtl_gen/tests/passes/<name>/, which rtl_gen_pass_registry_test requires).
const std::vector<Pass>& registry() {
  static const std::vector<Pass> passes = {
      {"partition-markers",
       "NAVION_ARRAY_PARTITION marker calls -> navion.array_partition annotations",
       {kFactLlvmIr},
       {},
       true,
       [](CompileState& s) { encodePartitionMarkers(*s.module); },
       nullptr},
      {"flatten-markers",
       "NAVION_FLATTEN marker calls -> llvm.loop.navion.flatten on the next loop",
       {kFactLlvmIr},
       {},
       true,
       [](CompileState& s) { encodeFlattenMarkers(*s.module); },
       nullptr},
      {"inlining-prep",
       "find the top, check its call graph, mark every other function always_inline",
       {kFactLlvmIr},
       {kFactTop},
       true,
       [](CompileState& s) { s.top = prepareForInlining(*s.module, s.options->top); },
       nullptr},
      {"llvm-pipeline",
       "the LLVM pass list: inlining, SROA, loop canonicalization, forced unrolling "
       "(kPassPipeline)",
       {kFactTop},
       {},
       true,
       [](CompileState& s) { runPipeline(*s.module, kPassPipeline); },
       nullptr},
      {"array-partition",
       "split arrays marked NAVION_ARRAY_PARTITION into banks",
       {kFactTop},
       {},
       true,
       [](CompileState& s) { s.partitionedArrays = partitionArrays(*s.top); },
       nullptr},
      {"partition-cleanup",
       "sroa, instcombine, simplifycfg, adce when array-partition split an array",
       {kFactTop},
       {},
       true,
       [](CompileState& s) {
         if (s.partitionedArrays > 0) runPipeline(*s.module, kPartitionCleanupPipeline);
         if (const char* dump = std::getenv("RTL_GEN_DUMP_IR")) {
           std::error_code ec;
           llvm::raw_fd_ostream os(dump, ec);
           if (!ec) s.top->print(os);
         }
       },
       nullptr},
      {"legality",
       "every operation left in the top is one rtl_gen can schedule",
       {kFactTop},
       {},
       true,
       [](CompileState& s) { checkSynthesizable(*s.top); },
       nullptr},
      {"fp-lowering",
       "double arithmetic -> calls of the binary64 operator library",
       {kFactTop},
       {},
       true,
       [](CompileState& s) { lowerFloatingPoint(*s.top); },
       nullptr},
      {"memory-lowering",
       "arrays and pointer parameters -> memory banks with load/store intrinsics",
       {kFactTop},
       {kFactMemories},
       true,
       [](CompileState& s) {
         CalleePorts callees;
         for (const KernelResult& c : s.result.children)
           callees[c.function] = c.verilog.interface.memoryPorts;
         s.result.memories = lowerMemories(*s.top, callees, s.options->maxMemoryBits);
       },
       printMemories},
      {"dual-port",
       "give the --dual-port memory ports a read and a separate write port",
       {kFactMemories},
       {},
       false,
       [](CompileState& s) {
         markDualPorts(s.result.memories, s.options->dualPorts, s.options->top);
       },
       printMemories},
      {"llvm-cleanup",
       "instcombine, adce, simplifycfg, dce after memory lowering (kCleanupPipeline)",
       {kFactTop},
       {},
       true,
       [](CompileState& s) { runPipeline(*s.module, kCleanupPipeline); },
       nullptr},
      {"div-by-constant",
       "divisions and remainders by constants -> shifts and masks (powers of two), "
       "multiply-high (others)",
       {kFactTop},
       {},
       true,
       [](CompileState& s) {
         lowerDivisionsByPowersOfTwo(*s.top);
         lowerDivisionsByConstants(*s.top);
       },
       nullptr},
      {"mul-by-constant",
       "multiplies by constants -> shifts and adds (not with --keep-const-mul)",
       {kFactTop},
       {},
       true,
       [](CompileState& s) {
         if (s.options->lowerConstantMultiplies) lowerMultipliesByConstants(*s.top);
       },
       nullptr},
      {"loop-flatten",
       "flatten the loop nests marked NAVION_FLATTEN into one loop",
       {kFactTop},
       {},
       true,
       [](CompileState& s) {
         s.result.flattened = flattenLoops(*s.top);
         for (const FlattenNote& n : s.result.flattened) llvm::errs() << flattenNoteText(n) << "\n";
       },
       printFlatten},
      {"dead-bit-uses",
       "uses of or/xor/add that read only bits one operand leaves zero read the other",
       {kFactTop},
       {},
       true,
       [](CompileState& s) { bypassDeadBitUses(*s.top); },
       nullptr},
      {"memory-sharing",
       "local RAMs of arrays never live at once share one (not with --no-share-memories)",
       {kFactMemories},
       {},
       true,
       [](CompileState& s) {
         if (s.options->shareMemories) shareLocalMemories(*s.top, s.result.memories);
       },
       printMemories},
      {"verify",
       "verify the lowered IR and keep its text (--emit-ir)",
       {kFactTop},
       {kFactVerified},
       true,
       [](CompileState& s) {
         std::string verifyErrors;
         llvm::raw_string_ostream vs(verifyErrors);
         if (llvm::verifyFunction(*s.top, &vs)) {
           throw CompileError(locationOf(s.top) + ": error: internal: the lowered IR of " +
                              s.options->top + " is invalid: " + vs.str());
         }
         s.result.optimizedIr.clear();
         llvm::raw_string_ostream os(s.result.optimizedIr);
         s.top->print(os);
       },
       nullptr},
      {"stream-ports",
       "the top's navion::stream parameters: direction, width, elements per call",
       {kFactTop, kFactMemories},
       {kFactStreams},
       false,
       [](CompileState& s) { s.result.streams = findStreamPorts(*s.top); },
       printStreams},
      {"cdfg",
       "build the control/data-flow graph of the lowered top",
       {kFactMemories, kFactVerified},
       {kFactCdfg},
       false,
       [](CompileState& s) { s.result.cdfg = buildCdfg(*s.top); },
       printCdfg},
      {"schedule",
       "list-schedule every block into FSM states with operator chaining",
       {kFactCdfg},
       {kFactSchedule},
       false,
       [](CompileState& s) { s.result.schedule = scheduleCdfg(s.result.cdfg, s.options->delay); },
       printSchedule},
      {"loop-pipelining",
       "modulo-schedule the loops with a pipeline request (NAVION_PIPELINE)",
       {kFactCdfg, kFactMemories, kFactSchedule},
       {kFactLoops},
       false,
       [](CompileState& s) {
         s.result.schedule.loops =
             pipelineLoops(s.result.cdfg, s.result.memories, s.options->delay, s.result.schedule);
         for (const LoopPipeline& loop : s.result.schedule.loops)
           llvm::errs() << loopNote(loop) << "\n";
       },
       printLoops},
      {"qor-analysis",
       "latency, loops and operators of the schedule for the report",
       {kFactCdfg, kFactSchedule},
       {kFactQor},
       false,
       [](CompileState& s) { s.result.qor = analyzeQor(s.result.cdfg, s.result.schedule); },
       printQor},
      {"fsm",
       "the FSM structure: states per block, pipelined loops as nodes, the state encoding",
       {kFactCdfg, kFactSchedule},
       {kFactFsm},
       false,
       [](CompileState& s) { s.fsm = buildFsm(s.result.cdfg, s.result.schedule); },
       printFsm},
      {"register-sharing",
       "which values need registers, and registers shared by values never live at once",
       {kFactCdfg, kFactSchedule, kFactFsm},
       {kFactRegisters},
       false,
       [](CompileState& s) {
         s.registers =
             planRegisters(s.result.cdfg, s.result.schedule, s.fsm, s.options->shareRegisters);
       },
       printRegisters},
      {"verilog",
       "print the Verilog module: FSM, datapath, unit binding, the register plan",
       {kFactCdfg, kFactMemories, kFactSchedule, kFactFsm, kFactRegisters},
       {kFactVerilog},
       false,
       [](CompileState& s) {
         const KernelOptions& o = *s.options;
         EmitOptions eo;
         eo.shareUnits = o.shareUnits;
         eo.shareRegisters = o.shareRegisters;
         eo.moduleName = o.name;
         eo.streams = s.result.streams;
         eo.processName = o.processName;
         eo.waitPort = o.process;
         eo.gateSubmoduleClocks = o.gateSubmoduleClocks;
         std::string srcs;
         for (const std::string& src : o.sources) {
           std::string base = src.substr(src.find_last_of('/') + 1);
           srcs += (srcs.empty() ? "" : ", ") + base;
         }
         eo.sourceDescription = (srcs.empty() ? std::string("IR") : srcs) + " (top " + o.top + ")";
         for (const KernelResult& c : s.result.children)
           eo.submodules.push_back({c.function, &c.verilog.interface});
         s.result.verilog = emitVerilog(s.result.cdfg, s.result.schedule, s.result.memories,
                                        o.delay, s.fsm, s.registers, eo);
         addSubmodules(s.result.verilog, s.result.children);
       },
       printVerilog},
      {"dataflow-region",
       "a NAVION_DATAFLOW top: its processes, FIFOs and handed arrays as one structural module",
       {kFactTop},
       {kFactVerilog, kFactQor},
       false,
       [](CompileState& s) {
         const KernelOptions& o = *s.options;
         EmitOptions eo;
         eo.moduleName = o.name;
         eo.processName = o.processName;
         eo.sourceDescription = "top " + o.top;
         s.result.verilog =
             emitDataflowRegion(*s.top, s.result.children, eo, &s.result.regionStats);
         addSubmodules(s.result.verilog, s.result.children);
         s.result.qor.fsmStates = s.result.verilog.interface.states;
       },
       printVerilog},
      {"signature",
       "the top's C++ signature from its mangled name and debug info",
       {kFactTop},
       {kFactSignature},
       false,
       [](CompileState& s) { s.result.signature = cppSignature(*s.top, s.options->sources); },
       printSignature},
      {"wrapper",
       "emit the Verilator wrapper <name>_rtl.h / <name>_rtl.cpp",
       {kFactSignature, kFactVerilog},
       {kFactWrapper},
       false,
       [](CompileState& s) {
         s.result.wrapper = emitWrapper(s.result.signature, s.result.verilog.interface);
       },
       printWrapper},
  };
  return passes;
}

// The default pipeline. fp-lowering runs again after llvm-cleanup:
// instcombine may move the bitcasts of double parameters and return values
// through phis and selects (a phi of doubles again).
const std::vector<std::string> kDefaultPipeline = {
    "partition-markers", "flatten-markers",
    "inlining-prep",     "llvm-pipeline",
    "array-partition",   "partition-cleanup",
    "legality",          "fp-lowering",
    "memory-lowering",   "dual-port",
    "llvm-cleanup",      "fp-lowering",
    "div-by-constant",   "mul-by-constant",
    "loop-flatten",      "dead-bit-uses",
    "memory-sharing",    "verify",
    "stream-ports",      "cdfg",
    "schedule",          "loop-pipelining",
    "qor-analysis",      "fsm",
    "register-sharing",  "verilog",
    "signature",         "wrapper",
};

// A NAVION_DATAFLOW top: the processes are compiled on their own first
// (kernel_compiler.cpp), the region itself is structure only.
const std::vector<std::string> kDataflowPipeline = {
    "partition-markers", "flatten-markers", "inlining-prep", "llvm-pipeline",
    "dataflow-region",   "signature",       "wrapper",
};

// The first registered pass establishing `fact`, for the error message.
const char* providerOf(const std::string& fact) {
  for (const Pass& p : registry())
    for (const std::string& g : p.gives)
      if (g == fact) return p.name;
  return nullptr;
}

}  // namespace

CompileState initialState(llvm::Module& module, const KernelOptions& options) {
  CompileState s;
  s.module = &module;
  s.options = &options;
  s.facts.insert(kFactLlvmIr);
  return s;
}

const std::vector<Pass>& passRegistry() { return registry(); }

const Pass* findPass(const std::string& name) {
  for (const Pass& p : registry())
    if (name == p.name) return &p;
  return nullptr;
}

const std::vector<std::string>& defaultPipeline() { return kDefaultPipeline; }
const std::vector<std::string>& dataflowPipeline() { return kDataflowPipeline; }

std::vector<std::string> parsePassList(const std::string& list) {
  std::vector<std::string> names;
  const std::string text = list + ",";
  for (size_t at = 0, next; (next = text.find(',', at)) != std::string::npos; at = next + 1) {
    if (next == at) continue;
    std::string name = text.substr(at, next - at);
    if (!findPass(name))
      throw PipelineError("rtl_gen: error: --passes: unknown pass '" + name +
                          "' (rtl_gen --list-passes names them)");
    names.push_back(name);
  }
  if (names.empty()) throw PipelineError("rtl_gen: error: --passes: the list is empty");
  return names;
}

void runPass(const Pass& pass, CompileState& state) {
  for (const std::string& fact : pass.needs) {
    if (state.has(fact)) continue;
    const char* by = providerOf(fact);
    throw PipelineError("rtl_gen: error: pass '" + std::string(pass.name) + "' requires '" + fact +
                        "', which no earlier pass established" +
                        (by ? " (run '" + std::string(by) + "' before it)" : ""));
  }
  pass.run(state);
  state.facts.insert(pass.gives.begin(), pass.gives.end());
}

void printAfterPass(const Pass& pass, const CompileState& state, llvm::raw_ostream& os) {
  os << "; *** rtl_gen: after " << pass.name << " ***\n";
  if (pass.print) pass.print(state, os);
  if (pass.transformsIr) {
    if (state.top)
      state.top->print(os);
    else
      state.module->print(os, nullptr);
  }
}

void runPasses(CompileState& state, const std::vector<std::string>& names,
               const PassRunOptions& options) {
  llvm::raw_ostream& out = options.out ? *options.out : llvm::outs();
  for (const std::string& name : names) {
    const Pass* pass = findPass(name);
    if (!pass) throw PipelineError("rtl_gen: error: unknown pass '" + name + "'");
    const auto started = std::chrono::steady_clock::now();
    runPass(*pass, state);
    if (options.timePasses) {
      const std::chrono::duration<double> t = std::chrono::steady_clock::now() - started;
      llvm::errs() << llvm::format("rtl_gen: time %-40s %-20s %8.3f s\n",
                                   state.options->name.c_str(), name.c_str(), t.count());
    }
    for (const std::string& p : options.printAfter) {
      if (p == "all" || p == name) {
        printAfterPass(*pass, state, out);
        break;
      }
    }
  }
  out.flush();
}

void listPasses(llvm::raw_ostream& os) {
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
    return s.empty() ? std::string("-") : s;
  };
  os << llvm::left_justify("pass", 18) << " " << llvm::left_justify("needs", 32) << " "
     << llvm::left_justify("gives", 16) << " what it does\n";
  for (const Pass& p : registry()) {
    os << llvm::left_justify(p.name, 18) << " " << llvm::left_justify(join(p.needs), 32) << " "
       << llvm::left_justify(join(p.gives), 16) << " " << p.description << "\n";
  }
  os << "default pipeline: ";
  for (size_t i = 0; i < kDefaultPipeline.size(); ++i) os << (i ? "," : "") << kDefaultPipeline[i];
  os << "\n";
}

}  // namespace rtlgen
