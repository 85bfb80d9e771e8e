// wrapper: rtl::sig is declared with the kernel's signature and defined in
// the source, which drives the Verilated model of the module.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

TEST(WrapperPass, DeclaresAndDrivesTheModel) {
  KernelOptions o;
  o.name = "sig_m";
  auto f = stateBefore("wrapper", "sig.cpp", "sig", o);
  runAlone(*f, "wrapper");
  const WrapperFiles& w = f->state.result.wrapper;
  EXPECT_NE(w.header.find("namespace rtl {"), std::string::npos);
  EXPECT_NE(
      w.header.find("int64_t sig(navion::rtl::id<int> gain, navion::rtl::id<short const*> samples, "
                    "navion::rtl::id<int (&) [8]> out);"),
      std::string::npos)
      << w.header;
  EXPECT_NE(w.header.find("std::uint64_t sig_cycles();"), std::string::npos);
  EXPECT_NE(w.source.find("#include \"sig_m_rtl.h\""), std::string::npos);
  EXPECT_NE(w.source.find("#include \"Vsig_m.h\""), std::string::npos);
}

}  // namespace
}  // namespace rtlgen::passtest
