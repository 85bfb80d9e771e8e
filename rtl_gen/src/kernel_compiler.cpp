#include "kernel_compiler.h"

#include <cstdlib>

#include <llvm/ADT/SmallString.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/raw_ostream.h>

#include "diagnostics.h"
#include "pass_registry.h"

namespace rtlgen {

std::string libraryDir() { return NAVION_RTL_LIB_DIR; }

KernelResult compileModule(llvm::Module& module, const KernelOptions& options,
                           const PassRunOptions& run) {
  CompileState state = initialState(module, options);
  runPasses(state, options.passes.empty() ? defaultPipeline() : options.passes, run);
  state.result.facts = state.facts;
  return std::move(state.result);
}

KernelResult compileKernel(const FrontendOptions& frontend, const KernelOptions& options,
                           llvm::LLVMContext& context, const PassRunOptions& run) {
  std::unique_ptr<llvm::Module> m = compileToIr(frontend, context);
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
