// array-partition: table[32] split cyclic(4) becomes four arrays of 8 words.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

std::vector<uint64_t> allocaWords(const llvm::Function& f) {
  std::vector<uint64_t> words;
  for (const llvm::Instruction& i : f.getEntryBlock())
    if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(&i))
      if (auto* at = llvm::dyn_cast<llvm::ArrayType>(a->getAllocatedType()))
        words.push_back(at->getNumElements());
  return words;
}

TEST(ArrayPartitionPass, CyclicFourGivesFourBanksOfEight) {
  auto f = stateBefore("array-partition", "cyclic.cpp", "cyclic");
  ASSERT_EQ(allocaWords(*f->state.top), std::vector<uint64_t>({32})) << "before: one array of 32";
  runAlone(*f, "array-partition");
  EXPECT_EQ(f->state.partitionedArrays, 1);
  EXPECT_EQ(allocaWords(*f->state.top), std::vector<uint64_t>({8, 8, 8, 8}))
      << "after: arrays and their words";
  EXPECT_EQ(countCalls(*f->state.top, "llvm.var.annotation"), 0) << "annotations left";
}

}  // namespace
}  // namespace rtlgen::passtest
