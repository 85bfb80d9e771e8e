// navion run: the VIO over an EuRoC-format sequence (or the default synthetic
// one, generated once and cached), with trajectories, map, metrics and plots.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "command.h"
#include "navion/dataset/reader.h"
#include "navion/eval/metrics.h"
#include "navion/eval/plot.h"
#include "navion/golden/vio/config.h"
#include "navion/common/atomic_file.h"
#include "navion/run/interrupt.h"
#include "navion/run/keyframe_log.h"
#include "navion/run/outputs.h"
#include "navion/run/run_folder.h"
#include "navion/run/run_vio.h"
#include "navion/chip/chip_frontend.h"
#include "navion/chip/chip_pipeline.h"
#include "navion/cyclemodel/cycle_model.h"
#include "navion/cyclemodel/workload_stages.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/stages/registry.h"
#include "navion/synth/generator.h"

namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string dataset;
  std::string config;
  std::string out = "out/run";
  std::string cache = "out/cache";
  std::string preset = "easy";
  double duration_s = 30.0;
  std::uint64_t seed = 1;
  bool mono = false;
  bool force = false;  // --force: write into a non-empty folder that is not a run folder
  std::string vfe;     // --vfe: every VFE stage at once
  std::vector<std::string> stages;    // --stage STAGE=IMPL, after --vfe
  std::string chip;                   // --chip csim|rtl: the chip's front end, IFE and BE
  std::string trace;                  // --trace FILE.fst: the RTL's waveform
  std::string trace_frames = "0:0";   // --trace-frames A:B
  navion::run::MapFilter map_filter;  // --map-max-reprojection, --map-max-depth-ratio
  double oracle_pixel_sigma = 0.0;    // --oracle-pixel-sigma: noise of ft=oracle
  bool oracle_imu_midpoint = false;   // --oracle-imu-midpoint
};

bool any_oracle(const navion::golden::vio::StageSelection& sel) {
  bool any = false;
  navion::golden::vio::StageSelection::fields(
      sel, [&](const char*, const std::string& v) { any = any || v == "oracle"; });
  return any;
}

std::string first_oracle(const navion::golden::vio::StageSelection& sel) {
  std::string first;
  navion::golden::vio::StageSelection::fields(sel, [&](const char* st, const std::string& v) {
    if (first.empty() && v == "oracle") first = st;
  });
  return first;
}

// --trace-frames A:B (frame indices from 0, A <= B) as the chip's options.
navion::chip::ChipRunOptions chip_options(const RunArgs& a) {
  navion::chip::ChipRunOptions o;
  if (a.chip == "rtl" || a.chip == "lockstep") {
    o.binding =
        a.chip == "rtl" ? navion::chip::chip_rtl_binding() : navion::chip::chip_lockstep_binding();
    if (!o.binding)
      throw navion::stages::StageError(
          "--chip " + a.chip +
          ": this navion was built without the chip's RTL; configure with "
          "-DNAVION_CHIP_RTL=ON (the Verilated chip takes tens of minutes to compile)");
  }
  if (a.trace.empty()) return o;
  if (a.chip != "rtl" && a.chip != "lockstep")
    throw navion::stages::StageError(
        "--trace writes the RTL's waveform: it needs --chip rtl or --chip lockstep");
  const std::size_t colon = a.trace_frames.find(':');
  auto number = [&](const std::string& t) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 9)
      throw navion::stages::StageError("--trace-frames: '" + a.trace_frames +
                                       "' is not A:B with frame indices A <= B");
    return std::stoull(t);
  };
  if (colon == std::string::npos) {
    o.trace_first = o.trace_last = number(a.trace_frames);
  } else {
    o.trace_first = number(a.trace_frames.substr(0, colon));
    o.trace_last = number(a.trace_frames.substr(colon + 1));
  }
  if (o.trace_first > o.trace_last)
    throw navion::stages::StageError("--trace-frames: '" + a.trace_frames +
                                     "' is not A:B with frame indices A <= B");
  o.trace_path = a.trace;
  return o;
}

