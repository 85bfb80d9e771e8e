// Generator speed in stereo frames per second: rendering alone, and rendering plus PNG
// encoding at zlib level 0 or 1 (what `navion synth` does per frame; level 1 is its
// default). Rates are per second of processor time. Real time is 20 stereo frames/s.
#include <map>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include "navion/dataset/writer.h"
#include "navion/synth/generator.h"

namespace {

navion::synth::Generator& generator(const std::string& preset) {
  static std::map<std::string, std::unique_ptr<navion::synth::Generator>> cache;
  auto& g = cache[preset];
  if (!g) {
    navion::synth::GeneratorOptions o;
    o.preset = preset;
    o.seed = 7;
    g = std::make_unique<navion::synth::Generator>(o);
  }
  return *g;
}

const char* kPresets[] = {"easy", "medium", "difficult"};

void BM_RenderStereo(benchmark::State& state) {
  navion::synth::Generator& g = generator(kPresets[state.range(0)]);
  std::uint64_t k = 0;
  for (auto _ : state) {
    // Frames from the flight phase (t >= 4 s), where the motion blur is largest.
    auto imgs = g.render_stereo(4.0 + 0.05 * static_cast<double>(k % 400), k);
    benchmark::DoNotOptimize(imgs.first.data);
    ++k;
  }
  state.SetLabel(kPresets[state.range(0)]);
  state.counters["stereo_fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderStereoAndEncodePng(benchmark::State& state) {
  navion::synth::Generator& g = generator(kPresets[state.range(0)]);
  std::uint64_t k = 0;
  std::vector<unsigned char> buf;
  for (auto _ : state) {
    auto imgs = g.render_stereo(4.0 + 0.05 * static_cast<double>(k % 400), k);
    const int level = static_cast<int>(state.range(1));
    cv::imencode(".png", imgs.first, buf, navion::dataset::png_params(level));
    cv::imencode(".png", imgs.second, buf, navion::dataset::png_params(level));
    benchmark::DoNotOptimize(buf.data());
    ++k;
  }
  state.SetLabel(std::string(kPresets[state.range(0)]) + ", png level " +
                 std::to_string(state.range(1)));
  state.counters["stereo_fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_RenderStereo)
    ->DenseRange(0, 2)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
BENCHMARK(BM_RenderStereoAndEncodePng)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

BENCHMARK_MAIN();
