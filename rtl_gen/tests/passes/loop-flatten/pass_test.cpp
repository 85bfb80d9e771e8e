// loop-flatten: the nest marked NAVION_FLATTEN becomes one loop of rows x 8
// iterations; the unmarked nest stays two loops.
#include <llvm/Analysis/LoopInfo.h>
#include <llvm/IR/Dominators.h>

#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

int loopCount(llvm::Function& f) {
  llvm::DominatorTree dt(f);
  llvm::LoopInfo li(dt);
  return int(li.getLoopsInPreorder().size());
}

TEST(LoopFlattenPass, MarkedNestBecomesOneLoop) {
  auto f = stateBefore("loop-flatten", "nest.cpp", "nest");
  ASSERT_EQ(loopCount(*f->state.top), 4);
  runAlone(*f, "loop-flatten");
  EXPECT_EQ(loopCount(*f->state.top), 3) << "loops after flattening one nest";
  ASSERT_EQ(f->state.result.flattened.size(), 1u);
  const FlattenNote& n = f->state.result.flattened[0];
  EXPECT_EQ(n.name, "marked_rows");
  EXPECT_TRUE(n.flattened) << n.reason;
  EXPECT_EQ(n.innerTripCount, 8);
  EXPECT_NE(n.location.find("nest.cpp:10"), std::string::npos) << n.location;
}

}  // namespace
}  // namespace rtlgen::passtest