// The default synthetic sequence, written once under the cache folder; a
// marker file says the writing finished, so an interrupted run is redone.
fs::path cached_synthetic(const RunArgs& a) {
  char name[128];
  std::snprintf(name, sizeof name, "synth%d-%s-%gs-seed%llu", navion::synth::kGeneratorVersion,
                a.preset.c_str(), a.duration_s, static_cast<unsigned long long>(a.seed));
  fs::path dir = fs::path(a.cache) / name;
  if (fs::exists(dir / ".complete")) return dir;
  fs::remove_all(dir);
  navion::synth::GeneratorOptions go;
  go.preset = a.preset;
  go.duration_s = a.duration_s;
  go.seed = a.seed;
  std::cerr << "navion run: generating " << dir.string() << " (once)\n";
  go.stop = [] { return navion::run::interrupt_signal() != 0; };
  navion::synth::Generator gen(go);
  const navion::synth::GeneratorStats s = gen.write(dir);
  if (s.stopped)
    throw navion::run::Interrupted(navion::run::interrupt_signal(), "while generating " +
                                                                        dir.string() +
                                                                        " (it is generated again "
                                                                        "next time)");
  navion::write_file_atomic(dir / ".complete", std::to_string(s.frames) + " frames\n");
  return dir;
}

std::string selection_string(const navion::golden::vio::StageSelection& sel) {
  std::string out;
  navion::golden::vio::StageSelection::fields(sel, [&](const char* stage, const std::string& impl) {
    out += (out.empty() ? "" : " ") + std::string(stage) + "=" + impl;
  });
  return out;
}

// metrics.json "stages": the selection of every stage and, per VFE stage,
// its calls and (rtl) clock cycles: in total, per frame of the run, and the
// largest of one frame; "rtl_cycles" sums the rtl VFE stages per frame; "ife"
// and "be" give the IMU front end's and the back end's implementation, calls
// and (rtl) cycles.
nlohmann::json stages_json(const navion::golden::vio::StageSelection& sel,
                           const navion::golden::vio::VioResult& r) {
  nlohmann::json j;
  navion::golden::vio::StageSelection::fields(
      sel, [&](const char* stage, const std::string& impl) { j["selection"][stage] = impl; });
  const double frames = r.frames > 0 ? static_cast<double>(r.frames) : 1.0;
  std::uint64_t total = 0, worst = 0;
  for (const auto& s : r.stages) {
    nlohmann::json e = {{"implementation", s.implementation}, {"calls", s.calls}};
    if (s.implementation == "rtl") {
      e["cycles"] = s.cycles;
      e["cycles_per_frame"] = static_cast<double>(s.cycles) / frames;
      e["max_cycles_per_frame"] = s.max_cycles;
      total += s.cycles;
      worst += s.max_cycles;
    }
    j["vfe"][s.stage] = e;
  }
  // The IFE (calls: top calls, or keyframe intervals for golden) and the BE
  // (keyframes); an rtl stage adds its cycles per call.
  for (const auto* s : {&r.ife_stage, &r.be_stage}) {
    nlohmann::json e = {{"implementation", s->implementation}, {"calls", s->calls}};
    if (s->implementation == "rtl") {
      e["cycles"] = s->cycles;
      e["cycles_per_call"] =
          s->calls > 0 ? static_cast<double>(s->cycles) / static_cast<double>(s->calls) : 0.0;
      e["max_cycles_per_call"] = s->max_cycles;
      for (const auto& [part, n] : s->part_cycles) e["cycles_by_part"][part] = n;
    }
    j[s->stage.empty() ? "ife" : s->stage] = e;
  }
  if (total > 0)
    j["rtl_cycles"] = {{"total", total},
                       {"per_frame", static_cast<double>(total) / frames},
                       {"max_per_frame_bound", worst},
                       {"frames", r.frames},
                       {"keyframes", r.vfe_frame_keyframes}};
  return j;
}

