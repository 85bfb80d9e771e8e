// loop-pipelining: 'scale' (64 iterations) reaches its requested II 1 and
// its header block is modulo scheduled; 'divide' keeps the sequential
// schedule (its divider is not pipelined) and says why.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(LoopPipeliningPass, IiTableAndModuloScheduledHeader) {
  auto f = stateBefore("loop-pipelining", "pipe.cpp", "pipe");
  runAlone(*f, "loop-pipelining");
  const std::vector<LoopPipeline>& loops = f->state.result.schedule.loops;
  ASSERT_EQ(loops.size(), 2u);
  const LoopPipeline& scale = loops[0];
  EXPECT_EQ(scale.name, "scale");
  EXPECT_EQ(scale.iiRequested, 1);
  EXPECT_EQ(scale.iiAchieved, 1);
  EXPECT_EQ(scale.tripCount, 64);
  EXPECT_GE(scale.depth, 2) << "a multiply and a store: more than one cycle per iteration";
  ASSERT_GE(scale.header, 0);
  EXPECT_EQ(f->state.result.schedule.blocks[size_t(scale.header)].initiationInterval, 1);
  const LoopPipeline& divide = loops[1];
  EXPECT_EQ(divide.name, "divide");
  EXPECT_EQ(divide.iiAchieved, 0);
  EXPECT_EQ(divide.tripCount, -1);
  EXPECT_NE(divide.reason.find("divider"), std::string::npos) << divide.reason;
}

}  // namespace
}  // namespace rtlgen::passtest
