// Memory lowering: banks, widths, depths, kinds and initial contents.
#include "memory_lowering.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileSnippet;

const MemoryBank* bank(const MemoryMap& m, const std::string& name) {
  for (const MemoryBank& b : m.banks)
    if (b.name == name) return &b;
  return nullptr;
}

TEST(MemoryLowering, ArrayOfMixedStructsSplitsIntoFieldBanks) {
  auto c = compileSnippet(
      "struct P { int x; short y; unsigned char z; };\n"
      "int top(P* p, int n) { int s = 0; for (int i = 0; i < n; ++i) { s += p[i].x + p[i].z; "
      "p[i].y = short(s); } return s; }\n",
      "top");
  const MemoryMap& m = c->result.memories;
  ASSERT_EQ(m.banks.size(), 3u);
  const MemoryBank* x = bank(m, "p_f0");
  const MemoryBank* y = bank(m, "p_f4");
  const MemoryBank* z = bank(m, "p_f6");
  ASSERT_TRUE(x && y && z);
  EXPECT_EQ(x->width, 32u);
  EXPECT_EQ(y->width, 16u);
  EXPECT_EQ(z->width, 8u);
  EXPECT_EQ(x->stride, 8u);
  EXPECT_TRUE(x->read);
  EXPECT_FALSE(x->written);
  EXPECT_TRUE(y->written);
  EXPECT_EQ(x->kind, MemoryKind::Port);
}

// A local struct of a 16-bit array and 32-bit sums: one object per field,
// every bank as wide as its widest access (no field truncated).
TEST(MemoryLowering, LocalStructOfMixedFieldsKeepsEveryWidth) {
  auto c = compileSnippet(
      "struct W { short t[8]; int sum; long long sq; };\n"
      "long long top(const short* in, int k) { W w; w.sum = 0; w.sq = 0;\n"
      "  for (int i = 0; i < 8; ++i) { w.t[i] = in[i]; w.sum += in[i]; w.sq += in[i] * in[i]; }\n"
      "  return w.t[k & 7] + w.sum * 3 + w.sq; }\n",
      "top");
  for (const MemoryBank& b : c->result.memories.banks) {
    if (b.kind == MemoryKind::Port) continue;
    EXPECT_EQ(b.width, 16u) << b.name;  // only the array stays in memory; the sums are registers
    EXPECT_EQ(b.depth, 8u) << b.name;
  }
}

// A global struct of mixed fields: one bank per field, each of its width.
TEST(MemoryLowering, GlobalStructOfMixedFieldsIsOneBankPerField) {
  auto c = compileSnippet(
      "struct W { short t[8]; int sum; };\nW g;\n"
      "int top(int k, int v) { g.t[k & 7] = short(v);\n  g.sum += v;\n  return g.sum + g.t[(k + 1) "
      "& 7]; }\n",
      "top");
  const MemoryBank* t = bank(c->result.memories, "g_t");
  const MemoryBank* sum = bank(c->result.memories, "g_sum");
  ASSERT_TRUE(t && sum);
  EXPECT_EQ(t->width, 16u);
  EXPECT_EQ(t->depth, 8u);
  EXPECT_EQ(sum->width, 32u);
  EXPECT_EQ(sum->depth, 1u);
}

// Where the fields cannot be separated (a global read as bytes), a mixed
// object is an error at the access, never a bank narrower than an access.
TEST(MemoryLowering, UnsplittableMixedObjectIsAnError) {
  std::string e = testing::compileError(
      "struct W { int sum; short t[8]; };\nW g;\n"
      "int top(int k, int v) { g.t[k & 7] = short(v);\n  g.sum += v;\n"
      "  return reinterpret_cast<const unsigned char*>(&g)[k & 15]; }\n",
      "top");
  EXPECT_NE(e.find("snippet.cpp:"), std::string::npos) << e;
  EXPECT_NE(e.find("error:"), std::string::npos) << e;
  EXPECT_NE(e.find("'g'"), std::string::npos) << e;
  EXPECT_NE(e.find("snippet.cpp:5: a run-time index of 'g' may reach several fields)"),
            std::string::npos)
      << e;
}

