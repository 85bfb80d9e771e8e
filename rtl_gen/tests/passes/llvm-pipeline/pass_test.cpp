// llvm-pipeline: the helpers are inlined and dropped (only the top is left
// defined), locals promoted to registers, and a NAVION_UNROLL_FULL loop of
// four iterations becomes straight-line code with four multiplies; a static
// pointer variable into one array becomes an integer offset (no pointer
// global, no pointer-to-integer cast left), one into two arrays an error at
// the store that makes it so.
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

}  // namespace
}  // namespace rtlgen::passtest
