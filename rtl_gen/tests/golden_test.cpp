// Golden Verilog of representative kernels (the same kernels are simulated in
// the cosim tests). A change in the generated text fails here and is
// reviewed; regenerate on purpose with
//   cmake --build <build> --target rtl_gen_update_golden
// (which runs this test with RTL_GEN_UPDATE_GOLDEN=1).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <llvm/IR/LLVMContext.h>

#include "kernel_compiler.h"

namespace rtlgen {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Golden : public ::testing::TestWithParam<const char*> {};

TEST_P(Golden, VerilogMatches) {
  const std::string k = GetParam();
  FrontendOptions fe;
  fe.sources = {std::string(RTL_GEN_KERNELS_DIR) + "/" + k + ".cpp"};
  fe.includeDirs = {RTL_GEN_KERNELS_DIR};
  KernelOptions ko;
  ko.name = k;
  ko.top = k;
  ko.sources = fe.sources;
  llvm::LLVMContext ctx;
  KernelResult r = compileKernel(fe, ko, ctx);
  const std::string path = std::string(RTL_GEN_GOLDEN_DIR) + "/" + k + ".v";
  if (const char* update = std::getenv("RTL_GEN_UPDATE_GOLDEN");
      update && std::string(update) == "1") {
    std::ofstream(path) << r.verilog.text;
    std::printf("updated %s\n", path.c_str());
    return;
  }
  const std::string golden = readFile(path);
  ASSERT_FALSE(golden.empty()) << path << " is missing; run the rtl_gen_update_golden target";
  if (golden != r.verilog.text) {
    // Name the first differing line.
    std::istringstream a(golden), b(r.verilog.text);
    std::string la, lb;
    int line = 1;
    while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
    FAIL() << k << ".v differs from " << path << " at line " << line << ":\n  golden:    " << la
           << "\n  generated: " << lb;
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, Golden,
                         ::testing::Values("arith_mix", "switch_case", "struct_array", "global_rom",
                                           "div_rem"));

}  // namespace
}  // namespace rtlgen
