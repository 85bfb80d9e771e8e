// The pass list: inlining, memcpy/memset lowering, pragma-driven unrolling.
#include "pass_pipeline.h"

#include <gtest/gtest.h>

#include <llvm/IR/Function.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>

#include "frontend.h"
#include "legality.h"
#include "test_support.h"

namespace rtlgen {
namespace {

struct Lowered {
  llvm::LLVMContext context;
  std::unique_ptr<llvm::Module> module;
  llvm::Function* top = nullptr;
};

std::unique_ptr<Lowered> lower(const std::string& code) {
  auto l = std::make_unique<Lowered>();
  FrontendOptions fe;
  fe.sources = {testing::writeSnippet(code)};
  l->module = compileToIr(fe, l->context);
  l->top = prepareForInlining(*l->module, "top");
  runPipeline(*l->module, kPassPipeline);
  return l;
}

template <class Pred>
int countIf(llvm::Function& f, Pred pred) {
  int n = 0;
  for (llvm::Instruction& i : llvm::instructions(f)) n += pred(i) ? 1 : 0;
  return n;
}

TEST(PassPipeline, ListParsesAndNamesItsOwnPasses) {
  std::string p = kPassPipeline;
  EXPECT_NE(p.find("navion-lower-mem-intrinsics"), std::string::npos);
  EXPECT_NE(p.find("navion-unroll-forced"), std::string::npos);
  EXPECT_NE(p.find("simplifycfg<no-switch-to-lookup>"), std::string::npos);
}

TEST(PassPipeline, EverythingIsInlined) {
  auto l = lower(
      "static int f(int x) { return x * 3; }\nstatic int g(int x) { return f(x) + f(x + 1); }\n"
      "int top(int a) { return g(a) - g(a - 1); }\n");
  EXPECT_EQ(countIf(*l->top,
                    [](llvm::Instruction& i) {
                      auto* c = llvm::dyn_cast<llvm::CallInst>(&i);
                      return c && !llvm::isa<llvm::DbgInfoIntrinsic>(c);
                    }),
            0);
  EXPECT_EQ(l->module->getFunctionList().size() - 1,
            size_t(std::count_if(l->module->begin(), l->module->end(),
                                 [](llvm::Function& f) { return f.isDeclaration(); })));
}

TEST(PassPipeline, MemcpyAndMemsetBecomeTypedAccesses) {
  auto l = lower(
      "#include <cstring>\n"
      "void top(const int* in, int* out) { int buf[64]; std::memset(buf, 0, sizeof(buf));\n"
      "  for (int i = 0; i < 64; ++i) buf[(i * 7) & 63] += in[i];\n"
      "  std::memcpy(out, buf, sizeof(buf)); }\n");
  EXPECT_EQ(
      countIf(*l->top, [](llvm::Instruction& i) { return int(llvm::isa<llvm::MemIntrinsic>(i)); }),
      0);
  // Every access moves whole int elements.
  EXPECT_EQ(countIf(*l->top,
                    [](llvm::Instruction& i) {
                      if (auto* s = llvm::dyn_cast<llvm::StoreInst>(&i))
                        return !s->getValueOperand()->getType()->isIntegerTy(32);
                      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(&i))
                        return !ld->getType()->isIntegerTy(32);
                      return false;
                    }),
            0);
}

TEST(PassPipeline, UnrollPragmaFullyUnrolls) {
  auto l = lower(
      "int top(const int* a) { int s = 0;\n#pragma clang loop unroll(full)\n"
      "  for (int i = 0; i < 8; ++i) s += a[i] * (i + 1);\n  return s; }\n");
  EXPECT_EQ(l->top->size(), 1u);  // one block: no loop left
  EXPECT_EQ(
      countIf(*l->top, [](llvm::Instruction& i) { return int(llvm::isa<llvm::LoadInst>(i)); }), 8);
}

TEST(PassPipeline, LoopsWithoutPragmaStayRolled) {
  auto l = lower(
      "int top(const int* a) { int s = 0; for (int i = 0; i < 8; ++i) s += a[i] * (i + 1); return "
      "s; }\n");
  EXPECT_GT(l->top->size(), 1u);
  EXPECT_EQ(
      countIf(*l->top, [](llvm::Instruction& i) { return int(llvm::isa<llvm::LoadInst>(i)); }), 1);
}

TEST(PassPipeline, PunnedSmallLocalsArePromoted) {
  auto l = lower(
      "struct S { unsigned _BitInt(20) a; unsigned char b; };\n"
      "unsigned top(unsigned x) { S s; s.a = x; s.b = (unsigned char)(x >> 3);\n"
      "  unsigned char bytes[4]; __builtin_memcpy(bytes, &s, 4); return bytes[1] + (unsigned)s.a + "
      "s.b; }\n");
  EXPECT_EQ(
      countIf(*l->top, [](llvm::Instruction& i) { return int(llvm::isa<llvm::AllocaInst>(i)); }),
      0);
}

}  // namespace
}  // namespace rtlgen