// "be (rtl): 8 calls, 0.523 M cycles per call (largest 0.702 M): linearize
// 61.2 %, step 20.1 %, ..." for an RTL IFE or BE stage (a BE call is a keyframe).
void print_rtl_cycles(const navion::golden::ife::StageStats& s) {
  // The chip's IFE and BE run inside its frame calls: no cycles of their own.
  if (s.implementation != "rtl" || s.calls == 0 || s.cycles == 0) return;
  const double calls = static_cast<double>(s.calls);
  std::printf("%s (rtl): %llu calls, %.3f M cycles per call (largest %.3f M)", s.stage.c_str(),
              static_cast<unsigned long long>(s.calls), static_cast<double>(s.cycles) / calls / 1e6,
              static_cast<double>(s.max_cycles) / 1e6);
  const char* sep = ": ";
  for (const auto& [part, n] : s.part_cycles) {
    const double share =
        s.cycles ? 100.0 * static_cast<double>(n) / static_cast<double>(s.cycles) : 0.0;
    std::printf("%s%s %.1f %%", sep, part.c_str(), share);
    sep = ", ";
  }
  std::printf("\n");
}

void progress_bar(const navion::run::Progress& p) {
  constexpr int kWidth = 40;
  const double f = p.frames_total ? static_cast<double>(p.frames_done) / p.frames_total : 0.0;
  const int n = static_cast<int>(f * kWidth);
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu frames  %zu keyframes  %.1f frames/s", n,
               "########################################", kWidth - n, "", p.frames_done,
               p.frames_total, p.keyframes, p.fps);
}

// The configuration with --mono, --vfe and --stage applied: checked before
// the output folder is touched.
navion::golden::vio::VioConfig prepare_config(const RunArgs& a) {
  using namespace navion;
  golden::vio::VioConfig cfg =
      a.config.empty() ? golden::vio::VioConfig{} : golden::vio::load_vio_config(a.config);
  if (a.mono) cfg.vfe.keyframe.stereo = false;
  // Stage selection: the config's stages section, then --vfe, then each --stage.
  try {
    if (!a.vfe.empty()) cfg.stages.set_vfe(a.vfe);
    for (const std::string& s : a.stages) cfg.stages.set_from_assignment(s);
  } catch (const std::invalid_argument& e) {
    throw navion::stages::StageError(std::string("--stage/--vfe: ") + e.what());
  }
  if (!a.chip.empty()) {
    if (!a.vfe.empty() || !a.stages.empty())
      throw navion::stages::StageError(
          "--chip runs the chip (front end, IFE and BE); --vfe and --stage choose the stages of "
          "the stage pipeline and cannot be given with it");
    // The chip's blocks are the stages' kernels in C simulation.
    cfg.stages.set_vfe("csim");
    cfg.stages.ife = "csim";
    cfg.stages.be = "csim";
  }
  // The oracles need the generator's ground truth: only the sequence the run
  // generates has it.
  if (a.oracle_imu_midpoint && cfg.stages.imu != "oracle")
    throw navion::stages::StageError("--oracle-imu-midpoint needs --stage imu=oracle");
  if (any_oracle(cfg.stages) && !a.dataset.empty())
    throw navion::stages::StageError(
        navion::oracle::no_truth_error(first_oracle(cfg.stages), a.dataset));
  navion::golden::vio::StageSelection::fields(
      cfg.stages, [](const char* stage, const std::string& impl) {
        if (impl == "oracle" && !navion::stages::available(stage, impl))
          throw navion::stages::StageError(std::string("stage ") + stage +
                                           "=oracle: this stage has no oracle (oracles: ft, sm, "
                                           "imu, init)");
      });
  return cfg;
}

int run_into(const RunArgs& a, const navion::golden::vio::VioConfig& cfg,
             navion::run::RunFolder& folder);

// The cycle model is of the kernels: every VFE stage but fc in csim or rtl
// (fc, the frame-buffer compression, is modelled from its calls).
bool cycle_model_applies(const navion::golden::vio::StageSelection& sel) {
  for (const char* st : {"ft", "fd", "ur", "sm", "gv", "fc"})
    if (sel.get(st) != "csim" && sel.get(st) != "rtl") return false;
  return true;
}

int run(const RunArgs& a) {
  const navion::golden::vio::VioConfig cfg = prepare_config(a);
  navion::run::install_interrupt_handlers();
  navion::run::RunFolder folder(a.out, navion::cli::command_line(), a.force);
  try {
    return run_into(a, cfg, folder);
  } catch (const navion::run::Interrupted& e) {
    folder.interrupted(e.what());
    std::fprintf(stderr, "\n");
    std::cerr << "navion run: " << e.what() << "; " << (folder.dir() / "run.json").string()
              << " says interrupted, no results written\n";
    return 128 + e.signal();
  } catch (const std::exception& e) {
    folder.failed(e.what());
    throw;
  }
}

