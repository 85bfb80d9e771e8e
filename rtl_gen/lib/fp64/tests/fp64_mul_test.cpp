// fp64_mul co-simulated against the host's mulsd: every pair of edge values,
// then random corner-case operands, short significands (exact and halfway
// products) and exponents aimed at the subnormal and overflow boundaries;
// every LATENCY (1 .. 5) side by side on the same operands.
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "Vfp64_pipe_top.h"
#include "fp64_test_support.h"

namespace {
using namespace fp64test;
constexpr size_t kRandomPairs = 1200000;

TEST(Fp64Mul, BitExactAgainstHost) {
  expect_default_mxcsr();
  std::vector<size_t> latencies;
  for (int l = 1; l <= 5; ++l) {
    const UnitTiming timing = unit_timing("fp64_mul", {{"LATENCY", l}});
    ASSERT_EQ(timing.ii, 1u);
    latencies.push_back(timing.latency);
  }
  std::vector<uint64_t> a, b;
  std::vector<size_t> constructed_ties;
  const auto edges = edge_values();
  for (uint64_t x : edges)
    for (uint64_t y : edges) {
      a.push_back(x);
      b.push_back(y);
    }
  Gen g(0x3A1);
  for (size_t i = 0; i < kRandomPairs; ++i) {
    const uint64_t x = g.operand();
    if (g.below(16) == 0) {  // a product exactly halfway between two subnormals
      const unsigned n = 1 + static_cast<unsigned>(g.below(52));
      const int s = 60 + static_cast<int>(g.below(1015));
      const double odd = static_cast<double>((g.bits() >> (64 - n)) | 1);
      const uint64_t p = u(std::ldexp(odd, s - 1075)) | (g.bits() & kSign);
      const uint64_t q = u(std::ldexp(1.0, -s)) | (g.bits() & kSign);
      a.push_back(g.coin() ? p : q);
      b.push_back(a.back() == p ? q : p);
      constructed_ties.push_back(a.size() - 1);
      continue;
    }
    a.push_back(x);
    switch (g.below(4)) {
      case 0:
        b.push_back(g.targeted(x, +1));
        break;
      case 1:
        b.push_back(make(g.bits() & 1, 1 + g.below(2046),
                         g.short_frac(static_cast<unsigned>(g.below(30)))));
        break;
      case 2:
        b.push_back(g.related(x));
        break;
      default:
        b.push_back(g.operand());
        break;
    }
  }

  Clocked<Vfp64_pipe_top> sim;
  auto& m = sim.io();
  const QData* outputs[] = {&m.mul_r1, &m.mul_r2, &m.mul_r3, &m.mul_r4, &m.mul_r};
  std::vector<Mismatches> mul;
  for (int l = 1; l <= 5; ++l) mul.emplace_back("mul LATENCY=" + std::to_string(l));
  std::vector<uint64_t> host(a.size());
  Coverage cov("mul");
  for (size_t k = 0; k < a.size(); ++k) {
    host[k] = host_mul(a[k], b[k]);
    cov.result64(host[k]);
    cov.tie(mul_tie(a[k], b[k]));
  }
  const auto t0 = std::chrono::steady_clock::now();
  run_pipelined_multi(
      sim, a.size(), latencies,
      [&](size_t t) {
        m.mul_a = a[t];
        m.mul_b = b[t];
      },
      [&](size_t i, size_t k) {
        mul[i].check(*outputs[i], host[k], {{"a", a[k]}, {"b", b[k]}});
      });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("fp64_mul: %llu cycles in %.2f s (%.2f M cycles/s)\n",
              static_cast<unsigned long long>(sim.cycles()), s, sim.cycles() / s * 1e-6);
  for (const auto& mm : mul) {
    mm.summary();
    EXPECT_GE(mm.checked(), 1000000u);
  }
  // Normal-range ties are found by the exact fma error; subnormal ones are
  // the constructed products (odd * 2^-1075), counted separately.
  std::printf("mul: %zu constructed subnormal halfway products\n", constructed_ties.size());
  EXPECT_GE(constructed_ties.size(), 1000u);
  cov.expect({kZero, kSubnormal, kNormal, kInf, kNaN}, 1000, 1000);
}

}  // namespace
