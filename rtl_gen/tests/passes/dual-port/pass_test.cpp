// dual-port: --dual-port bins gives the read-and-written port bins a write
// port of its own; the other banks keep one port; a read-only port is refused.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(DualPortPass, NamedPortGetsAWritePort) {
  KernelOptions o;
  o.dualPorts = {"bins"};
  auto f = stateBefore("dual-port", "rmw.cpp", "rmw", o);
  runAlone(*f, "dual-port");
  int dual = 0;
  for (const MemoryBank& b : f->state.result.memories.banks) {
    dual += b.dualPort;
    EXPECT_EQ(b.dualPort, b.name == "bins") << b.name;
  }
  EXPECT_EQ(dual, 1);
}

TEST(DualPortPass, ReadOnlyPortIsRefused) {
  KernelOptions o;
  o.dualPorts = {"in"};
  auto f = stateBefore("dual-port", "arrays.cpp", "arrays", o);
  try {
    runAlone(*f, "dual-port");
    FAIL() << "a read-only port was made dual-port";
  } catch (const CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("in"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rtlgen::passtest
