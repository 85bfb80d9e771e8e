// register-sharing: two phases of 32-bit values never live at once. Without
// sharing six 32-bit registers hold them; with sharing two, and no register
// holds two values live out of the same state.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(RegisterSharingPass, TwoPhasesShareTwoRegisters) {
  auto shared = stateBefore("register-sharing", "two_phases.cpp", "two_phases");
  runAlone(*shared, "register-sharing");
  ASSERT_TRUE(shared->state.has(kFactRegisters));

  KernelOptions o;
  o.shareRegisters = false;
  auto own = stateBefore("register-sharing", "two_phases.cpp", "two_phases", o);
  runAlone(*own, "register-sharing");

  const RegisterPlan& s = shared->state.registers;
  const RegisterPlan& n = own->state.registers;
  const auto w32 = std::make_pair(32u, false);
  ASSERT_TRUE(s.pools.count(w32) && n.pools.count(w32)) << "no 32-bit values in registers";
  EXPECT_EQ(n.pools.at(w32).size(), 6u) << "32-bit registers without sharing";
  EXPECT_EQ(s.pools.at(w32).size(), 2u) << "32-bit registers with sharing";
  EXPECT_TRUE(n.shared.empty());
  EXPECT_LT(s.registerBits(), n.registerBits());
  EXPECT_EQ(s.needsReg.size(), n.needsReg.size());
  for (const auto& reg : s.pools.at(w32))
    for (size_t i = 0; i < reg.size(); ++i)
      for (size_t j = i + 1; j < reg.size(); ++j)
        for (const auto& [a0, a1] : s.live.at(reg[i]))
          for (const auto& [b0, b1] : s.live.at(reg[j]))
            EXPECT_TRUE(a1 < b0 || b1 < a0) << "values " << i << " and " << j << " both live";
}

TEST(RegisterSharingPass, NeedsTheFsm) {
  auto f = load("register-sharing", "two_phases.cpp", "two_phases");
  EXPECT_THROW(runAlone(*f, "register-sharing"), std::exception) << "ran without an FSM";
}

}  // namespace
}  // namespace rtlgen::passtest
