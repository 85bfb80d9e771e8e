// Shared by the pass tests (rtl_gen/tests/passes/<pass>/): a CompileState
// built from an input file of the pass's directory, one pass run alone
// through the registry, and counts of what is in the IR.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <llvm/IR/Function.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IRReader/IRReader.h>
#include <llvm/Support/SourceMgr.h>

#include "diagnostics.h"
#include "frontend.h"
#include "kernel_compiler.h"
#include "pass_registry.h"

namespace rtlgen::passtest {

// rtl_gen/tests/passes/<pass>/<file>
inline std::string inputPath(const std::string& pass, const std::string& file) {
  return std::string(RTL_GEN_PASS_INPUTS) + "/" + pass + "/" + file;
}

struct Fixture {
  std::unique_ptr<llvm::LLVMContext> context = std::make_unique<llvm::LLVMContext>();
  std::unique_ptr<llvm::Module> module;
  KernelOptions options;
  CompileState state;
};

// Loads <pass>/<file> (.ll parsed, anything else compiled by the front end
// with the HLS headers on the include path) into a state holding llvm-ir.
inline std::unique_ptr<Fixture> load(const std::string& pass, const std::string& file,
                                     const std::string& top, KernelOptions options = {}) {
  auto f = std::make_unique<Fixture>();
  const std::string path = inputPath(pass, file);
  if (file.size() > 3 && file.substr(file.size() - 3) == ".ll") {
    llvm::SMDiagnostic err;
    f->module = llvm::parseIRFile(path, err, *f->context);
    if (!f->module) throw CompileError(path + ": " + err.getMessage().str());
  } else {
    FrontendOptions fe;
    fe.sources = {path};
    fe.includeDirs = {RTL_GEN_HLS_INCLUDE};
    f->module = compileToIr(fe, *f->context);
    options.sources = fe.sources;
  }
  if (options.name.empty()) options.name = "m";
  options.top = top;
  f->options = std::move(options);
  f->state = initialState(*f->module, f->options);
  return f;
}

// The state the default pipeline has built when it reaches the first
// occurrence of `pass` (every pass before it run, through the registry).
inline std::unique_ptr<Fixture> stateBefore(const std::string& pass, const std::string& file,
                                            const std::string& top, KernelOptions options = {}) {
  auto f = load(pass, file, top, std::move(options));
  std::vector<std::string> before;
  for (const std::string& name : defaultPipeline()) {
    if (name == pass) break;
    before.push_back(name);
  }
  runPasses(f->state, before);
  return f;
}

// An IR file whose function `top` is already in the form the pass expects:
// the state holds llvm-ir and top.
inline std::unique_ptr<Fixture> irState(const std::string& pass, const std::string& file,
                                        const std::string& top, KernelOptions options = {}) {
  auto f = load(pass, file, top, std::move(options));
  f->state.top = f->module->getFunction(top);
  if (!f->state.top) throw CompileError(inputPath(pass, file) + ": no function @" + top);
  f->state.facts.insert(kFactTop);
  return f;
}

// Runs `pass` alone through the registry.
inline void runAlone(Fixture& f, const std::string& pass) {
  const Pass* p = findPass(pass);
  if (!p) throw CompileError("no registered pass '" + pass + "'");
  runPass(*p, f.state);
}

// Instructions of `f` with the opcode (llvm::Instruction::Add, ...).
inline int countOpcode(const llvm::Function& f, unsigned opcode) {
  int n = 0;
  for (const llvm::BasicBlock& bb : f)
    for (const llvm::Instruction& i : bb) n += i.getOpcode() == opcode;
  return n;
}

// Calls of `f` to functions whose name starts with `prefix`.
inline int countCalls(const llvm::Function& f, const std::string& prefix) {
  int n = 0;
  for (const llvm::BasicBlock& bb : f)
    for (const llvm::Instruction& i : bb)
      if (auto* c = llvm::dyn_cast<llvm::CallBase>(&i))
        if (const llvm::Function* callee = c->getCalledFunction())
          n += callee->getName().startswith(prefix);
  return n;
}

inline int countInstructions(const llvm::Function& f) {
  int n = 0;
  for (const llvm::BasicBlock& bb : f) n += int(bb.size());
  return n;
}

}  // namespace rtlgen::passtest
