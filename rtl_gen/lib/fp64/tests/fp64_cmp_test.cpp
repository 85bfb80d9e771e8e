// fp64_cmp co-simulated against the host's C comparisons: the relation
// outputs {un, lt, gt, eq} on every pair, and the fcmp result for a
// predicate drawn per pair (all 16); every pair of edge values with every
// predicate first.
#include <chrono>
#include <vector>

#include "Vfp64_pipe_top.h"
#include "fp64_test_support.h"

namespace {
using namespace fp64test;
constexpr size_t kRandomPairs = 1200000;

TEST(Fp64Cmp, AllPredicatesAgainstHost) {
  const UnitTiming timing = unit_timing("fp64_cmp");
  ASSERT_EQ(timing.ii, 1u);
  std::vector<uint64_t> a, b;
  std::vector<uint8_t> pred;
  const auto edges = edge_values();
  for (uint64_t x : edges)
    for (uint64_t y : edges)
      for (uint8_t p = 0; p < 16; ++p) {
        a.push_back(x);
        b.push_back(y);
        pred.push_back(p);
      }
  Gen g(0xC3F);
  for (size_t i = 0; i < kRandomPairs; ++i) {
    const uint64_t x = g.operand();
    a.push_back(x);
    b.push_back(g.coin() ? g.related(x) : g.operand());
    pred.push_back(static_cast<uint8_t>(g.below(16)));
  }

  Clocked<Vfp64_pipe_top> sim;
  auto& m = sim.io();
  Mismatches relation("relation {un,lt,gt,eq}"), fcmp("fcmp");
  uint64_t seen[4] = {}, signed_zeros = 0;  // eq, gt, lt, un; +0 == -0
  const auto t0 = std::chrono::steady_clock::now();
  run_pipelined(
      sim, a.size(), timing.latency,
      [&](size_t t) {
        m.cmp_a = a[t];
        m.cmp_b = b[t];
        m.cmp_pred = pred[t];
      },
      [&](size_t k) {
        const unsigned rel = host_relation(a[k], b[k]);
        relation.check(m.cmp_rel, rel, {{"a", a[k]}, {"b", b[k]}});
        for (int r = 0; r < 4; ++r) seen[r] += (rel >> r) & 1;
        signed_zeros += (rel & 1) && a[k] != b[k] && (a[k] << 1) == 0;
        fcmp.check(m.cmp_r, host_fcmp(pred[k], a[k], b[k]) ? 1 : 0,
                   {{"pred", pred[k]}, {"a", a[k]}, {"b", b[k]}});
      });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("fp64_cmp: %llu cycles in %.2f s (%.2f M cycles/s)\n",
              static_cast<unsigned long long>(sim.cycles()), s, sim.cycles() / s * 1e-6);
  relation.summary();
  fcmp.summary();
  std::printf("fp64_cmp coverage: eq %llu gt %llu lt %llu unordered %llu, +0 == -0 %llu\n",
              static_cast<unsigned long long>(seen[0]), static_cast<unsigned long long>(seen[1]),
              static_cast<unsigned long long>(seen[2]), static_cast<unsigned long long>(seen[3]),
              static_cast<unsigned long long>(signed_zeros));
  for (uint64_t n : seen) EXPECT_GE(n, 1000u) << "a relation is rarely exercised";
  EXPECT_GE(signed_zeros, 100u);
  EXPECT_GE(fcmp.checked(), 1000000u);
}

}  // namespace
