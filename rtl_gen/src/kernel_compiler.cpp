#include "kernel_compiler.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <llvm/ADT/SmallString.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Verifier.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/raw_ostream.h>

#include "array_partition.h"
#include "diagnostics.h"
#include "fp_lowering.h"
#include "div_by_constant.h"
#include "dead_bit_uses.h"
#include "legality.h"
#include "loop_flatten.h"
#include "memory_sharing.h"
#include "mul_by_constant.h"
#include "pass_pipeline.h"

namespace rtlgen {

std::string libraryDir() { return NAVION_RTL_LIB_DIR; }

KernelResult compileModule(llvm::Module& module, const KernelOptions& options) {
  KernelResult r;
  encodePartitionMarkers(module);
  encodeFlattenMarkers(module);
  llvm::Function* top = prepareForInlining(module, options.top);
  runPipeline(module, kPassPipeline);
  if (partitionArrays(*top) > 0) runPipeline(module, "function(sroa,instcombine,simplifycfg<no-switch-to-lookup>,adce)");
  if (const char* dump = std::getenv("RTL_GEN_DUMP_IR")) {
    std::error_code ec;
    llvm::raw_fd_ostream os(dump, ec);
    if (!ec) top->print(os);
  }
  checkSynthesizable(*top);
  lowerFloatingPoint(*top);
  r.memories = lowerMemories(*top);
  markDualPorts(r.memories, options.dualPorts, options.top);
  runPipeline(module, kCleanupPipeline);
  // instcombine may move the bitcasts of double parameters and return values
  // through phis and selects (a phi of doubles again): lower what it made.
  lowerFloatingPoint(*top);
  lowerDivisionsByPowersOfTwo(*top);
  if (options.lowerConstantMultiplies) lowerMultipliesByConstants(*top);
  r.flattened = flattenLoops(*top);
  for (const FlattenNote& n : r.flattened) llvm::errs() << flattenNoteText(n) << "\n";
  bypassDeadBitUses(*top);
  if (options.shareMemories) shareLocalMemories(*top, r.memories);
  std::string verifyErrors;
  llvm::raw_string_ostream vs(verifyErrors);
  if (llvm::verifyFunction(*top, &vs)) {
    throw CompileError(locationOf(top) + ": error: internal: the lowered IR of " + options.top + " is invalid: " + vs.str());
  }
  {
    llvm::raw_string_ostream os(r.optimizedIr);
    top->print(os);
  }
  r.cdfg = buildCdfg(*top);
  r.schedule = scheduleCdfg(r.cdfg, options.delay);
  r.schedule.loops = pipelineLoops(r.cdfg, r.memories, options.delay, r.schedule);
  for (const LoopPipeline& loop : r.schedule.loops) llvm::errs() << loopNote(loop) << "\n";
  r.qor = analyzeQor(r.cdfg, r.schedule);
  EmitOptions eo;
  eo.shareUnits = options.shareUnits;
  eo.shareRegisters = options.shareRegisters;
  eo.moduleName = options.name;
  std::string srcs;
  for (const std::string& s : options.sources) {
    std::string base = s.substr(s.find_last_of('/') + 1);
    srcs += (srcs.empty() ? "" : ", ") + base;
  }
  eo.sourceDescription = (srcs.empty() ? std::string("IR") : srcs) + " (top " + options.top + ")";
  r.verilog = emitVerilog(r.cdfg, r.schedule, r.memories, options.delay, eo);
  r.signature = cppSignature(*top, options.sources);
  r.wrapper = emitWrapper(r.signature, r.verilog.interface);
  return r;
}

KernelResult compileKernel(const FrontendOptions& frontend, const KernelOptions& options, llvm::LLVMContext& context) {
  std::unique_ptr<llvm::Module> m = compileToIr(frontend, context);
  return compileModule(*m, options);
}

namespace {
std::string jsonString(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (static_cast<unsigned char>(c) < 0x20) continue;
    o += c;
  }
  return o + "\"";
}

void writeIfChanged(const std::string& path, const std::string& text) {
  std::ifstream in(path);
  if (in) {
    std::stringstream ss;
    ss << in.rdbuf();
    if (ss.str() == text) return;
  }
  std::ofstream out(path);
  if (!out) throw CompileError("rtl_gen: error: cannot write " + path);
  out << text;
}
}  // namespace

