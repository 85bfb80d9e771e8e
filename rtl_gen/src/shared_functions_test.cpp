// Which functions --no-inline-min-size keeps: called from two sites or more,
// large enough, and of a form the hierarchy takes as it is.
#include "shared_functions.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include <llvm/IR/Function.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include "diagnostics.h"
#include "frontend.h"
#include "hierarchy.h"
#include "test_support.h"

namespace rtlgen {
namespace {

// mix: a loop of three dependent multiplies (several states an iteration).
const char* kCode =
    "static unsigned mix(unsigned x, unsigned k) {\n"
    "  for (int i = 0; i < 8; ++i) {\n"
    "    x = (x ^ (x >> 15)) * 0x9e3779b1u;\n"
    "    x = (x ^ (x >> 13)) * 0x85ebca6bu + k;\n"
    "    x = (x ^ (x >> 16)) * 0xc2b2ae35u;\n"
    "  }\n"
    "  return x;\n}\n"
    "static unsigned once(unsigned x) {\n"
    "  for (int i = 0; i < 8; ++i) x = (x ^ (x >> 5)) * 0x85ebca6bu + 1u;\n"
    "  return x;\n}\n"
    "static unsigned tiny(unsigned x) { return x + 1; }\n"
    "unsigned counter;\n"
    "static unsigned counts(unsigned x) {\n"
    "  for (int i = 0; i < 8; ++i) { counter += x; x = x * 3u + 1u; }\n"
    "  return x;\n}\n"
    "static void fill(unsigned* p, unsigned v) {\n"
    "  for (int i = 0; i < 8; ++i) p[i] = v * 0x9e3779b1u + unsigned(i);\n}\n"
    "unsigned top(unsigned a, unsigned b, unsigned* out) {\n"
    "  unsigned r = mix(a, 1) + mix(b, 2) + mix(a ^ b, 3);\n"
    "  r += once(r) + tiny(a) + tiny(b) + counts(a) + counts(b);\n"
    "  fill(out, r); fill(out + 8, a);\n"
    "  return r;\n}\n";

std::set<std::string> kept(unsigned minSize) {
  llvm::LLVMContext context;
  FrontendOptions fe;
  fe.sources = {testing::writeSnippet(kCode, "shared.cpp")};
  std::unique_ptr<llvm::Module> m = compileToIr(fe, context);
  std::set<std::string> names;
  for (llvm::Function* f : keepSharedFunctions(*m, *findFunction(*m, "top"), minSize)) {
    EXPECT_TRUE(f->hasFnAttribute(kKeepSharedAttr));
    names.insert(sourceName(f));
  }
  return names;
}

TEST(SharedFunctions, KeepsOnlyLargeIntegerFunctionsOfSeveralCallSites) {
  // mix: three sites, integers. once: one site. tiny: too small. counts: a
  // mutable global. fill: a pointer parameter.
  EXPECT_EQ(kept(20), std::set<std::string>{"mix"});
  EXPECT_EQ(kept(1), (std::set<std::string>{"mix", "tiny"}));
  EXPECT_TRUE(kept(0).empty()) << "0 is off";
  EXPECT_TRUE(kept(100000).empty());
}

TEST(SharedFunctions, ACallInAPipelinedLoopStaysInlined) {
  // A sub-module's call would keep the loop from being pipelined.
  llvm::LLVMContext context;
  FrontendOptions fe;
  fe.sources = {
      testing::writeSnippet("static unsigned step(unsigned x) {\n"
                            "  for (int i = 0; i < 4; ++i) x = (x ^ (x >> 7)) * 0x9e3779b1u;\n"
                            "  return x;\n}\n"
                            "unsigned top(const unsigned* a, int n) {\n"
                            "  unsigned s = step(unsigned(n));\n"
                            "#pragma clang loop pipeline_initiation_interval(1)\n"
                            "  for (int i = 0; i < n; ++i) s += step(a[i]);\n"
                            "  return s;\n}\n",
                            "piped.cpp")};
  std::unique_ptr<llvm::Module> m = compileToIr(fe, context);
  EXPECT_TRUE(keepSharedFunctions(*m, *findFunction(*m, "top"), 1).empty());
}

TEST(SharedFunctions, KeptFunctionIsOneSubmoduleOfTheTop) {
  auto compile = [](unsigned minSize) {
    auto c = std::make_unique<testing::Compiled>();
    FrontendOptions fe;
    fe.sources = {testing::writeSnippet(kCode, "shared.cpp")};
    KernelOptions ko;
    ko.name = "m";
    ko.top = "top";
    ko.sources = fe.sources;
    ko.noInlineMinSize = minSize;
    c->result = compileKernel(fe, ko, *c->context);
    return c;
  };
  const auto inlined = compile(0);
  const auto shared = compile(20);
  EXPECT_TRUE(inlined->result.children.empty());
  ASSERT_EQ(shared->result.children.size(), 1u);
  EXPECT_EQ(shared->result.children[0].verilog.interface.moduleName, "m_mix");
  const std::string& v = shared->result.verilog.text;
  size_t instances = 0;
  for (size_t at = v.find("\n  m_mix u_"); at != std::string::npos;
       at = v.find("\n  m_mix u_", at + 1))
    ++instances;
  EXPECT_EQ(instances, 1u) << "one instance for mix's three calls";
  EXPECT_LT(shared->result.verilog.stats.states, inlined->result.verilog.stats.states)
      << "mix's states once, not per call site";
}

}  // namespace
}  // namespace rtlgen
