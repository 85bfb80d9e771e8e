// qor-analysis: the loops outer (4), inner (16, depth 2, parent outer) and
// tail (unknown trip count) in source order; FSM states are the schedule's
// plus idle and done; no total cycle count (tail's length is data dependent).
// Maximum cycle counts beyond 64 bits are unknown (null), not wrapped.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(QorAnalysisPass, LoopsTripCountsAndStates) {
  auto f = stateBefore("qor-analysis", "loops.cpp", "loops");
  runAlone(*f, "qor-analysis");
  const QorData& q = f->state.result.qor;
  EXPECT_EQ(q.fsmStates, f->state.result.schedule.totalStates() + 2);
  ASSERT_EQ(q.loops.size(), 3u);
  EXPECT_EQ(q.loops[0].name, "outer");
  EXPECT_EQ(q.loops[0].depth, 1);
  EXPECT_EQ(q.loops[0].tripCount, 4u);
  EXPECT_EQ(q.loops[1].name, "inner");
  EXPECT_EQ(q.loops[1].depth, 2);
  EXPECT_EQ(q.loops[1].parent, "outer");
  EXPECT_EQ(q.loops[1].tripCount, 16u);
  EXPECT_EQ(q.loops[2].name, "tail");
  EXPECT_EQ(q.loops[2].tripCount, 0u) << "not a compile-time constant";
  EXPECT_FALSE(q.scheduledCycles.has_value());
  ASSERT_TRUE(q.loops[0].cycles.has_value());
  EXPECT_EQ(*q.loops[0].cycles, 4u * uint64_t(q.loops[0].iterationCycles));
  EXPECT_EQ(q.memoryReads, 2);
  EXPECT_EQ(q.stateLoops.size(), size_t(q.fsmStates));
}

TEST(QorAnalysisPass, MaximumCyclesSaturateToUnknown) {
  auto f = stateBefore("qor-analysis", "unbounded.cpp", "unbounded");
  runAlone(*f, "qor-analysis");
  const QorData& q = f->state.result.qor;
  ASSERT_EQ(q.loops.size(), 3u);
  for (const QorLoop& l : q.loops) EXPECT_GE(l.maxTripCount, 0xffffffffu) << l.name;
  EXPECT_TRUE(q.loops[2].maxCycles.has_value()) << "the innermost loop alone fits 64 bits";
  EXPECT_FALSE(q.loops[0].maxCycles.has_value())
      << "outermost: " << q.loops[0].maxCycles.value_or(0) << " (wrapped)";
  EXPECT_FALSE(q.scheduledMaxCycles.has_value())
      << "whole kernel: " << q.scheduledMaxCycles.value_or(0) << " (wrapped)";
}

}  // namespace
}  // namespace rtlgen::passtest
