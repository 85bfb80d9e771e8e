// Runs the golden VIO over one EuRoC-format sequence and prints its error
// against the sequence's ground truth (the measurement behind
// docs/golden_be.md). Usage:
//   golden_vio_eval DATASET [--config FILE] [--mono] [--out DIR]
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "navion/dataset/reader.h"
#include "navion/eval/metrics.h"
#include "navion/golden/vio/pipeline.h"
#include "navion/run/outputs.h"
#include "navion/run/run_vio.h"

int main(int argc, char** argv) {
  using namespace navion;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DATASET [--config FILE] [--mono] [--out DIR]\n", argv[0]);
    return 2;
  }
  std::string dataset = argv[1], config_file, out_dir;
  bool mono = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--config") && i + 1 < argc)
      config_file = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc)
      out_dir = argv[++i];
    else if (!std::strcmp(argv[i], "--mono"))
      mono = true;
    else {
      std::fprintf(stderr, "unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  try {
    golden::vio::VioConfig cfg =
        config_file.empty() ? golden::vio::VioConfig{} : golden::vio::load_vio_config(config_file);
    if (mono) cfg.vfe.keyframe.stereo = false;
    const dataset::Sequence seq = dataset::read_sequence(dataset);
    const golden::vio::VioResult r = run::run_vio(seq, cfg, [](const run::Progress& p) {
      std::fprintf(stderr, "\r%zu/%zu frames, %zu keyframes, %.1f fps", p.frames_done,
                   p.frames_total, p.keyframes, p.fps);
    });
    std::fprintf(stderr, "\n");
    for (const auto& m : r.messages) std::cerr << "  " << m << '\n';
    if (!out_dir.empty()) run::write_outputs(out_dir, r);
    const Trajectory gt = eval::from_ground_truth(seq.ground_truth);
    eval::EvalOptions eo;
    eo.alignment = mono ? eval::Alignment::kSim3 : eval::Alignment::kSE3;
    const auto report = [&](const char* name, const Trajectory& t) {
      if (t.size() < 3) {
        std::printf("%s: %zu poses\n", name, t.size());
        return;
      }
      const eval::Metrics m = eval::evaluate(t, gt, eo);
      if (std::getenv("NAVION_VIO_EVAL_VERBOSE")) {
        for (std::size_t i = 0; i < m.aligned_est.size();
             i += std::max<std::size_t>(1, m.aligned_est.size() / 12)) {
          const Eigen::Quaterniond d = m.matched_gt[i].q.conjugate() * m.aligned_est[i].q;
          const Eigen::AngleAxisd aa(d);
          std::printf(
              "  t %.2f s  position error %.4f m  rotation error %.3f deg about (%.2f %.2f %.2f)\n",
              (m.aligned_est[i].t_ns - m.aligned_est[0].t_ns) * 1e-9, m.position_errors_m[i],
              aa.angle() * 180 / M_PI, aa.axis().x(), aa.axis().y(), aa.axis().z());
        }
      }
      std::printf("%-18s poses %5zu  ATE %.4f m  path %.2f m  normalized %.3f %%  rot %.3f deg\n",
                  name, m.matched, m.ate_rmse_m, m.path_length_m, m.normalized_error_pct,
                  m.ate_rot_rmse_deg);
    };
    report("keyframes", r.keyframes);
    report("smoothed_keyframes", r.smoothed_keyframes);
    report("tracking", r.tracking);
    const auto& t = r.times;
    const double kfs = static_cast<double>(std::max<std::size_t>(r.be_keyframes, 1));
    std::printf("per keyframe: %.1f vision factors, %.1f nonzero blocks of H; landmarks",
                r.vision_factors / kfs, r.h_nonzero_blocks / kfs);
    for (int k = 0; k < golden::be::kLandmarkStatusCount; ++k)
      std::printf(" %s %.1f", golden::be::to_string(static_cast<golden::be::LandmarkStatus>(k)),
                  r.landmark_status[static_cast<std::size_t>(k)] / kfs);
    std::printf("\n");
    std::printf("frames %zu  keyframes %zu (be %zu)  init %s  resets %zu  damped %zu  map %zu\n",
                r.frames, r.vfe_keyframes, r.be_keyframes, r.init_mode.c_str(), r.resets,
                r.damped_solves, r.map.size());
    std::printf(
        "fps %.1f  ms/kf %.1f  | load %.0f vfe %.0f (kf %.0f) ife %.0f  be lin %.0f solve %.0f "
        "marg %.0f retract %.0f  total %.0f ms\n",
        r.fps_tracking, r.ms_per_keyframe, t.image_load_ms, t.vfe_ms, t.vfe_keyframe_ms, t.ife_ms,
        t.be_linearize_ms, t.be_solve_ms, t.be_marginalize_ms, t.be_retract_ms, t.total_ms);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
