#include "delay_model.h"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace rtlgen {
namespace {

TEST(DelayModel, GrowsWithWidth) {
  DelayModel m;
  EXPECT_LT(m.timing(OpKind::Add, 8).delayNs, m.timing(OpKind::Add, 64).delayNs);
  EXPECT_LT(m.timing(OpKind::Shl, 8).delayNs, m.timing(OpKind::Shl, 64).delayNs);
  EXPECT_EQ(m.timing(OpKind::Trunc, 64).delayNs, 0.0);  // wiring only
}

TEST(DelayModel, MultiCycleOperators) {
  DelayModel m;
  EXPECT_EQ(m.timing(OpKind::Mul, 8).latency, 0u);   // narrow: combinational, chained
  EXPECT_EQ(m.timing(OpKind::Mul, 32).latency, 1u);  // pipelined library unit
  m.clockNs = 2.0;
  EXPECT_GE(m.timing(OpKind::Mul, 64).latency, 5u);  // more stages at a faster clock
  EXPECT_EQ(m.timing(OpKind::UDiv, 16).latency, 17u);
  EXPECT_EQ(m.timing(OpKind::Load, 32).latency, 1u);  // synchronous RAM read
}

// The binary64 units' latencies must be those the library documents and its
// co-simulation checks (rtl_gen/lib/fp64/fp64_units.json), at every clock.
TEST(DelayModel, Fp64LatenciesMatchTheUnitTable) {
  std::ifstream in(RTL_GEN_FP64_UNITS);
  ASSERT_TRUE(in) << RTL_GEN_FP64_UNITS;
  const nlohmann::json table = nlohmann::json::parse(in);
  struct Kind {
    OpKind kind;
    const char* module;
    const char* param;
  };
  const Kind kinds[] = {
      {OpKind::FAdd, "fp64_add", "LATENCY"}, {OpKind::FMul, "fp64_mul", "LATENCY"},
      {OpKind::FDiv, "fp64_div", "BITS"},    {OpKind::FSqrt, "fp64_sqrt", "BITS"},
      {OpKind::FCmp, "fp64_cmp", ""},        {OpKind::FFromInt, "fp64_from_int", ""},
      {OpKind::FToInt, "fp64_to_int", ""},   {OpKind::FFromF32, "fp64_from_f32", ""},
      {OpKind::FToF32, "fp64_to_f32", ""}};
  for (double clock : {4.0, 6.0, 10.0, 16.0, 30.0}) {
    DelayModel m;
    m.clockNs = clock;
    for (const Kind& k : kinds) {
      DelayModel::Fp64Unit u = m.fp64Unit(k.kind);
      int found = 0;
      for (const auto& e : table["units"]) {
        if (e["module"] != k.module) continue;
        if (*k.param && e["params"][k.param] != u.param) continue;
        EXPECT_EQ(e["latency"].get<unsigned>(), u.latency) << k.module << " at " << clock << " ns";
        ++found;
      }
      EXPECT_GE(found, 1) << k.module << " param " << u.param << " is not in the unit table";
      EXPECT_EQ(m.timing(k.kind, 64).latency, u.latency);
    }
  }
  DelayModel m;  // 10 ns: the stage must fit 80 % of the period
  EXPECT_EQ(m.fp64Unit(OpKind::FAdd).latency, 2u);
  EXPECT_EQ(m.fp64Unit(OpKind::FMul).latency, 4u);
  EXPECT_EQ(m.fp64Unit(OpKind::FDiv).latency, 16u);
  EXPECT_EQ(m.fp64Unit(OpKind::FSqrt).latency, 30u);
}

}  // namespace
}  // namespace rtlgen
