// partition-cleanup: after cyclic(4) only banks 0 and 3 are ever read; the
// stores into banks 1 and 2 are dead and those banks go. Without a
// partitioned array the pass leaves the IR as it is.
#include <llvm/Support/raw_ostream.h>

#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

std::vector<std::string> allocas(const llvm::Function& f) {
  std::vector<std::string> names;
  for (const llvm::Instruction& i : f.getEntryBlock())
    if (llvm::isa<llvm::AllocaInst>(&i)) names.push_back(i.getName().str());
  return names;
}

TEST(PartitionCleanupPass, DeadBanksRemoved) {
  auto f = stateBefore("partition-cleanup", "cyclic.cpp", "cyclic");
  ASSERT_EQ(f->state.partitionedArrays, 1);
  ASSERT_EQ(allocas(*f->state.top).size(), 4u);
  runAlone(*f, "partition-cleanup");
  EXPECT_EQ(allocas(*f->state.top), std::vector<std::string>({"table_p0", "table_p3"}));
}

TEST(PartitionCleanupPass, NothingPartitionedNothingChanged) {
  auto f = stateBefore("partition-cleanup", "cyclic.cpp", "cyclic");
  f->state.partitionedArrays = 0;
  std::string before, after;
  llvm::raw_string_ostream b(before), a(after);
  f->state.top->print(b);
  runAlone(*f, "partition-cleanup");
  f->state.top->print(a);
  EXPECT_EQ(b.str(), a.str());
}

}  // namespace
}  // namespace rtlgen::passtest
