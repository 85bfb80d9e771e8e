// The FSM structure: states per block, a pipelined loop as one node, and the
// state encoding the printed module declares.
#include "fsm_builder.h"

#include <gtest/gtest.h>

#include <llvm/IR/BasicBlock.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include "kernel_compiler.h"
#include "naming.h"

namespace rtlgen {
namespace {

struct Compiled {
  std::unique_ptr<llvm::LLVMContext> context = std::make_unique<llvm::LLVMContext>();
  std::unique_ptr<llvm::Module> module;  // the CDFG points into it
  KernelResult result;
};

std::unique_ptr<Compiled> compileFile(const std::string& file, const std::string& top) {
  auto c = std::make_unique<Compiled>();
  FrontendOptions fe;
  fe.sources = {std::string(RTL_GEN_PASSES_DIR) + "/" + file};
  fe.includeDirs = {NAVION_HLS_INCLUDE_DIR};
  KernelOptions ko;
  ko.name = "m";
  ko.top = top;
  ko.delay.clockNs = 10.0;
  ko.sources = fe.sources;
  c->module = compileToIr(fe, *c->context);
  c->result = compileModule(*c->module, ko);
  return c;
}

TEST(FsmBuilder, StatesPerBlockAndPipelinedLoopAsOneNode) {
  auto c = compileFile("fsm/fsm_loops.cpp", "fsm_loops");
  const Cdfg& g = c->result.cdfg;
  const Schedule& s = c->result.schedule;
  const FsmPlan f = buildFsm(g, s);

  // S_IDLE, every block's states, S_DONE.
  int blockStates = 0;
  for (const BlockSchedule& b : s.blocks) blockStates += b.numStates;
  EXPECT_EQ(f.numStates, blockStates + 2);
  ASSERT_EQ(f.stateNames.size(), size_t(f.numStates));
  EXPECT_EQ(f.stateNames.front(), "S_IDLE");
  EXPECT_EQ(f.stateNames.back(), "S_DONE");
  EXPECT_EQ(f.doneState, f.numStates - 1);
  EXPECT_GE(1 << f.stateWidth, f.numStates);
  EXPECT_LT(1 << (f.stateWidth - 1), f.numStates);

  // One loop pipelined ("scale"), the other ("sum") on the list schedule.
  ASSERT_EQ(f.pipes.size(), 1u) << "pipelined loops of fsm_loops.cpp";
  const LoopPipeline& L = *f.pipes[0];
  EXPECT_EQ(L.name, "scale");
  EXPECT_EQ(L.iiAchieved, 1);
  const size_t nb = g.blocks.size();
  for (size_t b = 0; b < nb; ++b) {
    const bool inLoop = L.contains(int(b));
    EXPECT_EQ(f.blockLoop[b], inLoop ? 0 : -1) << "block " << b;
    EXPECT_EQ(f.nodeOf(int(b)), inLoop ? nb : b) << "block " << b;
    if (inLoop) {
      EXPECT_EQ(f.firstState[b], f.firstState[size_t(L.header)]) << "block " << b;
      continue;
    }
    // A block's states are consecutive and named after it.
    EXPECT_EQ(f.lastState(int(b)), s.blocks[b].numStates - 1);
    const std::string bn = "S_" + verilogIdentifier(g.blocks[b].bb->getName().str(), "bb") + "_";
    for (int k = 0; k <= f.lastState(int(b)); ++k)
      EXPECT_EQ(f.stateOf(int(b), k).rfind(bn, 0), 0u) << f.stateOf(int(b), k) << " of block " << b;
  }
  // The loop node spans the header's II states; its edges into itself are left out.
  EXPECT_EQ(f.nodeLast(nb) - f.nodeFirst(nb) + 1, L.iiAchieved);
  ASSERT_EQ(f.nodeCount(), nb + 1);
  const std::vector<size_t>& loopPreds = f.nodePreds[nb];
  EXPECT_EQ(std::count(loopPreds.begin(), loopPreds.end(), nb), 0);
  EXPECT_FALSE(loopPreds.empty());
  for (size_t p : loopPreds) EXPECT_LT(p, nb) << "a predecessor of the loop node";
  // The non-pipelined loop's header has its latch among its predecessors.
  bool selfLoop = false;
  for (size_t b = 0; b < nb; ++b)
    for (size_t p : f.nodePreds[b]) selfLoop = selfLoop || (p >= b && p < nb);
  EXPECT_TRUE(selfLoop) << "no back edge found outside the pipelined loop";

  // The printed module declares exactly this encoding.
  const std::string& v = c->result.verilog.text;
  EXPECT_EQ(c->result.verilog.stats.states, f.numStates);
  for (int i = 0; i < f.numStates; ++i) {
    const std::string w = std::to_string(f.stateWidth);
    const std::string decl = "  localparam [" + std::to_string(f.stateWidth - 1) + ":0] " +
                             f.stateNames[size_t(i)] + " = " + w + "'d" + std::to_string(i) + ";\n";
    EXPECT_NE(v.find(decl), std::string::npos) << "missing: " << decl;
  }
}

}  // namespace
}  // namespace rtlgen
