// Shared by the stage tests: compile a C++ snippet through rtl_gen.
#pragma once

#include <fstream>
#include <memory>
#include <string>

#include <llvm/IR/LLVMContext.h>

#include "diagnostics.h"
#include "kernel_compiler.h"
#include "scratch_dir.h"

namespace rtlgen::testing {

// Writes `code` to a file named `file` (so messages name it) in a fresh
// directory, removed when the test process exits.
inline std::string writeSnippet(const std::string& code, const std::string& file = "snippet.cpp") {
  std::string path = (processScratchDir("rtl_gen_test") / file).string();
  std::ofstream(path) << code;
  return path;
}

struct Compiled {
  std::unique_ptr<llvm::LLVMContext> context = std::make_unique<llvm::LLVMContext>();
  KernelResult result;
};

inline std::unique_ptr<Compiled> compileSnippet(const std::string& code, const std::string& top,
                                                double clockNs = 10.0,
                                                const UnitLimits& units = {}) {
  auto c = std::make_unique<Compiled>();
  FrontendOptions fe;
  fe.sources = {writeSnippet(code)};
  KernelOptions ko;
  ko.name = "m";
  ko.top = top;
  ko.delay.clockNs = clockNs;
  ko.delay.units = units;
  ko.sources = fe.sources;
  c->result = compileKernel(fe, ko, *c->context);
  return c;
}

// The message of the CompileError the snippet raises ("" when it compiles).
inline std::string compileError(const std::string& code, const std::string& top) {
  try {
    compileSnippet(code, top);
  } catch (const CompileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace rtlgen::testing
