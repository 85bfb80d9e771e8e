#include "frontend.h"

#include <fstream>
#include <sstream>

#include <llvm/ADT/SmallString.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Linker/Linker.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/MemoryBuffer.h>
#include <llvm/Support/Program.h>
#include <llvm/Support/SourceMgr.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TempFile {
  std::string path;
  explicit TempFile(const char* suffix) {
    llvm::SmallString<128> p;
    if (llvm::sys::fs::createTemporaryFile("rtl_gen", suffix, p))
      throw CompileError("rtl_gen: error: cannot create a temporary file");
    path = std::string(p);
  }
  ~TempFile() { llvm::sys::fs::remove(path); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

}  // namespace

std::vector<std::string> clangCommand(const FrontendOptions& options, const std::string& source,
                                      const std::string& output, const std::string& depFile) {
  std::vector<std::string> cmd = {
      options.clang.empty() ? std::string(NAVION_CLANG) : options.clang, "-std=" + options.standard,
      "-O1", "-Xclang", "-disable-llvm-passes",  // keep loop pragmas for rtl_gen's own pipeline
      "-fno-vectorize", "-fno-slp-vectorize", "-fno-unroll-loops", "-fno-builtin",
      "-ffp-contract=off", "-fno-jump-tables", "-fno-exceptions", "-fno-rtti",
      "-fno-discard-value-names", "-g", "-Wno-unknown-pragmas", "-Wno-bit-int-extension",
      // Complete debug types in every source: a struct parameter's port names
      // (its fields') come from the top's source even where it only passes
      // the pointer on to a function of another source.
      "-fstandalone-debug", "-DNAVION_SYNTHESIS=1", "-emit-llvm", "-c", source, "-o", output};
  for (const std::string& d : options.defines) cmd.push_back("-D" + d);
  for (const std::string& i : options.includeDirs) cmd.push_back("-I" + i);
  if (!depFile.empty()) {
    cmd.insert(cmd.end(), {"-MD", "-MF", depFile, "-MT",
                           options.depTarget.empty() ? "rtl_gen" : options.depTarget});
  }
  return cmd;
}

std::unique_ptr<llvm::Module> compileToIr(const FrontendOptions& options,
                                          llvm::LLVMContext& context) {
  if (options.sources.empty()) throw CompileError("rtl_gen: error: no kernel source given");
  std::unique_ptr<llvm::Module> linked;
  std::string deps;
  for (const std::string& source : options.sources) {
    if (!llvm::sys::fs::exists(source))
      throw CompileError(source + ": error: the kernel source does not exist");
    TempFile bc(".bc");
    TempFile err(".log");
    TempFile dep(".d");
    std::vector<std::string> cmd =
        clangCommand(options, source, bc.path, options.depFile.empty() ? "" : dep.path);
    std::vector<llvm::StringRef> args(cmd.begin(), cmd.end());
    std::optional<llvm::StringRef> redirects[] = {std::nullopt, std::nullopt,
                                                  llvm::StringRef(err.path)};
    std::string execError;
    int rc = llvm::sys::ExecuteAndWait(cmd[0], args, std::nullopt, redirects, 0, 0, &execError);
    std::string log = readFile(err.path);
    if (rc != 0) {
      throw CompileError(log + (log.empty() ? "" : "\n") + source +
                         ": error: the C++ front end (clang) rejected the kernel" +
                         (execError.empty() ? "" : " (" + execError + ")"));
    }
    if (!options.depFile.empty()) deps += readFile(dep.path);
    llvm::SMDiagnostic diag;
    std::unique_ptr<llvm::Module> m = llvm::parseIRFile(bc.path, diag, context);
    if (!m)
      throw CompileError(
          source + ": error: the front end produced unreadable IR: " + diag.getMessage().str());
    if (!linked) {
      linked = std::move(m);
    } else if (llvm::Linker::linkModules(*linked, std::move(m))) {
      throw CompileError(
          source + ": error: the kernel sources could not be linked (duplicate definitions?)");
    }
  }
  if (!options.depFile.empty()) {
    std::ofstream out(options.depFile);
    out << deps;
  }
  return linked;
}

std::unique_ptr<llvm::Module> parseIrText(const std::string& text, llvm::LLVMContext& context) {
  llvm::SMDiagnostic diag;
  auto buffer = llvm::MemoryBuffer::getMemBuffer(text, "inline.ll");
  std::unique_ptr<llvm::Module> m = llvm::parseIR(buffer->getMemBufferRef(), diag, context);
  if (!m)
    throw CompileError("inline.ll:" + std::to_string(diag.getLineNo()) +
                       ": error: " + diag.getMessage().str());
  return m;
}

}  // namespace rtlgen
