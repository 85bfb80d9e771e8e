// navion eval: trajectory error of an estimate against ground truth.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "command.h"
#include "navion/common/atomic_file.h"
#include "navion/eval/metrics.h"
#include "navion/eval/plot.h"

namespace {

struct EvalArgs {
  std::string est, gt, align = "se3", out;
  bool nearest = false;
  double max_dt = 0.02, max_gap = 0.1;
};

navion::cli::Action setup(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  app.add_option("--est", a->est, "Estimated trajectory (TUM or EuRoC CSV)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--gt", a->gt, "Ground truth (TUM, or EuRoC state_groundtruth_estimate0/data.csv)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--align", a->align, "Alignment of the estimate")
      ->check(CLI::IsMember({"none", "se3", "sim3", "posyaw"}))
      ->capture_default_str();
  app.add_option("--out", a->out, "Folder for metrics.json, aligned_est.tum and plot.png");
  app.add_flag("--nearest", a->nearest,
               "Associate with the nearest ground-truth stamp instead of interpolating");
  app.add_option("--max-dt", a->max_dt, "Nearest association: largest stamp difference [s]")
      ->check(navion::cli::number_in(0.0, navion::eval::kMaxAssociationS, "s"))
      ->capture_default_str();
  app.add_option("--max-gap", a->max_gap, "Interpolation: largest ground-truth gap [s]")
      ->check(navion::cli::number_in(0.0, navion::eval::kMaxAssociationS, "s"))
      ->capture_default_str();
  return [a] {
    const navion::Trajectory est = navion::eval::read_trajectory(a->est);
    const navion::Trajectory gt = navion::eval::read_trajectory(a->gt);
    navion::eval::EvalOptions opt;
    opt.alignment = navion::eval::parse_alignment(a->align);
    opt.association.interpolate = !a->nearest;
    opt.association.max_dt_s = a->max_dt;
    opt.association.max_gap_s = a->max_gap;
    const navion::eval::Metrics m = navion::eval::evaluate(est, gt, opt);
    const nlohmann::json j = navion::eval::to_json(m);
    const auto pct = [](double v) {
      return std::isfinite(v) ? std::to_string(v) + " %" : std::string("undefined");
    };
    std::cout << "matched " << m.matched << " of " << m.est_poses << " poses, alignment "
              << a->align << "\n"
              << "ATE RMSE " << m.ate_rmse_m << " m, path length " << m.path_length_m
              << " m, normalized error " << pct(m.normalized_error_pct) << "\n"
              << "relative error " << pct(m.rpe_trans_mean_pct) << " / "
              << (std::isfinite(m.rpe_rot_mean_deg) ? std::to_string(m.rpe_rot_mean_deg) + " deg"
                                                    : std::string("undefined"))
              << "\n"
              << "unaligned (first pose): drift " << m.drift_final_m << " m = " << pct(m.drift_pct)
              << " of the path, RMSE " << m.first_pose_rmse_m << " m, " << m.first_pose_rot_rmse_deg
              << " deg\n";
    if (m.alignment == navion::eval::Alignment::kSim3)
      std::cout << "Sim(3) scale " << m.transform.s << "\n";
    for (const std::string& w : m.warnings) std::cerr << "navion eval: warning: " << w << "\n";
    if (!a->out.empty()) {
      const std::filesystem::path dir(a->out);
      std::filesystem::create_directories(dir);
      navion::write_file_atomic(dir / "metrics.json", j.dump(2) + "\n");
      navion::eval::write_tum(dir / "aligned_est.tum", m.aligned_est);
      navion::eval::write_plot(dir / "plot.png", m, gt);
      std::cout << "wrote " << (dir / "metrics.json").string() << ", aligned_est.tum, plot.png\n";
    }
    return 0;
  };
}

}  // namespace

NAVION_REGISTER_COMMAND(
    eval, "eval", "Trajectory error (ATE, relative error, normalized error) against ground truth",
    setup);
