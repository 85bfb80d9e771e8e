// The full golden pipeline on one core at the maximum configuration, over a
// synthetic sequence generated once (navion_synth, 10 s of each preset):
// tracking frames/s and ms per keyframe split into the front end and the back
// end's linearization, solve and marginalization.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <unistd.h>

#include "navion/dataset/reader.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/run_vio.h"
#include "navion/synth/generator.h"

namespace {

using namespace navion;

const char* kPresets[] = {"easy", "medium", "difficult"};

const dataset::Sequence& sequence(const std::string& preset) {
  static std::map<std::string, dataset::Sequence> cache;
  auto it = cache.find(preset);
  if (it != cache.end()) return it->second;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("navion_vio_bench_" + preset + "_" + std::to_string(::getpid()));
  synth::GeneratorOptions o;
  o.preset = preset;
  o.duration_s = 10.0;
  o.seed = 1;
  synth::Generator(o).write(dir);
  return cache.emplace(preset, dataset::read_sequence(dir)).first->second;
}

void BM_GoldenVio(benchmark::State& state) {
  const std::string preset = kPresets[state.range(0)];
  const dataset::Sequence& seq = sequence(preset);
  const bool stereo = state.range(1) != 0;
  golden::vio::VioConfig cfg;
  cfg.vfe.keyframe.stereo = stereo;
  golden::vio::VioResult r;
  for (auto _ : state) r = run::run_vio(seq, cfg);
  const auto& t = r.times;
  const double kf = static_cast<double>(std::max<std::size_t>(r.be_keyframes, 1));
  state.SetLabel(preset + (stereo ? " stereo" : " mono"));
  state.counters["frames"] = static_cast<double>(r.frames);
  state.counters["keyframes"] = static_cast<double>(r.be_keyframes);
  state.counters["fps_tracking"] = r.fps_tracking;
  state.counters["fps_no_png"] =
      1000.0 * static_cast<double>(r.frames) / (t.total_ms - t.image_load_ms);
  state.counters["ms_per_kf"] = r.ms_per_keyframe;
  state.counters["vfe_kf_ms"] = t.vfe_keyframe_ms / kf;
  state.counters["vfe_frame_ms"] =
      t.vfe_ms / static_cast<double>(std::max<std::size_t>(r.frames, 1));
  state.counters["be_linearize_ms"] = t.be_linearize_ms / kf;
  state.counters["be_solve_ms"] = t.be_solve_ms / kf;
  state.counters["be_marginalize_ms"] = t.be_marginalize_ms / kf;
  state.counters["png_ms"] =
      t.image_load_ms / static_cast<double>(std::max<std::size_t>(r.frames, 1));
}
BENCHMARK(BM_GoldenVio)
    ->ArgsProduct({{0, 1, 2}, {1}})
    ->Args({0, 0})
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
