// flatten-markers: the NAVION_FLATTEN marker becomes llvm.loop.navion.flatten
// on the loop after it, and on no other loop.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

// Loops (latch branches with !llvm.loop) and those carrying the flatten property.
std::pair<int, int> loopsAndFlattenMarked(const llvm::Function& f) {
  int loops = 0, marked = 0;
  for (const llvm::BasicBlock& bb : f) {
    const llvm::MDNode* md = bb.getTerminator()->getMetadata(llvm::LLVMContext::MD_loop);
    if (!md) continue;
    ++loops;
    for (const llvm::MDOperand& op : md->operands())
      if (auto* n = llvm::dyn_cast_or_null<llvm::MDNode>(op.get()))
        if (n->getNumOperands() > 0)
          if (auto* s = llvm::dyn_cast<llvm::MDString>(n->getOperand(0)))
            marked += s->getString() == "llvm.loop.navion.flatten";
  }
  return {loops, marked};
}

TEST(FlattenMarkersPass, OnlyTheMarkedNestIsTagged) {
  auto f = load("flatten-markers", "nest.cpp", "nest");
  llvm::Function* top = nullptr;
  for (llvm::Function& fn : *f->module)
    if (!fn.isDeclaration()) top = &fn;
  ASSERT_NE(top, nullptr);
  ASSERT_EQ(loopsAndFlattenMarked(*top).second, 0);
  runAlone(*f, "flatten-markers");
  auto [loops, marked] = loopsAndFlattenMarked(*top);
  EXPECT_EQ(loops, 4) << "loops with loop metadata (two nests of two)";
  EXPECT_EQ(marked, 1) << "loops tagged llvm.loop.navion.flatten";
  EXPECT_EQ(countCalls(*top, "navion_flatten"), 0) << "marker calls left";
}

}  // namespace
}  // namespace rtlgen::passtest
