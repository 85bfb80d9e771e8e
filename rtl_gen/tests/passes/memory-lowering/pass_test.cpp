// memory-lowering: the two pointer parameters become ports, buf[16] a RAM of
// 16 x 32 bits, kTable[4] a ROM of 4 x 16 bits; no load or store is left.
// Accesses through a choice of arrays are split per array; a pointer walk's
// exit offset with known-zero low bits indexes whole elements; write-only
// globals get no RAM; an array above --max-memory-bits is an error at its
// declaration. A global struct split per field is handed to a sub-module
// field by field, and refused where the callee holds it as one memory.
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

// Banks by source name.
std::map<std::string, const MemoryBank*> banksOf(const Fixture& f) {
  std::map<std::string, const MemoryBank*> by;
  for (const MemoryBank& b : f.state.result.memories.banks) by[b.sourceName] = &b;
  return by;
}

TEST(MemoryLoweringPass, AccessesThroughAChoiceOfArraysAreSplit) {
  auto f = stateBefore("memory-lowering", "choice.cpp", "choice");
  runAlone(*f, "memory-lowering");
  std::map<std::string, const MemoryBank*> by = banksOf(*f);
  for (const char* name : {"ga", "gb", "pa", "pb", "loc_a", "loc_b"})
    EXPECT_TRUE(by.count(name)) << "no bank for " << name;
  EXPECT_FALSE(by.count("trace")) << "the write-only global has a RAM";
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Load), 0) << "loads left";
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::Store), 0) << "stores left";
  // ga and gb read in one select (on chip: both read); pa and pb each read once.
  EXPECT_GE(countCalls(*f->state.top, "navion.load."), 6);
}

TEST(MemoryLoweringPass, KnownZeroLowBitsMakeWholeElements) {
  auto f = stateBefore("memory-lowering", "walk.cpp", "walk");
  runAlone(*f, "memory-lowering");
  std::map<std::string, const MemoryBank*> by = banksOf(*f);
  ASSERT_TRUE(by.count("g"));
  EXPECT_EQ(by["g"]->width, 32u);
  EXPECT_EQ(by["g"]->depth, 64u);
  EXPECT_FALSE(by["g"]->byteLanes) << "whole words, not bytes";
  EXPECT_EQ(countOpcode(*f->state.top, llvm::Instruction::AShr), 1) << "offset >> 2";
}

TEST(MemoryLoweringPass, ArrayAboveTheBoundIsAnErrorAtItsDeclaration) {
  KernelOptions o;
  o.maxMemoryBits = 256;
  auto f = stateBefore("memory-lowering", "big.cpp", "big", o);
  try {
    runAlone(*f, "memory-lowering");
    FAIL() << "a 512-bit array passed a 256-bit bound";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "big.cpp:3: error: 'buf' holds 512 bits, more than the limit of 256 bits"),
              std::string::npos)
        << e.what();
  }
  KernelOptions wide;
  wide.maxMemoryBits = 512;
  auto ok = stateBefore("memory-lowering", "big.cpp", "big", wide);
  runAlone(*ok, "memory-lowering");
  EXPECT_EQ(ok->state.result.memories.totalBits(), 512u);
}

TEST(MemoryLoweringPass, SplitStructHandedToASubModuleFieldByField) {
  auto f = load("memory-lowering", "struct_field_calls.cpp", "struct_field_pair");
  KernelResult r = compileModule(*f->module, f->options);
  const std::string& v = r.verilog.text;
  EXPECT_NE(v.find(".p_gravity_rdata(g_sw_prm_gravity_rdata)"), std::string::npos) << v;
  EXPECT_NE(v.find(".p_iterations_rdata(g_sw_prm_iterations_rdata)"), std::string::npos) << v;
}

TEST(MemoryLoweringPass, SplitStructRefusedWhereTheCalleeReadsWords) {
  auto f = load("memory-lowering", "struct_field_calls.cpp", "struct_field_one");
  try {
    KernelResult r = compileModule(*f->module, f->options);
    FAIL() << "accepted; the call binds:\n" << r.verilog.text;
  } catch (const CompileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("struct_field_calls.cpp:51: error: the call to sw_one hands over parameter 1, "
                     "which the callee reads as a memory of 64-bit words at byte 0 every 8 bytes, "
                     "while the caller holds it as one array per field (at bytes 0, 8, 16, 24)"),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("hand it the fields it reads instead"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace rtlgen::passtest