TEST(MemoryLowering, ConstantTableBecomesRomWithContents) {
  auto c = compileSnippet(
      "static const short t[5] = {1, -2, 3, -4, 5};\nint top(int i) { return t[i % 5]; }\n", "top");
  const MemoryBank* t = bank(c->result.memories, "t");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, MemoryKind::Rom);
  EXPECT_EQ(t->depth, 5u);
  EXPECT_EQ(t->addrWidth, 3u);
  ASSERT_EQ(t->init.size(), 5u);
  EXPECT_EQ(t->init[1].getSExtValue(), -2);
  EXPECT_EQ(t->init[4].getSExtValue(), 5);
  EXPECT_EQ(c->result.memories.totalBits(), 5u * 16u);
}

TEST(MemoryLowering, LocalArrayIsRamOfItsDeclaredSize) {
  auto c = compileSnippet(
      "int top(const unsigned char* d, int n) { int h[20]; for (int i = 0; i < 20; ++i) h[i] = 0;\n"
      "  for (int i = 0; i < n; ++i) h[d[i] % 20] += 1; int s = 0; for (int i = 0; i < 20; ++i) s "
      "= s * 3 + h[i]; return s; }\n",
      "top");
  const MemoryBank* h = bank(c->result.memories, "h");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->kind, MemoryKind::Ram);
  EXPECT_EQ(h->depth, 20u);
  EXPECT_EQ(h->width, 32u);
  EXPECT_TRUE(h->init.empty());
}

TEST(MemoryLowering, OddWidthIntegersKeepTheirWidth) {
  auto c = compileSnippet(
      "void top(const _BitInt(13)* a, unsigned _BitInt(130)* b, int n) {\n"
      "  for (int i = 0; i < n; ++i) b[i] = (unsigned _BitInt(130))a[i] << 100; }\n",
      "top");
  const MemoryBank* a = bank(c->result.memories, "a");
  const MemoryBank* b = bank(c->result.memories, "b");
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->width, 13u);
  EXPECT_EQ(a->stride, 2u);
  EXPECT_EQ(b->width, 130u);
  EXPECT_EQ(b->storeBytes, 17u);
}

TEST(MemoryLowering, OverlappingTypesUseByteLanes) {
  auto c = compileSnippet(
      "union U { unsigned w; unsigned char b[4]; };\n"
      "unsigned top(U* u, int i, unsigned char v) { u[i].b[1] = v; return u[i].w; }\n",
      "top");
  const MemoryBank* u = bank(c->result.memories, "u");
  ASSERT_TRUE(u);
  EXPECT_TRUE(u->byteLanes);
  EXPECT_EQ(u->width, 32u);
}

TEST(MemoryLowering, NoPointerIsLeftForTheScheduler) {
  auto c = compileSnippet(
      "void top(const int* a, int* b, int n) { for (const int* p = a; p != a + n; ++p) *b++ = *p * "
      "2; }\n",
      "top");
  EXPECT_EQ(c->result.optimizedIr.find("getelementptr"), std::string::npos)
      << c->result.optimizedIr;
  EXPECT_EQ(c->result.optimizedIr.find("load "), std::string::npos);
  EXPECT_NE(c->result.optimizedIr.find("navion.load.i32"), std::string::npos);
}