int run_into(const RunArgs& a, const navion::golden::vio::VioConfig& config,
             navion::run::RunFolder& folder) {
  using namespace navion;
  golden::vio::VioConfig cfg = config;
  // Every stage but the oracles (checked by prepare_config; they are made
  // from the sequence) is checked before a sequence is generated or read.
  {
    golden::vio::StageSelection without_oracles = cfg.stages;
    golden::vio::StageSelection::fields(without_oracles, [](const char*, std::string& v) {
      if (v == "oracle") v = "golden";
    });
    stages::make_pipeline_stages(without_oracles);
  }
  const fs::path data = a.dataset.empty() ? cached_synthetic(a) : fs::path(a.dataset);
  dataset::Sequence seq = dataset::read_sequence(data);
  // The oracles' ground truth (prepare_config refused them on --dataset).
  stages::OracleContext oracle_context;
  oracle_context.dataset = data.string();
  oracle_context.options.pixel_sigma = a.oracle_pixel_sigma;
  oracle_context.options.seed = a.seed;
  if (any_oracle(cfg.stages)) {
    navion::synth::GeneratorOptions go;
    go.preset = a.preset;
    go.duration_s = a.duration_s;
    go.seed = a.seed;
    auto truth = std::make_shared<oracle::SyntheticTruth>(go, seq.ground_truth);
    if (cfg.stages.imu == "oracle") {
      // The IMU without noise and bias: its true biases are zero.
      seq.imu = oracle::ideal_imu(*truth, seq.imu, a.oracle_imu_midpoint);
      truth->zero_biases();
      for (dataset::GroundTruthState& g : seq.ground_truth) {
        g.gyro_bias.setZero();
        g.accel_bias.setZero();
      }
    }
    oracle_context.truth = truth;
  }
  golden::vio::PipelineStages factory = stages::make_pipeline_stages(cfg.stages, &oracle_context);
  // The kernels' workload, call by call, for the cycle model when every VFE
  // stage runs a kernel (csim or rtl): workload.csv and metrics.json's
  // "cycle_model".
  std::shared_ptr<cyclemodel::WorkloadLog> workload;
  if (a.chip.empty() && cycle_model_applies(cfg.stages)) {
    workload = std::make_shared<cyclemodel::WorkloadLog>();
    factory.vfe = cyclemodel::recording_factory(factory.vfe, workload);
  }

  if (!seq.ground_truth.empty() && seq.ground_truth.size() < 3)
    throw std::invalid_argument("too_few_ground_truth_poses: " + data.string() + " has " +
                                std::to_string(seq.ground_truth.size()) +
                                " ground-truth poses, at least 3 are needed to evaluate (remove "
                                "state_groundtruth_estimate0 to run without evaluation)");
  chip::RegisterWords words{};
  if (!a.chip.empty()) {
    // The run's settings as the chip's registers hold them (calibration in
    // binary32); the host's initializer uses the same.
    const chip::ChipRun cr = chip::chip_run(cfg, seq.calibration);
    cfg = cr.settings.config;
    seq.calibration = cr.settings.calibration;
    words = cr.words;
  }
  // What the reader skipped (docs/datasets.md, "Reader policy"): the first
  // warnings, then the count.
  constexpr std::size_t kShownWarnings = 5;
  for (std::size_t w = 0; w < seq.warnings.size() && w < kShownWarnings; ++w)
    std::cerr << "navion run: warning: " << dataset::to_string(seq.warnings[w]) << "\n";
  if (seq.warnings.size() > kShownWarnings)
    std::cerr << "navion run: warning: ... " << seq.warnings.size() - kShownWarnings
              << " more reader warnings (navion info " << data.string() << " lists them)\n";
  std::cerr << "navion run: " << data.string() << ", " << seq.frames.size() << " frames, "
            << (a.mono ? "mono" : "stereo") << ", "
            << (a.chip.empty() ? "stages " + selection_string(cfg.stages)
                               : "chip " + a.chip + " (front end, ife, be)")
            << "\n";

  // --chip: navion_chip_top runs the front end, the IFE and the BE; the host
  // streams the sensors and runs golden's initializer.
  navion::chip::ChipCycles cycles;
  const golden::vio::VioResult r =
      a.chip.empty() ? run::run_vio(seq, cfg, progress_bar, factory)
                     : chip::run_chip(seq, cfg, words, progress_bar, chip_options(a), &cycles);
  std::fprintf(stderr, "\n");
  for (const std::string& m : r.messages) std::cerr << "  " << m << "\n";

  const fs::path out = folder.dir();
  const run::MapFilter& map_filter = a.map_filter;
  const run::MapFilterStats ms = run::write_outputs(out, r, map_filter);
  std::cerr << "navion run: map: " << ms.kept << " of " << ms.total << " points kept ("
            << ms.rejected_reprojection << " with reprojection RMS over "
            << map_filter.max_reprojection_px << " px, " << ms.rejected_depth
            << " with depth sigma over " << 100 * map_filter.max_depth_sigma_ratio
            << " % of the depth";
  if (ms.unchecked > 0) std::cerr << "; " << ms.unchecked << " without quality figures kept";
  std::cerr << ")\n";
  std::vector<std::string> written = {"keyframes.tum", "smoothed_keyframes.tum", "tracking.tum",
                                      "map.ply"};

  nlohmann::json j;
  j["dataset"] = data.string();
  j["mode"] = a.mono ? "mono" : "stereo";
  j["frames"] = r.frames;
  j["dataset_skipped"] = {{"unpaired_cam0", seq.skipped.unpaired[0]},
                          {"unpaired_cam1", seq.skipped.unpaired[1]},
                          {"missing_images", seq.skipped.missing_images},
                          {"truncated_rows", seq.skipped.truncated_rows},
                          {"header_rows", seq.skipped.header_rows}};
  j["dataset_warnings"] = seq.warnings.size();
  j["keyframes"] = r.be_keyframes;
  j["frontend_keyframes"] = r.vfe_keyframes;
  j["fps_tracking"] = r.fps_tracking;
  j["ms_per_keyframe"] = r.ms_per_keyframe;
  j["init_mode"] = r.init_mode;
  j["resets"] = r.resets;
  j["rest"] = {{"detect", cfg.rest.detect},
               {"frames_at_rest", r.rest_frames},
               {"keyframes_at_rest", r.rest_keyframes},
               {"tracked_keyframes_at_rest", r.rest_tracked_keyframes},
               {"vision_start_s",
                r.vision_t_ns > 0 && !seq.frames.empty()
                    ? nlohmann::json(1e-9 * static_cast<double>(r.vision_t_ns -
                                                                seq.frames.front().timestamp_ns))
                    : nlohmann::json(nullptr)}};
  j["map_points"] = ms.kept;
  j["map_filter"] = {{"total", ms.total},
                     {"kept", ms.kept},
                     {"rejected_reprojection", ms.rejected_reprojection},
                     {"rejected_depth", ms.rejected_depth},
                     {"unchecked", ms.unchecked},
                     {"max_reprojection_px", map_filter.max_reprojection_px},
                     {"max_depth_sigma_ratio", map_filter.max_depth_sigma_ratio}};
  const auto& t = r.times;
  j["times_ms"] = {{"image_load", t.image_load_ms},
                   {"vfe", t.vfe_ms},
                   {"vfe_keyframes", t.vfe_keyframe_ms},
                   {"ife", t.ife_ms},
                   {"be_linearize", t.be_linearize_ms},
                   {"be_solve", t.be_solve_ms},
                   {"be_marginalize", t.be_marginalize_ms},
                   {"be_retract", t.be_retract_ms},
                   {"total", t.total_ms}};
  j["stages"] = stages_json(cfg.stages, r);
  if (!a.chip.empty()) j["chip"] = a.chip;
  if (!cycles.frames.empty()) {
    j["chip_cycles"] = navion::chip::cycles_json(cycles);
    const nlohmann::json& c = j["chip_cycles"];
    std::printf(
        "chip RTL: %.0f cycles per non-keyframe (max %llu), %.0f per keyframe (max %llu), "
        "%.0f per back-end keyframe\n",
        c["non_keyframe"]["mean"].get<double>(),
        static_cast<unsigned long long>(c["non_keyframe"]["max"].get<std::uint64_t>()),
        c["keyframe"]["mean"].get<double>(),
        static_cast<unsigned long long>(c["keyframe"]["max"].get<std::uint64_t>()),
        c["be_keyframe"]["mean"].get<double>());
  }
  if (workload) {
    workload->finish();
    workload->write_csv(out / "workload.csv");
    written.push_back("workload.csv");
    j["cycle_model"] =
        cyclemodel::prediction_json(cyclemodel::CycleModel::builtin().predict(*workload));
  }

  std::string eval_error;
  // keyframes.csv: after the run's alignment when there is one.
  Eigen::Matrix3d R_align = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_align = Eigen::Vector3d::Zero();
  double s_align = 1.0;
  if (!seq.ground_truth.empty()) {
    const Trajectory gt = eval::from_ground_truth(seq.ground_truth);
    eval::EvalOptions eo;
    eo.alignment = a.mono ? eval::Alignment::kSim3 : eval::Alignment::kSE3;
    try {
      const eval::Metrics m = eval::evaluate(r.keyframes, gt, eo);
      R_align = m.transform.R;
      t_align = m.transform.t;
      s_align = m.transform.s;
      const nlohmann::json mj = eval::to_json(m);
      for (const auto& [k, v] : mj.items()) j[k] = v;
      eval::write_plot(out / "plot.png", m, gt);
      written.push_back("plot.png");
      if (r.tracking.size() >= 3) {
        const eval::Metrics mt = eval::evaluate(r.tracking, gt, eo);
        j["tracking"] = {{"ate_rmse_m", mt.ate_rmse_m},
                         {"normalized_error_pct", mt.normalized_error_pct},
                         {"warnings", mt.warnings}};
        eval::write_plot(out / "plot_tracking.png", mt, gt);
        written.push_back("plot_tracking.png");
      }
      for (const std::string& w : m.warnings) std::cerr << "navion run: warning: " << w << "\n";
      char scale[48] = "";
      if (a.mono) std::snprintf(scale, sizeof scale, ", scale %.4f", m.transform.s);
      if (std::isfinite(m.normalized_error_pct))
        std::printf(
            "ATE %.4f m over %.2f m: normalized error %.3f %% (%s aligned%s); unaligned drift "
            "%.4f m (%.3f %%)\n",
            m.ate_rmse_m, m.path_length_m, m.normalized_error_pct, a.mono ? "Sim(3)" : "SE(3)",
            scale, m.drift_final_m, m.drift_pct);
      else
        std::printf(
            "ATE %.4f m over %.4f m: normalized error undefined (%s aligned%s); unaligned drift "
            "%.4f m\n",
            m.ate_rmse_m, m.path_length_m, a.mono ? "Sim(3)" : "SE(3)", scale, m.drift_final_m);
    } catch (const std::invalid_argument& e) {
      eval_error = std::string("evaluation refused: ") + e.what();
      j["evaluation_error"] = eval_error;
    }
  } else {
    std::printf("no ground truth: trajectory written without evaluation\n");
    eval::write_estimate_plot(out / "plot.png", r.keyframes);
    written.push_back("plot.png");
  }
  j["keyframe_diagnostics"] = run::write_keyframe_log(
      out / "keyframes.csv", r, run::keyframe_errors(r, seq, R_align, t_align, s_align));
  written.push_back("keyframes.csv");
  write_file_atomic(out / "metrics.json", j.dump(2) + "\n");
  written.push_back("metrics.json");
  if (!eval_error.empty()) {
    folder.failed(eval_error);
    std::cerr << "navion run: error: " << eval_error
              << " (trajectories and metrics.json written)\n";
    return 1;
  }
  folder.complete(written);
  std::printf("%zu frames, %zu keyframes, %.1f frames/s tracking, %.1f ms per keyframe\n", r.frames,
              r.be_keyframes, r.fps_tracking, r.ms_per_keyframe);
  print_rtl_cycles(r.ife_stage);
  print_rtl_cycles(r.be_stage);
  std::string list;
  for (const std::string& f : written) list += (list.empty() ? "" : ", ") + f;
  std::printf("wrote %s/: %s, run.json\n", out.string().c_str(), list.c_str());
  if (!a.trace.empty() && std::filesystem::exists(a.trace))
    std::printf("wrote the waveform %s (frames %s)\n", a.trace.c_str(), a.trace_frames.c_str());
  return 0;
}

