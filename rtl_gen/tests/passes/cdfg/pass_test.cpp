// cdfg: one node per basic block, its operations the block's non-phi,
// non-debug instructions in order (terminator last), successors as in the
// IR; the body multiplies 16 bits and loads from bank 0 (x).
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(CdfgPass, BlocksOpsAndSuccessorsFollowTheIr) {
  auto f = stateBefore("cdfg", "blocks.cpp", "blocks");
  runAlone(*f, "cdfg");
  const Cdfg& g = f->state.result.cdfg;
  llvm::Function& top = *f->state.top;
  ASSERT_EQ(g.blocks.size(), top.size());
  int muls = 0;
  for (const CdfgBlock& b : g.blocks) {
    size_t ops = 0, phis = 0;
    for (llvm::Instruction& i : *b.bb) {
      if (llvm::isa<llvm::PHINode>(i))
        ++phis;
      else if (!llvm::isa<llvm::DbgInfoIntrinsic>(i))
        ++ops;
    }
    EXPECT_EQ(b.ops.size(), ops) << "ops of block " << b.bb->getName().str();
    EXPECT_EQ(b.phis.size(), phis) << "phis of block " << b.bb->getName().str();
    EXPECT_EQ(b.ops.back().inst, b.bb->getTerminator());
    ASSERT_EQ(b.successors.size(), b.bb->getTerminator()->getNumSuccessors());
    for (size_t s = 0; s < b.successors.size(); ++s)
      EXPECT_EQ(g.blocks[size_t(b.successors[s])].bb,
                b.bb->getTerminator()->getSuccessor(unsigned(s)));
    for (const CdfgOp& op : b.ops) {
      if (op.kind == OpKind::Mul) {
        ++muls;
        EXPECT_EQ(op.width, 16u);
      }
      if (op.kind == OpKind::Load) EXPECT_EQ(op.bank, 0);
      for (int d : op.deps) EXPECT_LT(size_t(d), b.ops.size());
    }
  }
  EXPECT_EQ(muls, 1);
  EXPECT_EQ(g.blocks[0].bb, &top.getEntryBlock());
}

}  // namespace
}  // namespace rtlgen::passtest
