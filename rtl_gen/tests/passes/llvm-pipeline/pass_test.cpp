// llvm-pipeline: the helpers are inlined and dropped (only the top is left
// defined), locals promoted to registers, and a NAVION_UNROLL_FULL loop of
// four iterations becomes straight-line code with four multiplies; a static
// pointer variable into one array becomes an integer offset (no pointer
// global, no pointer-to-integer cast left), one into two arrays an error at
// the store that makes it so. A static struct of arrays of three widths
// with a nested struct becomes one global per field, its whole-struct copy
// into a port one copy per field in the field's own words; the same struct
// read through a char pointer at a run-time offset stays one object, and
// memory lowering's error says why at the line of that access.
#include <map>
#include <set>

#include <llvm/Analysis/ValueTracking.h>
#include <llvm/IR/Metadata.h>

#include "global_struct_split.h"
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(LlvmPipelinePass, InlinesAndDropsHelpers) {
  auto f = load("llvm-pipeline", "calls.cpp", "calls");
  runPasses(f->state, {"inlining-prep"});
  runAlone(*f, "llvm-pipeline");
  int defined = 0;
  for (const llvm::Function& fn : *f->module) defined += !fn.isDeclaration();
  EXPECT_EQ(defined, 1) << "functions defined after inlining and globaldce";
  int calls = 0;
  for (const llvm::BasicBlock& bb : *f->state.top)
    for (const llvm::Instruction& i : bb)
      calls += llvm::isa<llvm::CallInst>(i) && !llvm::isa<llvm::IntrinsicInst>(i);
  EXPECT_EQ(calls, 0) << "calls left in the top (debug intrinsics aside)";
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Alloca), 0) << "allocas left (sroa)";
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Mul), 3) << "three squares";
}

TEST(LlvmPipelinePass, ForcedUnrollLeavesNoLoop) {
  auto f = load("llvm-pipeline", "unroll.cpp", "unroll");
  runPasses(f->state, {"inlining-prep"});
  runAlone(*f, "llvm-pipeline");
  EXPECT_EQ(f->state.top->size(), 1u) << "blocks after full unrolling";
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Load), 4) << "loads of x[0..3]";
}

TEST(LlvmPipelinePass, PointerVariableBecomesAnOffset) {
  auto f = load("llvm-pipeline", "cursor.cpp", "cursor_sum");
  runPasses(f->state, {"inlining-prep"});
  runAlone(*f, "llvm-pipeline");
  for (const llvm::GlobalVariable& g : f->module->globals())
    EXPECT_FALSE(g.getValueType()->isPointerTy() && !g.use_empty())
        << "pointer global left: " << g.getName().str();
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::PtrToInt), 0) << "ptrtoint left";
}

TEST(LlvmPipelinePass, PointerVariableIntoTwoArraysIsAnError) {
  auto f = load("llvm-pipeline", "cursor.cpp", "two_arrays");
  runPasses(f->state, {"inlining-prep"});
  try {
    runAlone(*f, "llvm-pipeline");
    FAIL() << "no error";
  } catch (const CompileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cursor.cpp:18: error: the pointer variable 'either' may point into 'buf' ("),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("cursor.cpp:6) or 'other'"), std::string::npos) << m;
  }
}

TEST(LlvmPipelinePass, GlobalStructBecomesOneGlobalPerField) {
  auto f = load("llvm-pipeline", "global_struct.cpp", "global_struct");
  runPasses(f->state, {"inlining-prep"});
  runAlone(*f, "llvm-pipeline");
  std::set<std::string> fields;
  for (const llvm::GlobalVariable& g : f->module->globals()) {
    if (g.use_empty()) continue;
    EXPECT_FALSE(g.getValueType()->isStructTy()) << "struct global left: " << g.getName().str();
    const std::string n = g.getName().str();
    if (n.rfind("_ZL1g.", 0) == 0) fields.insert(n.substr(6));
  }
  EXPECT_EQ(fields, (std::set<std::string>{"bytes", "words", "in.hist", "in.total", "primed"}));
  // `*out = g.in`: 8 16-bit copies of the histogram and one 64-bit copy of the total.
  std::map<unsigned, int> storesToOut;
  for (const llvm::BasicBlock& bb : *f->state.top)
    for (const llvm::Instruction& i : bb)
      if (auto* st = llvm::dyn_cast<llvm::StoreInst>(&i))
        if (llvm::isa<llvm::Argument>(llvm::getUnderlyingObject(st->getPointerOperand(), 0)))
          ++storesToOut[st->getValueOperand()->getType()->getIntegerBitWidth()];
  EXPECT_EQ(storesToOut, (std::map<unsigned, int>{{16, 8}, {64, 1}}))
      << "stores into out, by width";
}

TEST(LlvmPipelinePass, GlobalStructReadAsBytesStaysOneObject) {
  auto f = load("llvm-pipeline", "global_struct.cpp", "global_struct_bytes");
  std::vector<std::string> before;
  for (const std::string& name : defaultPipeline()) {
    if (name == "memory-lowering") break;
    before.push_back(name);
  }
  runPasses(f->state, before);
  const llvm::GlobalVariable* h = nullptr;
  for (const llvm::GlobalVariable& g : f->module->globals())
    if (g.getName() == "_ZL1h") h = &g;
  ASSERT_NE(h, nullptr) << "the struct was split";
  EXPECT_NE(splitBlockedReason(*h).find("global_struct.cpp:35: a run-time index of 'h' may reach "
                                        "several fields"),
            std::string::npos)
      << splitBlockedReason(*h);
  try {
    runAlone(*f, "memory-lowering");
    FAIL() << "no error";
  } catch (const CompileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'h' is accessed with overlapping element types"), std::string::npos) << m;
    EXPECT_NE(m.find("; it stays one object rather than one memory per field ("), std::string::npos)
        << m;
    EXPECT_NE(m.find("global_struct.cpp:35: a run-time index of 'h' may reach several fields)"),
              std::string::npos)
        << m;
  }
}

}  // namespace
}  // namespace rtlgen::passtest
