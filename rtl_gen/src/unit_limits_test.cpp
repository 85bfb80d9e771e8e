// Binary64 unit limits: parsing of --fp64-units, and the schedules under a
// limit: never more operations of a class per state (sequential) or per II
// slot (pipelined) than units, the binding within the limit, and the
// unlimited schedule unchanged.
#include "unit_limits.h"

#include <gtest/gtest.h>

#include <map>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileSnippet;

size_t unitsOf(const KernelResult& r, const std::string& kind) {
  size_t n = 0;
  for (const BoundUnit& u : r.verilog.binding.units) n += u.kind == kind;
  return n;
}

// Largest number of operations of `kind` starting in one state of a block
// (sequential) or one slot of a pipelined loop.
int peakStarts(const KernelResult& r, OpKind a, OpKind b) {
  std::map<std::pair<int, int>, int> n;
  int peak = 0;
  for (size_t k = 0; k < r.cdfg.blocks.size(); ++k) {
    const BlockSchedule& bs = r.schedule.blocks[k];
    for (size_t i = 0; i < bs.ops.size(); ++i) {
      const OpKind kind = r.cdfg.blocks[k].ops[i].kind;
      if (kind != a && kind != b) continue;
      const int s =
          bs.initiationInterval > 0 ? bs.ops[i].state % bs.initiationInterval : bs.ops[i].state;
      peak = std::max(peak, ++n[{int(k), s}]);
    }
  }
  return peak;
}

TEST(UnitLimits, ParsesClassesAndRejectsBadItems) {
  UnitLimits l;
  std::string why;
  ASSERT_TRUE(parseUnitLimits("add=2,mul=3,div=1,sqrt=4", l, why)) << why;
  EXPECT_EQ(l.max[int(UnitClass::Add)], 2);
  EXPECT_EQ(l.max[int(UnitClass::Mul)], 3);
  EXPECT_EQ(l.max[int(UnitClass::Div)], 1);
  EXPECT_EQ(l.max[int(UnitClass::Sqrt)], 4);
  EXPECT_EQ(l.of(OpKind::FSub), 2);
  EXPECT_EQ(l.of(OpKind::FCmp), 0);
  EXPECT_EQ(l.of(OpKind::Mul), 0);  // integer multipliers are not limited

  UnitLimits keep = l;
  EXPECT_FALSE(parseUnitLimits("mul=2,fma=1", l, why));
  EXPECT_NE(why.find("unknown unit class 'fma'"), std::string::npos) << why;
  EXPECT_FALSE(parseUnitLimits("mul", l, why));
  EXPECT_NE(why.find("'mul' is not CLASS=N"), std::string::npos) << why;
  EXPECT_FALSE(parseUnitLimits("add=-1", l, why));
  EXPECT_NE(why.find("'add=-1'"), std::string::npos) << why;
  EXPECT_FALSE(parseUnitLimits("add=2x", l, why));
  EXPECT_NE(why.find("'add=2x'"), std::string::npos) << why;
  for (int c = 0; c < kUnitClasses; ++c)
    EXPECT_EQ(l.max[c], keep.max[c]) << "a failed parse changed the limits";
  ASSERT_TRUE(parseUnitLimits("", l, why));
  for (int c = 0; c < kUnitClasses; ++c)
    EXPECT_EQ(l.max[c], keep.max[c]) << "an empty list changed the limits";
  for (int c = 0; c < kUnitClasses; ++c)
    EXPECT_EQ(UnitLimits{}.max[c], 0) << "a default limit is not 0 (none)";
}

// Scalar operands (a port delivers one array element per state).
const char* kProducts =
    "double top(double a, double b, double c, double d, double e, double f, double g, double h) {\n"
    "  return ((a * b + c * d) + (e * f + g * h)) + ((a * h + b * g) + (c * f + d * e));\n"
    "}\n";

TEST(UnitLimits, SequentialBlockKeepsToTheMultiplierLimit) {
  auto free = compileSnippet(kProducts, "top");
  UnitLimits lim;
  lim.max[int(UnitClass::Mul)] = 2;
  lim.max[int(UnitClass::Add)] = 1;
  auto capped = compileSnippet(kProducts, "top", 10.0, lim);
  const KernelResult &f = free->result, &c = capped->result;
  EXPECT_GT(unitsOf(f, "fp64_mul"), 2u)
      << "the unlimited schedule should start more than two products at once";
  EXPECT_LE(peakStarts(c, OpKind::FMul, OpKind::FMul), 2);
  EXPECT_LE(peakStarts(c, OpKind::FAdd, OpKind::FSub), 1);
  EXPECT_EQ(unitsOf(c, "fp64_mul"), 2u);
  EXPECT_EQ(unitsOf(c, "fp64_add"), 1u);
  EXPECT_GT(c.schedule.totalStates(), f.schedule.totalStates()) << "fewer units take more states";
  EXPECT_EQ(c.verilog.stats.fp64Operations, f.verilog.stats.fp64Operations);
}

TEST(UnitLimits, IterativeUnitsAreBusyForTheirLatency) {
  const char* code =
      "double top(double a, double b, double c, double d) { return a / b + c / d; }\n";
  auto free = compileSnippet(code, "top");
  UnitLimits lim;
  lim.max[int(UnitClass::Div)] = 1;
  auto capped = compileSnippet(code, "top", 10.0, lim);
  EXPECT_EQ(unitsOf(free->result, "fp64_div"), 2u);
  EXPECT_EQ(unitsOf(capped->result, "fp64_div"), 1u);
  // The second quotient starts once the first is done: 16 cycles at 10 ns.
  std::vector<OpSchedule> divs;
  const KernelResult& r = capped->result;
  for (size_t k = 0; k < r.cdfg.blocks.size(); ++k)
    for (size_t i = 0; i < r.cdfg.blocks[k].ops.size(); ++i)
      if (r.cdfg.blocks[k].ops[i].kind == OpKind::FDiv) divs.push_back(r.schedule.blocks[k].ops[i]);
  ASSERT_EQ(divs.size(), 2u);
  EXPECT_GE(std::abs(divs[1].state - divs[0].state), divs[0].endState - divs[0].state);
}

TEST(UnitLimits, PipelinedLoopTakesItsIIFromTheLimit) {
  const char* code =
      "void top(const double* a, const double* b, double* y, int n) {\n"
      "#pragma clang loop pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) y[i] = (a[i] * b[i] + a[i] * a[i]) + b[i] * b[i];\n"
      "}\n";
  auto free = compileSnippet(code, "top");
  UnitLimits lim;
  lim.max[int(UnitClass::Mul)] = 1;
  auto capped = compileSnippet(code, "top", 10.0, lim);
  ASSERT_EQ(free->result.schedule.loops.size(), 1u);
  ASSERT_EQ(capped->result.schedule.loops.size(), 1u);
  const LoopPipeline &lf = free->result.schedule.loops[0], &lc = capped->result.schedule.loops[0];
  EXPECT_EQ(lf.iiAchieved, 1);
  EXPECT_EQ(lc.resMII, 3) << lc.reason;
  EXPECT_EQ(lc.iiAchieved, 3) << lc.reason;
  EXPECT_NE(lc.reason.find("unit limit: 3 fp64 mul operations per iteration on 1 units"),
            std::string::npos)
      << lc.reason;
  EXPECT_EQ(unitsOf(capped->result, "fp64_mul"), 1u);
  EXPECT_EQ(unitsOf(free->result, "fp64_mul"), 3u);
  EXPECT_LE(peakStarts(capped->result, OpKind::FMul, OpKind::FMul), 1);
}

}  // namespace
}  // namespace rtlgen