void writeOutputs(const KernelResult& r, const KernelOptions& options, const std::string& dir) {
  llvm::sys::fs::create_directories(dir);
  llvm::SmallString<256> absDir(dir);
  llvm::sys::fs::make_absolute(absDir);
  const std::string stem = std::string(absDir.str()) + "/" + options.name;
  writeIfChanged(stem + ".v", r.verilog.text);
  std::string filelist;
  for (const std::string& lib : r.verilog.libraryModules) filelist += libraryDir() + "/" + lib + ".v\n";
  filelist += stem + ".v\n";
  writeIfChanged(stem + ".f", filelist);
  writeIfChanged(stem + "_rtl.h", r.wrapper.header);
  writeIfChanged(stem + "_rtl.cpp", r.wrapper.source);
  const ModuleStats& s = r.verilog.stats;
  std::ostringstream js;
  js << "{\n  \"module\": \"" << options.name << "\",\n  \"top\": \"" << options.top << "\",\n"
     << "  \"clock_ns\": " << options.delay.clockNs << ",\n  \"states\": " << s.states << ",\n"
     << "  \"register_bits\": " << s.registerBits << ",\n  \"memory_bits\": " << s.memoryBits << ",\n"
     << "  \"multipliers\": " << s.multipliers << ",\n  \"dividers\": " << s.dividers << ",\n"
     << "  \"fp64_units\": " << s.fp64Units << ",\n  \"fp64_operations\": " << s.fp64Operations << ",\n"
     << "  \"critical_path_ns\": " << s.criticalPathNs << ",\n  \"memories\": [";
  for (size_t i = 0; i < r.memories.banks.size(); ++i) {
    const MemoryBank& b = r.memories.banks[i];
    js << (i ? "," : "") << "\n    {\"name\": \"" << b.name << "\", \"kind\": \""
       << (b.kind == MemoryKind::Port ? "port" : b.kind == MemoryKind::Rom ? "rom" : "ram") << "\", \"width\": " << b.width
       << ", \"depth\": " << b.depth << "}";
  }
  js << "\n  ],\n  \"loops\": [";
  for (size_t i = 0; i < r.schedule.loops.size(); ++i) {
    const LoopPipeline& l = r.schedule.loops[i];
    std::string where = l.location, line = "0";
    if (size_t c = where.find_last_of(':'); c != std::string::npos) line = where.substr(c + 1);
    js << (i ? "," : "") << "\n    {\"name\": " << jsonString(l.name) << ", \"location\": " << jsonString(where)
       << ", \"line\": " << line << ", \"ii_requested\": " << l.iiRequested << ", \"ii_achieved\": " << l.iiAchieved
       << ", \"pipelined\": " << (l.iiAchieved > 0 ? "true" : "false") << ", \"res_mii\": " << l.resMII
       << ", \"rec_mii\": " << l.recMII << ", \"depth\": " << l.depth << ", \"trip_count\": "
       << (l.tripCount >= 0 ? std::to_string(l.tripCount) : std::string("null")) << ", \"reason\": " << jsonString(l.reason)
       << "}";
  }
  js << "\n  ],\n  \"flatten\": [";
  for (size_t i = 0; i < r.flattened.size(); ++i) {
    const FlattenNote& n = r.flattened[i];
    js << (i ? "," : "") << "\n    {\"name\": " << jsonString(n.name) << ", \"location\": " << jsonString(n.location)
       << ", \"flattened\": " << (n.flattened ? "true" : "false") << ", \"inner_trip_count\": " << n.innerTripCount
       << ", \"reason\": " << jsonString(n.reason) << "}";
  }
  js << "\n  ]\n}\n";
  writeIfChanged(stem + ".stats.json", js.str());
}

}  // namespace rtlgen
