// memory-sharing: a[32] is dead before b[24] is written: one RAM of 32 words
// holds both. With --no-share-memories they keep a RAM each.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

std::vector<const MemoryBank*> rams(const CompileState& s) {
  std::vector<const MemoryBank*> r;
  for (const MemoryBank& b : s.result.memories.banks)
    if (b.kind == MemoryKind::Ram) r.push_back(&b);
  return r;
}

TEST(MemorySharingPass, ArraysNeverLiveAtOnceShareOneRam) {
  auto f = stateBefore("memory-sharing", "phases.cpp", "phases");
  ASSERT_EQ(rams(f->state).size(), 2u);
  const uint64_t bitsBefore = f->state.result.memories.totalBits();
  runAlone(*f, "memory-sharing");
  const auto after = rams(f->state);
  ASSERT_EQ(after.size(), 1u) << "RAMs after sharing";
  EXPECT_EQ(after[0]->depth, 32u) << "the larger depth";
  EXPECT_EQ(after[0]->width, 32u);
  EXPECT_EQ(f->state.result.memories.totalBits(), 32u * 32u);
  EXPECT_EQ(bitsBefore, 32u * 32u + 24u * 32u);
}

TEST(MemorySharingPass, NoShareMemoriesKeepsTwo) {
  KernelOptions o;
  o.shareMemories = false;
  auto f = stateBefore("memory-sharing", "phases.cpp", "phases", o);
  runAlone(*f, "memory-sharing");
  EXPECT_EQ(rams(f->state).size(), 2u);
}

}  // namespace
}  // namespace rtlgen::passtest
