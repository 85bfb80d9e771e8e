// The CDFG built from an IR file: blocks, op kinds, widths, dependences.
#include "cdfg.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <llvm/IR/Module.h>

#include "frontend.h"
#include "diagnostics.h"
#include "memory_lowering.h"

namespace rtlgen {
namespace {

// Three blocks of i13 and i130 operations (rtl_gen/tests/passes/cdfg/widths.ll).
const char* const kIrFile = RTL_GEN_PASS_INPUTS "/cdfg/widths.ll";

std::string readFile(const char* path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Cdfg, BlocksKindsWidthsFromIrFile) {
  llvm::LLVMContext ctx;
  const std::string ir = readFile(kIrFile);
  ASSERT_FALSE(ir.empty()) << "cannot read " << kIrFile;
  auto m = parseIrText(ir, ctx);
  Cdfg g = buildCdfg(*m->getFunction("f"));
  ASSERT_EQ(g.blocks.size(), 3u);
  const CdfgBlock& entry = g.blocks[0];
  ASSERT_EQ(entry.ops.size(), 3u);
  EXPECT_EQ(entry.ops[0].kind, OpKind::Add);
  EXPECT_EQ(entry.ops[0].width, 13u);
  EXPECT_EQ(entry.ops[1].kind, OpKind::Max);
  EXPECT_TRUE(entry.ops[1].isSigned);
  EXPECT_EQ(entry.ops[1].deps, std::vector<int>{0});
  EXPECT_EQ(entry.ops[2].kind, OpKind::Br);
  EXPECT_EQ(entry.successors, (std::vector<int>{1, 2}));
  const CdfgBlock& then = g.blocks[1];
  EXPECT_EQ(then.ops[0].width, 130u);
  EXPECT_EQ(then.ops[1].kind, OpKind::Shl);
  EXPECT_EQ(g.blocks[2].phis.size(), 1u);
  EXPECT_EQ(g.opCount(), 3u + 4u + 1u);
}

TEST(Cdfg, UnsupportedOperationIsAnError) {
  llvm::LLVMContext ctx;
  auto m = parseIrText(
      "define i32 @f(i32 %a) {\n  %p = inttoptr i32 %a to ptr\n  %b = ptrtoint ptr %p to i32\n  "
      "ret i32 %b\n}\n",
      ctx);
  EXPECT_THROW(buildCdfg(*m->getFunction("f")), CompileError);
}

}  // namespace
}  // namespace rtlgen
