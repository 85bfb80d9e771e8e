#include "kernel_compiler.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <llvm/ADT/SmallString.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/raw_ostream.h>

#include "diagnostics.h"
#include "pass_registry.h"

namespace rtlgen {

std::string libraryDir() { return NAVION_RTL_LIB_DIR; }

KernelResult compileModule(llvm::Module& module, const KernelOptions& options, const PassRunOptions& run) {
  CompileState state = initialState(module, options);
  runPasses(state, options.passes.empty() ? defaultPipeline() : options.passes, run);
  state.result.facts = state.facts;
  return std::move(state.result);
}

KernelResult compileKernel(const FrontendOptions& frontend, const KernelOptions& options, llvm::LLVMContext& context,
                           const PassRunOptions& run) {
  std::unique_ptr<llvm::Module> m = compileToIr(frontend, context);
  return compileModule(*m, options, run);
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
