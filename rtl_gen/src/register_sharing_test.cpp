// Register sharing: registers and pools with sharing against one register
// per value, live ranges of the values that share, and the printer's
// declarations and register bits following the plan.
#include "register_sharing.h"

#include <gtest/gtest.h>

#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include "kernel_compiler.h"
#include "verilog_emitter.h"

namespace rtlgen {
namespace {

struct Compiled {
  std::unique_ptr<llvm::LLVMContext> context = std::make_unique<llvm::LLVMContext>();
  std::unique_ptr<llvm::Module> module;  // the CDFG points into it
  KernelOptions options;
  KernelResult result;
};

std::unique_ptr<Compiled> compileFile(const std::string& file, const std::string& top) {
  auto c = std::make_unique<Compiled>();
  FrontendOptions fe;
  fe.sources = {std::string(RTL_GEN_PASSES_DIR) + "/" + file};
  fe.includeDirs = {NAVION_HLS_INCLUDE_DIR};
  c->options.name = "m";
  c->options.top = top;
  c->options.delay.clockNs = 10.0;
  c->options.sources = fe.sources;
  c->module = compileToIr(fe, *c->context);
  c->result = compileModule(*c->module, c->options);
  return c;
}

bool overlap(const std::vector<std::pair<int, int>>& a, const std::vector<std::pair<int, int>>& b) {
  for (auto [alo, ahi] : a)
    for (auto [blo, bhi] : b)
      if (alo <= bhi && blo <= ahi) return true;
  return false;
}

TEST(RegisterSharing, ValuesNeverLiveAtOnceShareARegister) {
  auto c = compileFile("register-sharing/two_phases.cpp", "two_phases");
  const Cdfg& g = c->result.cdfg;
  const Schedule& s = c->result.schedule;
  const FsmPlan fsm = buildFsm(g, s);
  const RegisterPlan own = planRegisters(g, s, fsm, false);
  const RegisterPlan shared = planRegisters(g, s, fsm, true);

  // Without sharing: one register per value that needs one, and per phi.
  size_t phis = 0;
  for (const CdfgBlock& b : g.blocks) phis += b.phis.size();
  EXPECT_EQ(own.registerCount(), own.needsReg.size() + phis);
  for (const auto& [key, regs] : own.pools)
    for (const auto& r : regs) EXPECT_EQ(r.size(), 1u) << "width " << key.first;
  EXPECT_TRUE(own.shared.empty());
  EXPECT_TRUE(own.sharedValue.empty());

  // The same values need registers either way; with sharing fewer hold them.
  EXPECT_EQ(shared.needsReg, own.needsReg);
  const auto w32 = std::make_pair(32u, false);
  ASSERT_TRUE(own.pools.count(w32) && shared.pools.count(w32)) << "no 32-bit values in registers";
  const size_t ownW32 = own.pools.at(w32).size(), sharedW32 = shared.pools.at(w32).size();
  // Per phase two sums held one state each and a load held two states: six
  // values, the sums in one register and the loads in another.
  EXPECT_EQ(ownW32, 6u);
  EXPECT_EQ(sharedW32, 2u);
  EXPECT_LT(shared.registerBits(), own.registerBits());

  // Every value is in exactly one register; the values of a register are
  // never live out of the same state.
  size_t placed = 0;
  for (const auto& [key, regs] : shared.pools)
    for (size_t r = 0; r < regs.size(); ++r) {
      placed += regs[r].size();
      for (size_t i = 0; i < regs[r].size(); ++i)
        for (size_t j = i + 1; j < regs[r].size(); ++j)
          EXPECT_FALSE(overlap(shared.live.at(regs[r][i]), shared.live.at(regs[r][j])))
              << "register " << r << " of width " << key.first << ": values " << i << " and " << j;
      // A register of several values is in `shared` and all its values in sharedValue/sharedPhi.
      const bool several = regs[r].size() > 1;
      const auto& map = key.second ? shared.sharedPhi : shared.sharedValue;
      for (const llvm::Instruction* v : regs[r]) {
        EXPECT_EQ(map.count(v), several ? 1u : 0u);
        if (several) EXPECT_EQ(map.at(v), std::make_pair(key.first, r));
      }
    }
  EXPECT_EQ(placed, own.registerCount());
  size_t severalW32 = 0;
  for (const auto& r : shared.pools.at(w32)) severalW32 += r.size() > 1;
  int ordinal = 0;
  for (const SharedRegister& r : shared.shared)
    if (r.width == 32 && !r.phi) EXPECT_EQ(r.ordinal, ordinal++);
  EXPECT_EQ(size_t(ordinal), severalW32);
  ASSERT_GT(severalW32, 0u);

  // The printer declares the plan: the shared registers by name, and as many
  // register bits fewer as the plan saves.
  EmitOptions eo;
  eo.moduleName = "m";
  eo.sourceDescription = "two_phases.cpp (top two_phases)";
  eo.shareRegisters = true;
  const VerilogModule withSharing =
      emitVerilog(g, s, c->result.memories, c->options.delay, fsm, shared, eo);
  eo.shareRegisters = false;
  const VerilogModule without =
      emitVerilog(g, s, c->result.memories, c->options.delay, fsm, own, eo);
  EXPECT_NE(withSharing.text.find("  reg [31:0] rq_w32_0;\n"), std::string::npos);
  EXPECT_EQ(without.text.find("rq_w32_"), std::string::npos);
  EXPECT_EQ(without.stats.registerBits - withSharing.stats.registerBits,
            own.registerBits() - shared.registerBits());
  EXPECT_EQ(withSharing.text, c->result.verilog.text)
      << "the compile's module and the one from the plans differ";
}

}  // namespace
}  // namespace rtlgen
