// Back-end figures on simulated measurements at the chip's maximum
// configuration (horizon 20, 200 features, track age 10): ms per keyframe
// split into linearization, solve and marginalization, and the block-sparse
// Cholesky against the dense one for horizons 5..20 (paper Fig. 13).
#include <benchmark/benchmark.h>

#include "../tests/sim_world.h"
#include "navion/golden/be/cholesky.h"
#include "navion/golden/be/smoother.h"

namespace {

using namespace navion::golden::be;

// A smoother with a full window, ready for more keyframes.
struct Warm {
  test::SimWorld world;
  Smoother smoother;
  int next = 0;
  explicit Warm(int horizon) : world(options()), smoother(params(horizon), world.camera(), true) {
    smoother.initialize(world.truth(0).t_ns, world.truth(0),
                        Smoother::prior_information(params(horizon), world.truth(0).R_w_b),
                        world.features(0));
    next = 1;
    while (next <= horizon) step();
  }
  static test::SimOptions options() {
    test::SimOptions o;
    o.max_features = 200;
    o.track_length = 10;
    o.landmarks = 3000;
    o.gyro_noise = 2e-3;
    o.accel_noise = 2e-2;
    return o;
  }
  static BeParams params(int horizon) {
    BeParams p;
    p.horizon = horizon;
    return p;
  }
  const KeyframeReport& step() {
    const KeyframeState& x = smoother.latest();
    const auto& r = smoother.add_keyframe(
        world.truth(next).t_ns, world.preintegrate(next, {}, x.bg, x.ba), world.features(next));
    ++next;
    return r;
  }
};

void BM_BackEndKeyframe(benchmark::State& state) {
  Warm w(static_cast<int>(state.range(0)));
  double lin = 0, solve = 0, marg = 0, retract = 0, factors = 0;
  for (auto _ : state) {
    const KeyframeReport& r = w.step();
    lin += r.linearize_ms;
    solve += r.solve_ms;
    marg += r.marginalize_ms;
    retract += r.retract_ms;
    factors += r.vision_factors;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["linearize_ms"] = lin / n;
  state.counters["solve_ms"] = solve / n;
  state.counters["marginalize_ms"] = marg / n;
  state.counters["retract_ms"] = retract / n;
  state.counters["vision_factors"] = factors / n;
}
BENCHMARK(BM_BackEndKeyframe)->Arg(20)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(40);

void BM_Cholesky(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  const bool sparse = state.range(1) != 0;
  Warm w(horizon);
  BlockSystem H;
  Smoother& s = w.smoother;
  s.linearize(H);
  BlockCholesky block;
  DenseCholesky dense;
  const Eigen::MatrixXd Hd = H.dense();
  CholeskyReport r;
  for (auto _ : state) {
    if (sparse) {
      r = block.factor(H);
      benchmark::DoNotOptimize(block.solve(H.e()));
    } else {
      r = dense.factor(Hd);
      benchmark::DoNotOptimize(dense.solve(H.e()));
    }
  }
  state.SetLabel(sparse ? "block-sparse" : "dense");
  state.counters["nonzero_blocks_H"] = H.nonzero_blocks();
  const int blocks = horizon * (horizon + 1) / 2;  // exact: horizon * (horizon + 1) is even
  state.counters["blocks"] = blocks;
  state.counters["block_products"] = static_cast<double>(r.block_products);
}
BENCHMARK(BM_Cholesky)->ArgsProduct({{5, 10, 15, 20}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
