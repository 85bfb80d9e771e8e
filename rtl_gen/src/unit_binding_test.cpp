// Operator binding: operations share library units only when the schedule
// keeps them apart, and as few units are used as the schedule allows.
#include "unit_binding.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileSnippet;

// Checks every pair of operations bound to one unit (the binding the emitter
// used) against the rules, from the schedule alone (the IR is gone after
// compileSnippet); returns the largest number of operations of one kind
// that start in one state (no binding can use fewer units of that kind).
std::map<std::string, size_t> checkBinding(const KernelResult& r, const UnitBinding& ub) {
  std::map<int, const LoopPipeline*> loopOf;
  for (const LoopPipeline& L : r.schedule.loops)
    if (L.iiAchieved > 0)
      for (int b : L.blocks) loopOf[b] = &L;
  // (owner, slot) of a start; owner -1 - header for loop blocks.
  auto slot = [&](int b, int i) {
    const OpSchedule& os = r.schedule.blocks[size_t(b)].ops[size_t(i)];
    auto it = loopOf.find(b);
    if (it == loopOf.end()) return std::make_pair(b, os.state);
    return std::make_pair(-1 - it->second->header, os.state % it->second->iiAchieved);
  };
  std::map<std::string, std::map<std::pair<int, int>, size_t>> perSlot;
  for (const BoundUnit& u : ub.units) {
    for (size_t x = 0; x < u.ops.size(); ++x) {
      auto [bx, ix] = u.ops[x];
      perSlot[u.kind][slot(bx, ix)]++;
      const OpSchedule& ox = r.schedule.blocks[size_t(bx)].ops[size_t(ix)];
      for (size_t y = x + 1; y < u.ops.size(); ++y) {
        auto [by, iy] = u.ops[y];
        const OpSchedule& oy = r.schedule.blocks[size_t(by)].ops[size_t(iy)];
        if (!u.iterative) {
          EXPECT_NE(slot(bx, ix), slot(by, iy)) << u.kind << ": two operations start in one state";
          continue;
        }
        EXPECT_FALSE(loopOf.count(bx) || loopOf.count(by))
            << u.kind << ": iterative unit shared in a pipelined loop";
        if (bx != by) continue;
        // (A quotient and a remainder started together: their operands are checked by the cosim
        // tests.)
        bool apart = ox.endState <= oy.state || oy.endState <= ox.state;
        bool pair = ox.state == oy.state;
        EXPECT_TRUE(apart || pair)
            << u.kind << ": busy intervals [" << ox.state << ", " << ox.endState << ") and ["
            << oy.state << ", " << oy.endState << ") overlap";
      }
    }
  }
  std::map<std::string, size_t> lower;
  for (auto& [kind, slots] : perSlot)
    for (auto& [s, n] : slots) lower[kind] = std::max(lower[kind], n);
  return lower;
}

size_t unitsOf(const UnitBinding& ub, const std::string& kind) {
  size_t n = 0;
  for (const BoundUnit& u : ub.units) n += u.kind == kind;
  return n;
}

TEST(UnitBinding, DependentMultipliesShareOneUnit) {
  auto c = compileSnippet(
      "double top(double a, double b, double c, double d) { return ((a * b) * c) * d; }\n", "top");
  const KernelResult& r = c->result;
  const UnitBinding& ub = r.verilog.binding;
  auto lower = checkBinding(r, ub);
  EXPECT_EQ(unitsOf(ub, "fp64_mul"), 1u);
  EXPECT_EQ(lower["fp64_mul"], 1u);
  EXPECT_EQ(r.verilog.stats.fp64Units, 1);
  EXPECT_EQ(r.verilog.stats.fp64Operations, 3);
}

TEST(UnitBinding, OperationsOfOneStateGetUnitsOfTheirOwn) {
  auto c = compileSnippet(
      "double top(double a, double b, double c, double d) { return a * b + c * d; }\n", "top");
  const KernelResult& r = c->result;
  const UnitBinding& ub = r.verilog.binding;
  auto lower = checkBinding(r, ub);
  EXPECT_EQ(unitsOf(ub, "fp64_mul"), 2u);
  EXPECT_EQ(lower["fp64_mul"], 2u);
  EXPECT_EQ(unitsOf(ub, "fp64_add"), 1u);
}

TEST(UnitBinding, IterativeDividersShareWhenTheirIntervalsDoNotOverlap) {
  // Two dependent divisions: the second starts after the first's result.
  auto c =
      compileSnippet("double top(double a, double b, double c) { return (a / b) / c; }\n", "top");
  const KernelResult& r = c->result;
  const UnitBinding& ub = r.verilog.binding;
  checkBinding(r, ub);
  EXPECT_EQ(unitsOf(ub, "fp64_div"), 1u);
  // Two independent divisions start together: two dividers.
  auto d =
      compileSnippet("double top(double a, double b, double c) { return a / b + a / c; }\n", "top");
  const UnitBinding& ud = d->result.verilog.binding;
  checkBinding(d->result, ud);
  EXPECT_EQ(unitsOf(ud, "fp64_div"), 2u);
}

TEST(UnitBinding, QuotientAndRemainderOfTheSameOperandsShareADivider) {
  auto c =
      compileSnippet("unsigned top(unsigned a, unsigned b) { return (a / b) ^ (a % b); }\n", "top");
  const KernelResult& r = c->result;
  const UnitBinding& ub = r.verilog.binding;
  checkBinding(r, ub);
  EXPECT_EQ(unitsOf(ub, "navion_div_32u"), 1u);
  ASSERT_EQ(ub.units.size(), 1u);
  EXPECT_EQ(ub.units[0].ops.size(), 2u);
  EXPECT_EQ(r.verilog.stats.dividers, 1);
}

TEST(UnitBinding, WithoutSharingEveryOperationHasAUnit) {
  auto c = compileSnippet(
      "double top(double a, double b, double c, double d) { return ((a * b) * c) * d; }\n", "top");
  const KernelResult& r = c->result;
  // Multiplies: bindUnits reads only the schedule, kinds and widths (the IR is gone).
  UnitBinding ub = bindUnits(r.cdfg, r.schedule, DelayModel{}, /*share=*/false);
  EXPECT_EQ(unitsOf(ub, "fp64_mul"), 3u);
}

TEST(UnitBinding, PipelinedLoopSharesAcrossSlotsOfTheII) {
  // II 3: the three chained multiplies (4 cycles each at 10 ns) of one
  // iteration start at offsets 0, 4, 8: slots 0, 1, 2 of the II, one unit.
  // At II 4 all three fall into slot 0 and need three units.
  auto c = compileSnippet(
      "void top(const double* x, double* y, int n) {\n"
      "#pragma clang loop pipeline_initiation_interval(3)\n"
      "  for (int i = 0; i < n; ++i) y[i] = ((x[i] * 1.5) * x[i]) * 0.25;\n"
      "}\n",
      "top");
  const KernelResult& r = c->result;
  ASSERT_FALSE(r.schedule.loops.empty());
  ASSERT_GT(r.schedule.loops[0].iiAchieved, 0) << r.schedule.loops[0].reason;
  const UnitBinding& ub = r.verilog.binding;
  auto lower = checkBinding(r, ub);
  EXPECT_EQ(r.schedule.loops[0].iiAchieved, 3);
  EXPECT_EQ(unitsOf(ub, "fp64_mul"), lower["fp64_mul"]);
  EXPECT_EQ(unitsOf(ub, "fp64_mul"), 1u);
}

}  // namespace
}  // namespace rtlgen
