// fp64_add co-simulated against the host's addsd / subsd: every pair of edge
// values, then random corner-case and close-exponent operands; bit-exact,
// for every LATENCY (1 .. 4) side by side on the same operands.
#include <chrono>
#include <string>
#include <vector>

#include "Vfp64_pipe_top.h"
#include "fp64_test_support.h"

namespace {
using namespace fp64test;
constexpr size_t kRandomPairs = 1200000;

TEST(Fp64Add, BitExactAgainstHost) {
  expect_default_mxcsr();
  std::vector<size_t> latencies;
  for (int l = 1; l <= 4; ++l) {
    const UnitTiming timing = unit_timing("fp64_add", {{"LATENCY", l}});
    ASSERT_EQ(timing.ii, 1u);
    latencies.push_back(timing.latency);
  }
  std::vector<uint64_t> a, b;
  std::vector<uint8_t> sub;
  const auto edges = edge_values();
  for (uint64_t x : edges)
    for (uint64_t y : edges)
      for (uint8_t s : {0, 1}) {
        a.push_back(x);
        b.push_back(y);
        sub.push_back(s);
      }
  Gen g(0xADD);
  for (size_t i = 0; i < kRandomPairs; ++i) {
    const uint64_t x = g.operand();
    a.push_back(x);
    b.push_back(g.coin() ? g.related(x) : g.operand());
    sub.push_back(static_cast<uint8_t>(g.coin()));
  }

  Clocked<Vfp64_pipe_top> sim;
  auto& m = sim.io();
  const QData* outputs[] = {&m.add_r1, &m.add_r2, &m.add_r3, &m.add_r};
  std::vector<Mismatches> add, subtract;
  for (int l = 1; l <= 4; ++l) {
    add.emplace_back("add LATENCY=" + std::to_string(l));
    subtract.emplace_back("sub LATENCY=" + std::to_string(l));
  }
  std::vector<uint64_t> host(a.size());
  Coverage cov("add/sub");
  for (size_t k = 0; k < a.size(); ++k) {
    host[k] = sub[k] ? host_sub(a[k], b[k]) : host_add(a[k], b[k]);
    cov.result64(host[k]);
    cov.tie(add_tie(a[k], sub[k] ? b[k] ^ kSign : b[k]));
  }
  const auto t0 = std::chrono::steady_clock::now();
  run_pipelined_multi(
      sim, a.size(), latencies,
      [&](size_t t) {
        m.add_a = a[t];
        m.add_b = b[t];
        m.add_sub = sub[t];
      },
      [&](size_t i, size_t k) {
        (sub[k] ? subtract : add)[i].check(*outputs[i], host[k], {{"a", a[k]}, {"b", b[k]}});
      });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("fp64_add: %llu cycles in %.2f s (%.2f M cycles/s)\n",
              static_cast<unsigned long long>(sim.cycles()), s, sim.cycles() / s * 1e-6);
  for (size_t i = 0; i < add.size(); ++i) {
    add[i].summary();
    subtract[i].summary();
    EXPECT_GE(add[i].checked() + subtract[i].checked(), 1000000u);
  }
  cov.expect({kZero, kSubnormal, kNormal, kInf, kNaN}, 1000, 1000);
}

}  // namespace
