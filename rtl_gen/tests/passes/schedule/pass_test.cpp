// schedule: eight dependent 32-bit operations chain within a 10 ns state
// (two states in all), and take a state each at 1 ns (each delay is over a
// nanosecond), the return one more.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

void expectDependencesRespected(const CompileState& s) {
  for (size_t b = 0; b < s.result.cdfg.blocks.size(); ++b) {
    const CdfgBlock& blk = s.result.cdfg.blocks[b];
    const BlockSchedule& bs = s.result.schedule.blocks[b];
    ASSERT_EQ(bs.ops.size(), blk.ops.size());
    for (size_t i = 0; i < blk.ops.size(); ++i)
      for (int d : blk.ops[i].deps) {
        EXPECT_GE(bs.ops[i].state, bs.ops[size_t(d)].endState)
            << "op " << i << " starts before op " << d << " is done";
        if (bs.ops[i].state == bs.ops[size_t(d)].endState)
          EXPECT_GE(bs.ops[i].startNs, bs.ops[size_t(d)].readyNs)
              << "op " << i << " chained before its input";
      }
  }
}

TEST(SchedulePass, ChainsWithinTheClock) {
  KernelOptions o;
  o.delay.clockNs = 10;
  auto f = stateBefore("schedule", "chain.cpp", "chain", o);
  runAlone(*f, "schedule");
  ASSERT_EQ(f->state.result.schedule.blocks.size(), 1u);
  EXPECT_EQ(f->state.result.schedule.blocks[0].numStates, 2);
  EXPECT_LE(f->state.result.schedule.criticalPathNs, 10.0);
  expectDependencesRespected(f->state);
}

TEST(SchedulePass, OneStatePerOperationAtOneNanosecond) {
  KernelOptions o;
  o.delay.clockNs = 1;
  auto f = stateBefore("schedule", "chain.cpp", "chain", o);
  runAlone(*f, "schedule");
  const BlockSchedule& bs = f->state.result.schedule.blocks.at(0);
  EXPECT_EQ(bs.numStates, 9);
  for (size_t i = 0; i + 1 < bs.ops.size(); ++i) EXPECT_EQ(bs.ops[i].state, int(i)) << "op " << i;
  expectDependencesRespected(f->state);
}

}  // namespace
}  // namespace rtlgen::passtest