// One struct of bool/int/double arrays behind a pointer: one port per field
// at the field's byte offset, each with the stride of its own elements.
TEST(MemoryLowering, StructParameterOfMixedFieldsHasOnePortPerField) {
  auto c = compileSnippet(
      "struct S { bool touched[10]; int count; double diag[12]; };\n"
      "double top(S* s, int i) { if (!s->touched[i]) { s->touched[i] = true; ++s->count; }\n"
      "  s->diag[i] = s->diag[i] * 2.0; return s->diag[i + 1]; }\n",
      "top");
  const MemoryMap& m = c->result.memories;
  const MemoryBank* t = bank(m, "s_touched");
  const MemoryBank* n = bank(m, "s_count");
  const MemoryBank* d = bank(m, "s_diag");
  ASSERT_TRUE(t && n && d) << "banks: " << m.banks.size();
  EXPECT_EQ(t->residue, 0u);
  EXPECT_EQ(t->stride, 1u);
  EXPECT_EQ(t->width, 8u);
  EXPECT_EQ(n->residue, 12u);
  EXPECT_EQ(n->width, 32u);
  EXPECT_EQ(d->residue, 16u);
  EXPECT_EQ(d->stride, 8u);
  EXPECT_EQ(d->width, 64u);
  for (const MemoryBank* b : {t, n, d}) {
    EXPECT_EQ(b->kind, MemoryKind::Port);
    EXPECT_EQ(b->argIndex, 0);
    EXPECT_TRUE(b->read && b->written) << b->name;
  }
}

}  // namespace
}  // namespace rtlgen

namespace {

// Compiles `code` with --dual-port `ports`; the error message, or "" and the result in *out.
std::string compileDualPort(const std::string& code, const std::vector<std::string>& ports,
                            std::unique_ptr<rtlgen::testing::Compiled>* out = nullptr) {
  auto c = std::make_unique<rtlgen::testing::Compiled>();
  rtlgen::FrontendOptions fe;
  fe.sources = {rtlgen::testing::writeSnippet(code, "dual.cpp")};
  rtlgen::KernelOptions ko;
  ko.name = "m";
  ko.top = "k";
  ko.sources = fe.sources;
  ko.dualPorts = ports;
  try {
    c->result = rtlgen::compileKernel(fe, ko, *c->context);
  } catch (const rtlgen::CompileError& e) {
    return e.what();
  }
  if (out) *out = std::move(c);
  return "";
}

const char* kDualSnippet = R"(
extern "C" void k(const int* a, int* b, int* c, int n) {
  for (int i = 0; i < n; ++i) b[i] = b[i] + a[i];
  c[0] = n;
})";

}  // namespace

TEST(MemoryLowering, DualPortGivesTheNamedPortAWriteAddress) {
  std::unique_ptr<rtlgen::testing::Compiled> c;
  ASSERT_EQ(compileDualPort(kDualSnippet, {"b"}, &c), "");
  int dual = 0;
  for (const rtlgen::MemoryBank& b : c->result.memories.banks) {
    if (b.kind != rtlgen::MemoryKind::Port) continue;
    EXPECT_EQ(b.dualPort, b.name == "b") << b.name;
    dual += b.dualPort;
  }
  EXPECT_EQ(dual, 1);
  const std::string& v = c->result.verilog.text;
  EXPECT_NE(v.find("output reg  [31:0] b_waddr"), std::string::npos) << v.substr(0, 800);
  EXPECT_EQ(v.find("a_waddr"), std::string::npos);
  EXPECT_EQ(v.find("c_waddr"), std::string::npos);
  // Without the option: one port.
  std::unique_ptr<rtlgen::testing::Compiled> plain;
  ASSERT_EQ(compileDualPort(kDualSnippet, {}, &plain), "");
  EXPECT_EQ(plain->result.verilog.text.find("_waddr"), std::string::npos);
}

TEST(MemoryLowering, DualPortRejectsUnknownReadOnlyAndWriteOnlyPorts) {
  const std::string unknown = compileDualPort(kDualSnippet, {"z"});
  EXPECT_NE(unknown.find("--dual-port 'z': k has no memory port of that name (its ports: "),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find('b'), std::string::npos) << unknown;
  const std::string readOnly = compileDualPort(kDualSnippet, {"a"});
  EXPECT_NE(readOnly.find("--dual-port 'a': the port is only read"), std::string::npos) << readOnly;
  const std::string writeOnly = compileDualPort(kDualSnippet, {"c"});
  EXPECT_NE(writeOnly.find("--dual-port 'c': the port is only written"), std::string::npos)
      << writeOnly;
}