navion::cli::Action setup_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  app.add_option("--dataset", a->dataset,
                 "EuRoC ASL sequence folder (holding mav0/); default: a synthetic one")
      ->check(CLI::ExistingDirectory);
  app.add_option("--config", a->config,
                 "VIO configuration YAML (default: the chip's maximum configuration)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", a->out,
                 "Output folder; an earlier run's files there are replaced (run.json marks the "
                 "run in progress, complete or failed)")
      ->capture_default_str();
  app.add_flag("--force", a->force,
               "Write into a non-empty --out that holds no run.json (the files a run writes are "
               "removed first)");
  app.add_flag("--mono", a->mono, "Monocular mode (left camera only)");
  app.add_option("--vfe", a->vfe,
                 "Implementation of every VFE stage (ft fd ur sm gv fc): golden | csim | rtl")
      ->check(CLI::IsMember({"golden", "csim", "rtl"}));
  app.add_option(
      "--stage", a->stages,
      "Implementation of one stage, STAGE=IMPL (stages ft fd ur sm gv fc ife be; golden | csim | "
      "rtl; oracles from the synthetic sequence's ground truth: ft sm imu init =oracle), "
      "repeatable, applied after --vfe and the config's stages section");
  app.add_option("--oracle-pixel-sigma", a->oracle_pixel_sigma,
                 "Gaussian noise of --stage ft=oracle on each true projection [px per axis]")
      ->check(navion::cli::number_in(0.0, 100.0, "px"))
      ->capture_default_str();
  app.add_flag("--oracle-imu-midpoint", a->oracle_imu_midpoint,
               "With --stage imu=oracle: each sample holds the true values at the middle of its "
               "interval (removed the half-sample lag of a preintegration holding each sample "
               "to the next; against the current one, which integrates between samples, it "
               "shifts the rates half a sample early)");
  app.add_option("--chip", a->chip,
                 "Run the chip (navion_chip_top: front end, IFE and BE) configured through its "
                 "registers, golden's initializer on the host; csim: C simulation, rtl: the "
                 "Verilated RTL (built with -DNAVION_CHIP_RTL=ON), lockstep: both on every "
                 "call, stopping at the first output that differs (named with its call, op, "
                 "member and byte)")
      ->check(CLI::IsMember({"csim", "rtl", "lockstep"}));
  app.add_option("--trace", a->trace,
                 "With --chip rtl: write the RTL's waveform (FST) of the frames --trace-frames "
                 "to this file");
  app.add_option("--trace-frames", a->trace_frames,
                 "Frames of the waveform, A:B (indices from 0, inclusive) or A")
      ->capture_default_str();
  app.add_option("--preset", a->preset, "Preset of the default synthetic sequence")
      ->check(CLI::IsMember({"easy", "medium", "difficult"}))
      ->capture_default_str();
  app.add_option("--duration", a->duration_s, "Length of the default synthetic sequence [s]")
      ->check(navion::cli::number_in(0.05, 86400.0, "s"))
      ->capture_default_str();
  app.add_option("--seed", a->seed, "Seed of the default synthetic sequence")
      ->check(navion::cli::unsigned_integer(std::numeric_limits<std::uint64_t>::max()))
      ->capture_default_str();
  app.add_option("--cache", a->cache, "Folder of generated sequences")->capture_default_str();
  app.add_option("--map-max-reprojection", a->map_filter.max_reprojection_px,
                 "map.ply keeps points whose reprojection RMS is at most this [px]")
      ->check(navion::cli::number_in(0.0, 1e9, "px"))
      ->capture_default_str();
  app.add_option("--map-max-depth-ratio", a->map_filter.max_depth_sigma_ratio,
                 "map.ply keeps points whose depth sigma is at most this share of their depth")
      ->check(navion::cli::number_in(0.0, 1e9, ""))
      ->capture_default_str();
  return [a] { return run(*a); };
}

}  // namespace

NAVION_REGISTER_COMMAND(run, "run", "Run the VIO over a sequence and evaluate it", setup_run);
