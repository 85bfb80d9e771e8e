#include "kernel_compiler.h"

#include <chrono>
#include <cstdlib>

#include <llvm/ADT/SmallString.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Format.h>
#include <llvm/Support/raw_ostream.h>

#include <llvm/Transforms/Utils/Cloning.h>

#include "diagnostics.h"
#include "hierarchy.h"
#include "naming.h"
#include "pass_registry.h"
#include "shared_functions.h"
#include "top_function.h"

namespace rtlgen {

std::string libraryDir() { return NAVION_RTL_LIB_DIR; }

namespace {

// The modules `options.top` instantiates, each compiled from a copy of the
// module as it came from the front end.
std::vector<KernelResult> compileChildren(llvm::Module& module, const KernelOptions& options,
                                          const PassRunOptions& run) {
  std::vector<KernelResult> children;
  llvm::Function* top = findFunction(module, options.top);
  std::set<std::string> used;
  const std::vector<llvm::Function*> kept = keptCallees(module, *top);
  checkSharedGlobals(*top, kept);
  for (llvm::Function* f : kept) {
    KernelOptions co = options;
    std::string base = options.name + "_" + verilogIdentifier(sourceName(f), "process");
    co.name = base;
    for (int i = 1; !used.insert(co.name).second; ++i) co.name = base + "_" + std::to_string(i);
    co.top = f->getName().str();
    co.passes.clear();
    co.dualPorts.clear();
    co.process = true;
    co.processName = sourceName(f);
    PassRunOptions childRun;
    childRun.timePasses = run.timePasses;
    const auto cloneStart = std::chrono::steady_clock::now();
    std::shared_ptr<llvm::Module> copy(llvm::CloneModule(module).release());
    if (run.timePasses) {
      const std::chrono::duration<double> t = std::chrono::steady_clock::now() - cloneStart;
      llvm::errs() << llvm::format("rtl_gen: time %-40s %-20s %8.3f s\n", co.name.c_str(),
                                   static_cast<const char*>("(clone module)"), t.count());
    }
    KernelResult r = compileModule(*copy, co, childRun);
    r.module = copy;
    children.push_back(std::move(r));
  }
  return children;
}

}  // namespace

KernelResult compileModule(llvm::Module& module, const KernelOptions& given,
                           const PassRunOptions& run) {
  KernelOptions options = given;
  options.top = resolveTopFunction(module, given.top);
  keepSharedFunctions(module, *findFunction(module, options.top), options.noInlineMinSize);
  std::vector<KernelResult> children = compileChildren(module, options, run);
  const bool region = isDataflowRegion(*findFunction(module, options.top));
  CompileState state = initialState(module, options);
  state.result.children = std::move(children);
  state.result.region = region;
  std::vector<std::string> passes = options.passes;
  if (passes.empty()) passes = region ? dataflowPipeline() : defaultPipeline();
  if (options.process) {
    // Instantiated by its caller: no C++ wrapper of its own.
    std::erase_if(passes, [](const std::string& p) { return p == "signature" || p == "wrapper"; });
  }
  runPasses(state, passes, run);
  state.result.facts = state.facts;
  if (state.top) state.result.function = state.top->getName().str();
  return std::move(state.result);
}

KernelResult compileKernel(const FrontendOptions& frontend, const KernelOptions& options,
                           llvm::LLVMContext& context, const PassRunOptions& run) {
  const auto started = std::chrono::steady_clock::now();
  std::unique_ptr<llvm::Module> m = compileToIr(frontend, context);
  if (run.timePasses) {
    const std::chrono::duration<double> t = std::chrono::steady_clock::now() - started;
    llvm::errs() << llvm::format("rtl_gen: time %-40s %-20s %8.3f s\n", options.name.c_str(),
                                 static_cast<const char*>("(front end)"), t.count());
  }
  return compileModule(*m, options, run);
}

void writeOutputs(const KernelResult& r, const KernelOptions& options, const std::string& dir) {
  llvm::sys::fs::create_directories(dir);
  llvm::SmallString<256> absDir(dir);
  llvm::sys::fs::make_absolute(absDir);
  const std::string stem = std::string(absDir.str()) + "/" + options.name;
  auto writeIfChanged = [](const std::string& path, const std::string& text) {
    writeFileAtomically(path, text, true);
  };
  writeIfChanged(stem + ".v", r.verilog.text);
  std::string filelist;
  for (const std::string& lib : r.verilog.libraryModules)
    filelist += libraryDir() + "/" + lib + ".v\n";
  filelist += stem + ".v\n";
  writeIfChanged(stem + ".f", filelist);
  writeIfChanged(stem + "_rtl.h", r.wrapper.header);
  writeIfChanged(stem + "_rtl.cpp", r.wrapper.source);
}

}  // namespace rtlgen
