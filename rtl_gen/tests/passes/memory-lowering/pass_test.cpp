// memory-lowering: the two pointer parameters become ports, buf[16] a RAM of
// 16 x 32 bits, kTable[4] a ROM of 4 x 16 bits; no load or store is left.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(MemoryLoweringPass, PortsRamAndRom) {
  auto f = stateBefore("memory-lowering", "arrays.cpp", "arrays");
  runAlone(*f, "memory-lowering");
  EXPECT_TRUE(f->state.has(kFactMemories));
  std::map<std::string, const MemoryBank*> by;
  for (const MemoryBank& b : f->state.result.memories.banks) by[b.sourceName] = &b;
  ASSERT_EQ(by.size(), 4u) << "banks: in, out, buf, kTable";
  ASSERT_TRUE(by.count("in") && by.count("out") && by.count("buf"));
  EXPECT_EQ(by["in"]->kind, MemoryKind::Port);
  EXPECT_TRUE(by["in"]->read && !by["in"]->written);
  EXPECT_EQ(by["in"]->width, 16u);
  EXPECT_EQ(by["out"]->kind, MemoryKind::Port);
  EXPECT_TRUE(by["out"]->written && !by["out"]->read);
  EXPECT_EQ(by["buf"]->kind, MemoryKind::Ram);
  EXPECT_EQ(by["buf"]->width, 32u);
  EXPECT_EQ(by["buf"]->depth, 16u);
  const MemoryBank* rom = nullptr;
  for (const MemoryBank& b : f->state.result.memories.banks)
    if (b.kind == MemoryKind::Rom) rom = &b;
  ASSERT_NE(rom, nullptr) << "kTable is a ROM";
  EXPECT_EQ(rom->width, 16u);
  EXPECT_EQ(rom->depth, 4u);
  EXPECT_EQ(rom->init.size(), 4u);
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Load), 0) << "loads left";
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Store), 0) << "stores left";
}

}  // namespace
}  // namespace rtlgen::passtest
