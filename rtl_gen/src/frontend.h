// Front end: clang 16 turns the kernel sources into one LLVM module with
// debug locations, without running any LLVM pass (rtl_gen's own pass list
// runs next, see pass_pipeline.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace llvm {
class LLVMContext;
class Module;
}  // namespace llvm

namespace rtlgen {

struct FrontendOptions {
  std::vector<std::string> sources;      // kernel translation units (linked into one module)
  std::vector<std::string> includeDirs;  // -I
  std::vector<std::string> defines;      // -D (NAVION_SYNTHESIS=1 is always added)
  std::string clang;                     // clang++ binary; empty selects the configured clang 16
  std::string depFile;                   // when set, a Make-style depfile of every header read
  std::string depTarget;                 // the target named in the depfile
  std::string standard = "c++20";        // for C++ sources
  std::string cStandard = "c17";         // for C sources (.c)
  std::vector<std::string> extraArgs;    // --clang-arg: after rtl_gen's own arguments
};

// Whether `path` names a C source (.c), else C++.
bool isCSource(const std::string& path);

// Throws CompileError unless `path` is a regular file with a C or C++
// source's extension (.c, .cc, .cp, .cpp, .cxx, .c++, .C).
void checkSourceFile(const std::string& path);

// The clang command line used for one source (documented in docs/rtl_gen.md).
std::vector<std::string> clangCommand(const FrontendOptions& options, const std::string& source,
                                      const std::string& output, const std::string& depFile);

// Named metadata of the linked module: one MDString operand per file clang
// read for it (the sources and every header reached), absolute paths.
inline constexpr const char* kReadFilesMetadata = "navion.read_files";

// Runs clang on every source and links the results. Throws CompileError with
// clang's own diagnostics when a source does not compile.
std::unique_ptr<llvm::Module> compileToIr(const FrontendOptions& options,
                                          llvm::LLVMContext& context);

// Parses textual IR (tests feed small inline IR through this).
std::unique_ptr<llvm::Module> parseIrText(const std::string& text, llvm::LLVMContext& context);

}  // namespace rtlgen
