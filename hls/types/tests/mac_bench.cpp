// Native multiply-accumulate throughput of the fixed-point types against
// plain int64_t: the C-simulation cost of bit accuracy. Built twice: with
// the compiler's storage (_BitInt under clang) and, as
// types_mac_emulated_bench, with the emulated storage g++ uses.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "navion/types/fixed.h"

namespace {

constexpr int kN = 4096;

std::vector<std::int32_t> random_words(unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::int32_t> v(kN);
  for (auto& x : v) x = static_cast<std::int32_t>(rng());
  return v;
}

void BM_MacInt64(benchmark::State& state) {
  const auto a = random_words(1), b = random_words(2);
  for (auto _ : state) {
    std::int64_t acc = 0;
    for (int i = 0; i < kN; ++i) acc += static_cast<std::int64_t>(a[i]) * b[i];
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * kN);
}
BENCHMARK(BM_MacInt64);

// fixed<32,16> x fixed<32,16> = fixed<64,32>, accumulated into fixed<64,32>
// (TRN, WRAP): the same arithmetic as the int64_t loop, bit for bit.
void BM_MacFixed(benchmark::State& state) {
  using q = navion::fixed<32, 16>;
  using acc_t = navion::fixed<64, 32>;
  const auto wa = random_words(1), wb = random_words(2);
  std::vector<q> a(kN), b(kN);
  for (int i = 0; i < kN; ++i) {
    a[i] = q::from_raw(navion::detail::cast<32, true>(wa[i]));
    b[i] = q::from_raw(navion::detail::cast<32, true>(wb[i]));
  }
  for (auto _ : state) {
    acc_t acc = 0;
    for (int i = 0; i < kN; ++i) acc += a[i] * b[i];
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * kN);
}
BENCHMARK(BM_MacFixed);

// A narrower, rounding and saturating accumulator: the kind of MAC a
// kernel writes (fixed<16,8> operands, fixed<40,20,RND,SAT> accumulator).
void BM_MacFixedRoundSat(benchmark::State& state) {
  using q = navion::fixed<16, 8>;
  using acc_t = navion::fixed<40, 20, true, navion::RND, navion::SAT>;
  const auto wa = random_words(3), wb = random_words(4);
  std::vector<q> a(kN), b(kN);
  for (int i = 0; i < kN; ++i) {
    a[i] = q::from_raw(navion::detail::cast<16, true>(wa[i]));
    b[i] = q::from_raw(navion::detail::cast<16, true>(wb[i]));
  }
  for (auto _ : state) {
    acc_t acc = 0;
    for (int i = 0; i < kN; ++i) acc += a[i] * b[i];
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * kN);
}
BENCHMARK(BM_MacFixedRoundSat);

}  // namespace

BENCHMARK_MAIN();
