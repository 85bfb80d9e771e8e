// Scheduling: chaining under the clock period, multi-cycle operators, memory
// port conflicts and ordering.
#include "scheduler.h"

#include <gtest/gtest.h>

#include <llvm/IR/Instructions.h>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileSnippet;

const char* kChain =
    "unsigned top(unsigned a, unsigned b, unsigned c, unsigned d) { return ((a + b) ^ c) + d; }\n";

TEST(Scheduler, ChainsAddsIntoOneStateAtTenNanoseconds) {
  auto c = compileSnippet(kChain, "top", 10.0);
  ASSERT_EQ(c->result.cdfg.blocks.size(), 1u);
  EXPECT_EQ(c->result.schedule.blocks[0].numStates, 1);
  // add (1.78) + xor (0.3) + add (1.78) at 32 bits, then the return register's setup (0.1).
  EXPECT_NEAR(c->result.schedule.criticalPathNs, 2 * (0.5 + 0.04 * 32) + 0.3 + 0.1, 1e-9);
}

TEST(Scheduler, SplitsTheChainWhenTheClockIsShort) {
  auto c = compileSnippet(kChain, "top", 2.0);
  // add | xor, add | ... : 1.78 + 0.3 exceeds 2 ns, so each add starts a state.
  EXPECT_EQ(c->result.schedule.blocks[0].numStates, 3);
  EXPECT_LE(c->result.schedule.criticalPathNs, 2.0);
}

TEST(Scheduler, PipelinedMultiplierResultIsLater) {
  auto c =
      compileSnippet("unsigned top(unsigned a, unsigned b) { return a * b + 1; }\n", "top", 10.0);
  const CdfgBlock& b = c->result.cdfg.blocks[0];
  const BlockSchedule& s = c->result.schedule.blocks[0];
  int mul = -1, add = -1;
  for (size_t i = 0; i < b.ops.size(); ++i) {
    if (b.ops[i].kind == OpKind::Mul) mul = int(i);
    if (b.ops[i].kind == OpKind::Add) add = int(i);
  }
  ASSERT_GE(mul, 0);
  ASSERT_GE(add, 0);
  EXPECT_EQ(s.ops[size_t(mul)].endState - s.ops[size_t(mul)].state,
            1);  // 32x32 at 10 ns: one stage
  EXPECT_EQ(s.ops[size_t(add)].state, s.ops[size_t(mul)].endState);
  EXPECT_EQ(c->result.verilog.stats.multipliers, 1);
}

TEST(Scheduler, DividerLatencyFollowsWidth) {
  auto c = compileSnippet("unsigned top(unsigned a, unsigned b) { return a / b; }\n", "top");
  const CdfgBlock& b = c->result.cdfg.blocks[0];
  for (size_t i = 0; i < b.ops.size(); ++i) {
    if (b.ops[i].kind != OpKind::UDiv) continue;
    const OpSchedule& os = c->result.schedule.blocks[0].ops[i];
    EXPECT_EQ(os.endState - os.state, 33);
    return;
  }
  FAIL() << "no udiv in the CDFG";
}

TEST(Scheduler, OneAccessPerBankPerStateAndReadLatency) {
  auto c = compileSnippet("int top(const int* a) { return a[0] + a[1] + a[2]; }\n", "top");
  const CdfgBlock& b = c->result.cdfg.blocks[0];
  const BlockSchedule& s = c->result.schedule.blocks[0];
  std::vector<int> loadStates;
  for (size_t i = 0; i < b.ops.size(); ++i)
    if (b.ops[i].kind == OpKind::Load) loadStates.push_back(s.ops[i].state);
  ASSERT_EQ(loadStates.size(), 3u);
  EXPECT_EQ(loadStates[0], 0);
  EXPECT_EQ(loadStates[1], 1);
  EXPECT_EQ(loadStates[2], 2);
  // Last data arrives in state 3 and the sum is returned there.
  EXPECT_EQ(s.numStates, 4);
}

TEST(Scheduler, StoreThenLoadOfTheSameBankKeepsOrder) {
  auto c = compileSnippet("int top(int* a, int i, int v) { a[i] = v; return a[0]; }\n", "top");
  const CdfgBlock& b = c->result.cdfg.blocks[0];
  const BlockSchedule& s = c->result.schedule.blocks[0];
  int store = -1, load = -1;
  for (size_t i = 0; i < b.ops.size(); ++i) {
    if (b.ops[i].kind == OpKind::Store) store = s.ops[i].state;
    if (b.ops[i].kind == OpKind::Load) load = s.ops[i].state;
  }
  EXPECT_LT(store, load);
}

}  // namespace
}  // namespace rtlgen
