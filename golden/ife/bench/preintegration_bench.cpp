// Preintegration cost per IMU sample: the 9x9 covariance alone and with the
// 15x15 bias-random-walk covariance, and one keyframe interval (0.2 s at
// 200 Hz) through integrate_interval.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "navion/golden/ife/preintegration.h"

namespace {

using namespace navion::golden::ife;
using navion::ImuSample;

std::vector<ImuSample> samples(int n) {
  std::vector<ImuSample> s(n);
  for (int k = 0; k < n; ++k) {
    const double t = k / 200.0;
    s[k].t_ns = static_cast<std::int64_t>(k) * 5000000;
    s[k].gyro = Vec3(0.5 * std::sin(2.1 * t), 0.3 * std::cos(1.3 * t), 0.8 * std::sin(0.7 * t + 1));
    s[k].accel =
        Vec3(0.4 * std::cos(1.1 * t), -0.2 * std::sin(0.9 * t), 9.81 + 0.3 * std::sin(2.3 * t));
  }
  return s;
}

void per_sample(benchmark::State& state, bool random_walk) {
  ImuParams p;
  p.bias_random_walk = random_walk;
  const auto s = samples(4000);
  Preintegration pim(p);
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == s.size()) {
      k = 0;
      pim.reset(Vec3::Zero(), Vec3::Zero());
    }
    pim.integrate(s[k].gyro, s[k].accel, 0.005);
    ++k;
    benchmark::DoNotOptimize(pim.delta_p());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ns_per_sample"] =
      benchmark::Counter(static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_IntegrateSample9(benchmark::State& state) { per_sample(state, false); }
void BM_IntegrateSample15(benchmark::State& state) { per_sample(state, true); }

void BM_KeyframeInterval(benchmark::State& state) {
  const auto s = samples(60);
  ImuParams p;
  Preintegration pim(p);
  for (auto _ : state) {
    pim.reset(Vec3::Zero(), Vec3::Zero());
    const IntegrationReport r = integrate_interval(pim, s, 5 * 5000000, 45 * 5000000);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(pim.covariance15());
  }
  state.SetItemsProcessed(state.iterations() * 40);
}

BENCHMARK(BM_IntegrateSample9);
BENCHMARK(BM_IntegrateSample15);
BENCHMARK(BM_KeyframeInterval);

}  // namespace

BENCHMARK_MAIN();
