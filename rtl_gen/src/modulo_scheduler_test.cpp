// Modulo scheduling: RecMII of known recurrences (derived from the delay
// model's latencies), ResMII from the memory ports a loop body needs, the
// II achieved against the II asked, and the loops that keep the sequential
// schedule.
#include "modulo_scheduler.h"

#include <gtest/gtest.h>

#include "scheduler.h"
#include "test_support.h"

namespace rtlgen {
namespace {

using testing::compileSnippet;

const LoopPipeline& onlyLoop(const testing::Compiled& c) {
  EXPECT_EQ(c.result.schedule.loops.size(), 1u);
  return c.result.schedule.loops.at(0);
}

std::string hashKernel(int ii, const char* type) {
  return std::string("#include <cstdint>\n") + type + " top(const " + type + "* a, int n) {\n  " +
         type + " h = 7;\n#pragma clang loop pipeline_initiation_interval(" + std::to_string(ii) +
         ")\n  for (int i = 0; i < n; ++i) h = h * 0x9e3779b1u + a[i];\n  return h;\n}\n";
}

TEST(ModuloScheduler, RecurrenceThroughAMultiplierIsItsLatencyPlusOne) {
  for (double clock : {10.0, 4.0}) {
    for (const char* type : {"uint32_t", "uint64_t"}) {
      auto c = compileSnippet(hashKernel(1, type), "top", clock);
      const LoopPipeline& L = onlyLoop(*c);
      DelayModel m;
      m.clockNs = clock;
      const unsigned w = std::string(type) == "uint32_t" ? 32 : 64;
      // h -> mul (latency cycles) -> add chained in the cycle the product
      // appears -> written for the next iteration at the end of that cycle.
      const int expected = int(m.timing(OpKind::Mul, w).latency) + 1;
      EXPECT_EQ(L.recMII, expected) << type << " at " << clock << " ns";
      EXPECT_EQ(L.iiAchieved, expected) << type << " at " << clock << " ns";
      EXPECT_NE(L.reason.find("recurrence"), std::string::npos) << L.reason;
    }
  }
}

TEST(ModuloScheduler, ChainedRecurrenceFitsOneCycle) {
  auto c = compileSnippet(
      "int top(const int* a, int n) { int s = 0;\n#pragma clang loop "
      "pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) s = (s ^ a[i]) + (s >> 3);\n  return s; }\n",
      "top");
  const LoopPipeline& L = onlyLoop(*c);
  EXPECT_EQ(L.recMII, 1);
  EXPECT_EQ(L.resMII, 1);
  EXPECT_EQ(L.iiAchieved, 1);
  EXPECT_TRUE(L.reason.empty()) << L.reason;
  // A new iteration every cycle: one FSM state for the loop.
  EXPECT_EQ(c->result.schedule.blocks[size_t(L.header)].numStates, 1);
}

TEST(ModuloScheduler, ResMIIIsTheAccessesOfTheBusiestPort) {
  for (int reads : {2, 3, 4}) {
    std::string sum;
    for (int k = 0; k < reads; ++k)
      sum += std::string(k ? " + " : "") + "a[" + std::to_string(reads) + " * i + " +
             std::to_string(k) + "]";
    auto c = compileSnippet(
        "int top(const int* a, int* b, int n) {\n#pragma clang loop "
        "pipeline_initiation_interval(1)\n"
        "  for (int i = 0; i < n; ++i) b[i] = " +
            sum + ";\n  return 0; }\n",
        "top");
    const LoopPipeline& L = onlyLoop(*c);
    EXPECT_EQ(L.resMII, reads) << L.reason;
    EXPECT_EQ(L.iiAchieved, reads);
    EXPECT_NE(L.reason.find("memory port: 'a' has " + std::to_string(reads) + " accesses"),
              std::string::npos)
        << L.reason;
  }
}

TEST(ModuloScheduler, AccessesOfExclusiveBranchesShareThePort) {
  auto c = compileSnippet(
      "int top(const int* a, const int* m, int n) { int s = 0;\n#pragma clang loop "
      "pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) { if (m[i] & 1) s += a[i]; else s -= a[n - 1 - i]; }\n  "
      "return s; }\n",
      "top");
  const LoopPipeline& L = onlyLoop(*c);
  EXPECT_EQ(L.resMII, 1) << L.reason;
  EXPECT_EQ(L.iiAchieved, 1) << L.reason;
}

TEST(ModuloScheduler, LocalRamGetsAReadAndAWritePort) {
  // One read and one write of the same local array per iteration: both ports
  // of the RAM are used, ResMII 1; the read-modify-write of one element is a
  // recurrence through memory (the next iteration may read it): II 2.
  auto c = compileSnippet(
      "void top(const unsigned char* in, int n, unsigned short* out) { unsigned short h[16];\n"
      "  for (int k = 0; k < 16; ++k) h[k] = 0;\n"
      "#pragma clang loop pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) h[in[i] & 15] = (unsigned short)(h[in[i] & 15] + 1);\n"
      "  for (int k = 0; k < 16; ++k) out[k] = h[k]; }\n",
      "top");
  const LoopPipeline& L = onlyLoop(*c);
  EXPECT_EQ(L.dualPortBanks.size(), 1u);
  EXPECT_EQ(L.resMII, 1);
  EXPECT_EQ(L.recMII, 2) << L.reason;
  EXPECT_EQ(L.iiAchieved, 2);
  EXPECT_NE(L.reason.find("memory recurrence on 'h'"), std::string::npos) << L.reason;
}

TEST(ModuloScheduler, IndependentLoopDropsTheMemoryRecurrence) {
  // y[i] += x[i] through a local RAM: without a promise the store and the
  // next iteration's load stay ordered (II 2 on the read and write ports);
  // vectorize(assume_safety) (NAVION_INDEPENDENT) marks the accesses as
  // carrying no dependence across iterations: II 1.
  const std::string body =
      "  for (int i = 0; i < n; ++i) y[i] = y[i] + x[i];\n"
      "  for (int k = 0; k < 16; ++k) out[k] = y[k]; }\n";
  const std::string head =
      "void top(const double* x, int n, double* out) { double y[16];\n"
      "  for (int k = 0; k < 16; ++k) y[k] = out[k];\n"
      "#pragma clang loop pipeline_initiation_interval(1)\n";
  auto ordered = compileSnippet(head + body, "top");
  auto free = compileSnippet(head + "#pragma clang loop vectorize(assume_safety)\n" + body, "top");
  const LoopPipeline &a = onlyLoop(*ordered), &b = onlyLoop(*free);
  EXPECT_GT(a.iiAchieved, 1) << a.reason;
  EXPECT_NE(a.reason.find("memory recurrence on 'y'"), std::string::npos) << a.reason;
  EXPECT_FALSE(b.parallelGroups.empty());
  EXPECT_EQ(b.iiAchieved, 1) << b.reason;
}

TEST(ModuloScheduler, IndependentCoversAccessesOfInlinedHelpers) {
  // A line buffer of a class holding a _BitInt, read and written by an
  // inlined helper: LLVM rebuilds the class copies as loads and stores
  // without the loop's access group. The promise still holds for them (the
  // same entry comes back every 16 iterations, after the pipeline's depth):
  // II 1 instead of the ordered store-to-load recurrence.
  const std::string head =
      "struct base { unsigned _BitInt(15) bits_; };\n"
      "struct h16 : base { h16() = default;\n"
      "  constexpr h16(int x) : base{(unsigned _BitInt(15))x} {} };\n"
      "static inline __attribute__((always_inline)) void step(h16 lb[], int x, h16 in) {\n"
      "  const h16 a = lb[x];\n"
      "  lb[x] = h16(int(a.bits_ * a.bits_ * a.bits_ * a.bits_) + int(in.bits_)); }\n"
      "void top(const unsigned short* in, int n, unsigned short* out) { h16 lb[16];\n"
      "  for (int k = 0; k < 16; ++k) lb[k] = 0;\n"
      "#pragma clang loop pipeline_initiation_interval(1)\n";
  const std::string body =
      "  for (int i = 0; i < n; ++i) step(lb, i & 15, h16(in[i]));\n"
      "  for (int k = 0; k < 16; ++k) { h16 p = lb[k]; out[k] = (unsigned short)p.bits_; } }\n";
  auto ordered = compileSnippet(head + body, "top");
  auto free = compileSnippet(head + "#pragma clang loop vectorize(assume_safety)\n" + body, "top");
  const LoopPipeline &a = onlyLoop(*ordered), &b = onlyLoop(*free);
  EXPECT_GT(a.iiAchieved, 1) << a.reason;
  EXPECT_NE(a.reason.find("memory recurrence on 'lb'"), std::string::npos) << a.reason;
  EXPECT_FALSE(b.parallelGroups.empty());
  EXPECT_EQ(b.iiAchieved, 1) << b.reason;
}

TEST(ModuloScheduler, AJoinTakesItsDominatorsPredicate) {
  // Twelve conditional stores in a row (one RAM each), then a guarded region
  // with a store and the counters: the region's test runs whenever the
  // iteration does, so its predicate is the header's, and the counters'
  // recurrence does not wait for the chain of the diamonds' conditions
  // (without that, II 3: "the next value of 'r' takes 3 cycles").
  std::string code = "void top(const unsigned char* in, unsigned char* out) {\n";
  for (int k = 0; k < 12; ++k) code += "  unsigned char a" + std::to_string(k) + "[64];\n";
  code +=
      "  unsigned char b[64];\n"
      "  int c = 0, r = 0;\n"
      "#pragma clang loop pipeline_initiation_interval(1)\n"
      "  for (int n = 0; n < 4096; ++n) {\n"
      "    const int v = in[n];\n";
  for (int k = 0; k < 12; ++k)
    code += "    if (((v + c) & " + std::to_string(1 << (k % 8)) + ") && r > " + std::to_string(k) +
            ") a" + std::to_string(k) + "[c] = (unsigned char)v;\n";
  code +=
      "    if (n < 4000) {\n"
      "      if (c == 7) b[r & 63] = (unsigned char)v;\n"
      "      ++c;\n"
      "      if (c == 64) { c = 0; ++r; }\n"
      "    }\n"
      "  }\n"
      "  for (int k = 0; k < 64; ++k) out[k] = (unsigned char)(b[k] + a0[k]";
  for (int k = 1; k < 12; ++k) code += " + a" + std::to_string(k) + "[k]";
  code += ");\n}\n";
  auto compiled = compileSnippet(code, "top");
  const LoopPipeline& L = onlyLoop(*compiled);
  EXPECT_FALSE(L.samePredicate.empty());
  EXPECT_EQ(L.iiAchieved, 1) << L.reason;
}

TEST(ModuloScheduler, KeepsALargerRequestedII) {
  auto c = compileSnippet(
      "int top(const int* a, int n) { int s = 0;\n#pragma clang loop "
      "pipeline_initiation_interval(3)\n"
      "  for (int i = 0; i < 40; ++i) s += a[i];\n  return s; }\n",
      "top");
  const LoopPipeline& L = onlyLoop(*c);
  EXPECT_EQ(L.iiRequested, 3);
  EXPECT_EQ(L.iiAchieved, 3);
  EXPECT_EQ(L.tripCount, 40);
  EXPECT_EQ(c->result.schedule.blocks[size_t(L.header)].numStates, 3);
}

TEST(ModuloScheduler, NestedLoopKeepsTheSequentialScheduleAndSaysWhy) {
  auto c = compileSnippet(
      "int top(const int* a, int n) { int s = 0;\n#pragma clang loop "
      "pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) for (int j = 0; j < i; ++j) s += a[j];\n  return s; }\n",
      "top");
  const LoopPipeline& L = onlyLoop(*c);
  EXPECT_EQ(L.iiAchieved, 0);
  EXPECT_NE(L.reason.find("nested loop"), std::string::npos) << L.reason;
  EXPECT_NE(loopNote(L).find("snippet.cpp:3: note: loop not pipelined"), std::string::npos)
      << loopNote(L);
  for (const BlockSchedule& b : c->result.schedule.blocks) EXPECT_EQ(b.initiationInterval, 0);
}

TEST(ModuloScheduler, LoopLabelNamesTheLoop) {
  auto c = compileSnippet(
      "int top(const int* a, int n) { int s = 0;\nsum_all:\n#pragma clang loop "
      "pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) s += a[i];\n  return s; }\n",
      "top");
  EXPECT_EQ(onlyLoop(*c).name, "sum_all");
}

TEST(ModuloScheduler, BreakAndReturnInsideAPipelinedLoop) {
  auto c = compileSnippet(
      "int top(const int* a, int* out, int n, int key) { int s = 0;\n"
      "#pragma clang loop pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) {\n"
      "    out[i] = s;\n"
      "    if (a[i] == key) return -i;\n"
      "    s += a[i];\n"
      "    if (s > 1000) break;\n"
      "  }\n"
      "  return s; }\n",
      "top");
  const LoopPipeline& L = onlyLoop(*c);
  ASSERT_EQ(L.iiAchieved, 1) << L.reason;
  EXPECT_GE(L.exits.size(), 2u);
  // No store of an iteration happens before the previous iteration's exit decision.
  for (int b : L.blocks) {
    const CdfgBlock& block = c->result.cdfg.blocks[size_t(b)];
    for (size_t i = 0; i < block.ops.size(); ++i)
      if (block.ops[i].kind == OpKind::Store)
        EXPECT_GE(c->result.schedule.blocks[size_t(b)].ops[i].state, L.exitAt - L.iiAchieved);
  }
}

// The cost field of a word is written by a chain of adds that reads the whole
// word (the tag of the previous iteration's word included) and is then cut
// to 24 bits: the tag does not reach the cost, so the recurrence is the merge
// and the compare + select of the minimum.
TEST(ModuloScheduler, DeadTagBitsDoNotLengthenTheRecurrence) {
  auto c = compileSnippet(
      "#include <cstdint>\n"
      "int32_t top(const uint32_t* a, int n, uint32_t word, uint32_t* out) {\n"
      "  uint32_t best = 0xffffffu; int idx = -1;\n"
      "#pragma clang loop pipeline_initiation_interval(1)\n"
      "  for (int i = 0; i < n; ++i) {\n"
      "    const uint32_t x = a[i];\n"
      "    uint32_t s = (word & 0xff000000u) | (x & 0xffffffu);\n"
      "    s += x >> 1; s += x >> 2; s += x >> 3; s += x >> 4; s += x >> 5;\n"
      "    s += x >> 6; s += x >> 7; s += x >> 8; s += x >> 9;\n"
      "    word = x == 7u ? x << 8 : (word & 0xff000000u) | (s & 0xffffffu);\n"
      "    const uint32_t cost = word & 0xffffffu;\n"
      "    if (cost < best) { best = cost; idx = i; }\n"
      "  }\n"
      "  *out = best; return idx; }\n",
      "top");
  const LoopPipeline& L = onlyLoop(*c);
  EXPECT_EQ(L.recMII, 1) << L.reason;
  EXPECT_EQ(L.iiAchieved, 1) << L.reason;
}

}  // namespace
}  // namespace rtlgen
