// Local RAM sharing: two arrays never live at once become one RAM of the
// larger depth; two live at once stay apart.
#include "memory_sharing.h"

#include <gtest/gtest.h>

#include <llvm/IR/Function.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include "kernel_compiler.h"

namespace rtlgen {
namespace {

struct Compiled {
  std::unique_ptr<llvm::LLVMContext> context = std::make_unique<llvm::LLVMContext>();
  std::unique_ptr<llvm::Module> module;  // the CDFG points into it
  KernelResult result;
};

// The kernel compiled without memory sharing (the IR as the pass sees it).
std::unique_ptr<Compiled> compileFile(const std::string& file, const std::string& top,
                                      bool shareMemories) {
  auto c = std::make_unique<Compiled>();
  FrontendOptions fe;
  fe.sources = {std::string(RTL_GEN_PASSES_DIR) + "/" + file};
  fe.includeDirs = {NAVION_HLS_INCLUDE_DIR};
  KernelOptions ko;
  ko.name = "m";
  ko.top = top;
  ko.delay.clockNs = 10.0;
  ko.sources = fe.sources;
  ko.shareMemories = shareMemories;
  c->module = compileToIr(fe, *c->context);
  c->result = compileModule(*c->module, ko);
  return c;
}

std::vector<const MemoryBank*> rams(const MemoryMap& m) {
  std::vector<const MemoryBank*> out;
  for (const MemoryBank& b : m.banks)
    if (b.kind == MemoryKind::Ram) out.push_back(&b);
  return out;
}

TEST(MemorySharing, ArraysNeverLiveAtOnceShareOneRam) {
  auto c = compileFile("memory-sharing/two_arrays.cpp", "two_phases", false);
  MemoryMap m = c->result.memories;
  ASSERT_EQ(rams(m).size(), 2u) << "local arrays of two_phases";
  const uint64_t before = m.totalBits();
  EXPECT_EQ(before, 24u * 32 + 40u * 32);

  EXPECT_EQ(shareLocalMemories(*c->result.cdfg.function, m), 1);
  const std::vector<const MemoryBank*> after = rams(m);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0]->name, "ram_w32_0");
  EXPECT_EQ(after[0]->width, 32u);
  EXPECT_EQ(after[0]->depth, 40u);
  EXPECT_EQ(m.totalBits(), 40u * 32);
  for (size_t i = 0; i < m.banks.size(); ++i)
    EXPECT_EQ(m.banks[i].id, unsigned(i)) << "banks renumbered";

  // The compile with sharing on comes to the same memories.
  auto shared = compileFile("memory-sharing/two_arrays.cpp", "two_phases", true);
  EXPECT_EQ(shared->result.memories.totalBits(), m.totalBits());
  EXPECT_EQ(shared->result.verilog.stats.memoryBits, 40u * 32);
}

TEST(MemorySharing, ArraysLiveAtOnceStayApart) {
  auto c = compileFile("memory-sharing/two_arrays.cpp", "both_live", false);
  MemoryMap m = c->result.memories;
  ASSERT_EQ(rams(m).size(), 2u) << "local arrays of both_live";
  EXPECT_EQ(shareLocalMemories(*c->result.cdfg.function, m), 0);
  EXPECT_EQ(rams(m).size(), 2u);
  EXPECT_EQ(m.totalBits(), 24u * 32 + 40u * 32);
}

}  // namespace
}  // namespace rtlgen
