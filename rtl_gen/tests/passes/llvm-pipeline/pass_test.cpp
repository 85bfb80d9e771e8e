// llvm-pipeline: the helpers are inlined and dropped (only the top is left
// defined), locals promoted to registers, and a NAVION_UNROLL_FULL loop of
// four iterations becomes straight-line code with four multiplies.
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

}  // namespace
}  // namespace rtlgen::passtest
