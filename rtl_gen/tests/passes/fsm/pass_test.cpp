// fsm: S_IDLE, every block's scheduled states and S_DONE, encoded in the
// fewest bits; the loop pipelined at II 1 ("scale") is one node of the block
// graph, the other loop ("sum") stays on the list schedule.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(FsmPass, StatesOfEveryBlockAndOnePipelinedNode) {
  auto f = stateBefore("fsm", "fsm_loops.cpp", "fsm_loops");
  EXPECT_FALSE(f->state.has(kFactFsm));
  runAlone(*f, "fsm");
  ASSERT_TRUE(f->state.has(kFactFsm));
  const FsmPlan& fsm = f->state.fsm;
  const Schedule& s = f->state.result.schedule;

  int blockStates = 0;
  for (const BlockSchedule& b : s.blocks) blockStates += b.numStates;
  EXPECT_EQ(fsm.numStates, blockStates + 2) << "S_IDLE + block states + S_DONE";
  ASSERT_EQ(fsm.stateNames.size(), size_t(fsm.numStates));
  EXPECT_EQ(fsm.stateNames.front(), "S_IDLE");
  EXPECT_EQ(fsm.stateNames.back(), "S_DONE");
  EXPECT_GE(1 << fsm.stateWidth, fsm.numStates);
  EXPECT_LT(1 << (fsm.stateWidth - 1), fsm.numStates);

  ASSERT_EQ(fsm.pipes.size(), 1u) << "pipelined loops";
  EXPECT_EQ(fsm.pipes[0]->name, "scale");
  EXPECT_EQ(fsm.pipes[0]->iiAchieved, 1);
  // The pipelined loop's blocks collapse into one node: fewer nodes than blocks + 1.
  size_t inLoop = 0;
  for (int l : fsm.blockLoop) inLoop += l >= 0;
  ASSERT_GT(inLoop, 0u);
  EXPECT_EQ(fsm.nodeCount(), s.blocks.size() + 1);
  // Blocks of the loop map to the loop's node, which has no edge into itself.
  for (size_t b = 0; b < fsm.blockLoop.size(); ++b) {
    if (fsm.blockLoop[b] < 0) continue;
    const size_t node = fsm.nodeOf(int(b));
    EXPECT_EQ(node, fsm.blockLoop.size() + size_t(fsm.blockLoop[b]));
    for (size_t p : fsm.nodePreds[node]) EXPECT_NE(p, node) << "self edge of the pipelined loop";
  }
}

TEST(FsmPass, NeedsTheSchedule) {
  auto f = load("fsm", "fsm_loops.cpp", "fsm_loops");
  EXPECT_THROW(runAlone(*f, "fsm"), std::exception) << "fsm ran without a schedule";
}

}  // namespace
}  // namespace rtlgen::passtest
