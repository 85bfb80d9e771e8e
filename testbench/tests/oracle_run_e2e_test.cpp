// `navion run` with the oracle stages on a short synthetic sequence, and its
// keyframes.csv:
//  - every oracle at once: the run completes with init mode "oracle", one
//    CSV row per back-end keyframe plus the initialization, the first row's
//    error 0 (1e-9: the true state), the true biases 0 (the IMU oracle has
//    none), a covariance and a finite NEES on every other row;
//  - golden on the same sequence: the true biases of the first row are the
//    ground truth's at its stamp (the sequence's data.csv, 1e-9); the RMS of
//    the rows' aligned rotation and translation errors equals the
//    evaluation's ate_rot_rmse_deg and ate_rmse_m (relative 1e-9);
//  - an oracle with --dataset is refused, naming the stage and the dataset.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using Table = std::vector<std::map<std::string, double>>;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

Table read_csv(const fs::path& file, std::vector<std::string>& header) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  header = split(line);
  Table t;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    EXPECT_EQ(cells.size(), header.size()) << file << ": " << line;
    std::map<std::string, double> row;
    for (std::size_t k = 0; k < cells.size() && k < header.size(); ++k)
      row[header[k]] = std::stod(cells[k]);
    t.push_back(row);
  }
  return t;
}

nlohmann::json metrics(const fs::path& run) {
  return nlohmann::json::parse(navion::test::read_file(run / "metrics.json"));
}

class OracleRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("navion_oracle_run_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static navion::test::CommandResult run(const std::string& name, const std::string& extra) {
    return navion::test::run_command(
        std::string(NAVION_CLI) + " run --preset difficult --duration 3 --seed 1 --cache " +
        (root_ / "cache").string() + " --out " + (root_ / name).string() + " " + extra);
  }
  static fs::path root_;
};
fs::path OracleRun::root_;

TEST_F(OracleRun, EveryOracleGivesTheTrueStartAndConsistentRows) {
  const auto r = run("all",
                     "--stage ft=oracle --stage sm=oracle --stage imu=oracle --stage init=oracle "
                     "--oracle-pixel-sigma 0.3");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json m = metrics(root_ / "all");
  EXPECT_EQ(m["init_mode"], "oracle");
  EXPECT_EQ(m["stages"]["selection"]["ft"], "oracle");
  EXPECT_EQ(m["stages"]["selection"]["init"], "oracle");
  std::vector<std::string> header;
  const Table t = read_csv(root_ / "all" / "keyframes.csv", header);
  for (const char* c : {"index", "t_s", "track_len_mean", "track_len_min", "mono_inliers",
                        "stereo_inliers", "vision_factors", "parallax_px", "rot_err_deg",
                        "trans_err_m", "nees_pose", "nees_rot", "bg_x", "ba_true_z"})
    EXPECT_NE(std::find(header.begin(), header.end(), c), header.end()) << c;
  const std::size_t kf = m["keyframes"].get<std::size_t>();
  ASSERT_EQ(t.size(), kf + 1) << "one row per back-end keyframe and the initialization";
  EXPECT_EQ(m["keyframe_diagnostics"]["keyframes"].get<std::size_t>(), kf + 1);
  EXPECT_EQ(t[0].at("initialization"), 1);
  EXPECT_LT(t[0].at("rot_err_init_deg"), 1e-9);
  EXPECT_LT(t[0].at("trans_err_init_m"), 1e-9);
  double nees_sum = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    for (const char* c :
         {"bg_true_x", "bg_true_y", "bg_true_z", "ba_true_x", "ba_true_y", "ba_true_z"})
      EXPECT_EQ(t[k].at(c), 0.0) << "row " << k << " " << c;
    if (k == 0) continue;
    EXPECT_TRUE(std::isfinite(t[k].at("nees_pose"))) << "row " << k;
    EXPECT_GT(t[k].at("vision_factors"), 0) << "row " << k;
    EXPECT_GE(t[k].at("track_len_mean"), t[k].at("track_len_min")) << "row " << k;
    nees_sum += t[k].at("nees_pose");
  }
  EXPECT_EQ(m["keyframe_diagnostics"]["with_covariance"].get<std::size_t>(), kf);
  EXPECT_NEAR(m["keyframe_diagnostics"]["nees_pose_mean"].get<double>(), nees_sum / kf,
              1e-6 * nees_sum / kf);
  std::printf("[ measured ] %zu keyframes, mean NEES %.2f, normalized error %.3f %%\n", kf,
              nees_sum / kf, m["normalized_error_pct"].get<double>());
}

TEST_F(OracleRun, GoldenRowsCarryTheGroundTruthBiases) {
  const auto r = run("golden", "");
  ASSERT_EQ(r.status, 0) << r.output;
  std::vector<std::string> header;
  const Table t = read_csv(root_ / "golden" / "keyframes.csv", header);
  ASSERT_GT(t.size(), 5u);
  // The ground truth row at the first keyframe's stamp (frames lie on IMU stamps).
  const nlohmann::json m = metrics(root_ / "golden");
  const fs::path gt = fs::path(m["dataset"].get<std::string>()) / "mav0" /
                      "state_groundtruth_estimate0" / "data.csv";
  std::ifstream in(gt);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    for (const auto& c : split(line)) v.push_back(std::stod(c));
    rows.push_back(v);
  }
  ASSERT_FALSE(rows.empty()) << gt;
  const double t0 = rows.front()[0];  // the first frame's stamp: the first ground truth's
  const double want = t0 + 1e9 * t[0].at("t_s");
  std::size_t best = 0;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (std::abs(rows[k][0] - want) < std::abs(rows[best][0] - want)) best = k;
  // Columns: t, p xyz, q wxyz, v xyz, b_w xyz, b_a xyz.
  const char* cols[] = {"bg_true_x", "bg_true_y", "bg_true_z",
                        "ba_true_x", "ba_true_y", "ba_true_z"};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(t[0].at(cols[k]), rows[best][11 + k], 1e-9) << cols[k];
  EXPECT_NE(t[0].at("bg_true_x"), 0.0) << "the difficult preset has turn-on biases";
  double rot = 0, trans = 0;
  for (const auto& row : t) {
    rot += row.at("rot_err_deg") * row.at("rot_err_deg");
    trans += row.at("trans_err_m") * row.at("trans_err_m");
  }
  rot = std::sqrt(rot / static_cast<double>(t.size()));
  trans = std::sqrt(trans / static_cast<double>(t.size()));
  const double ate_rot = m["ate_rot_rmse_deg"].get<double>(), ate = m["ate_rmse_m"].get<double>();
  std::printf(
      "[ measured ] rows: rotation RMS %.6f deg, translation RMS %.6f m; evaluation %.6f "
      "deg, %.6f m\n",
      rot, trans, ate_rot, ate);
  EXPECT_NEAR(rot, ate_rot, 1e-9 * ate_rot);
  EXPECT_NEAR(trans, ate, 1e-9 * ate);
}

TEST_F(OracleRun, RefusedOnADatasetNamingStageAndDataset) {
  const fs::path data = root_ / "not_generated";
  fs::create_directories(data);
  const auto r =
      navion::test::run_command(std::string(NAVION_CLI) + " run --dataset " + data.string() +
                                " --out " + (root_ / "refused").string() + " --stage imu=oracle");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("stage imu=oracle"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(data.string()), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(root_ / "refused" / "metrics.json"));
}

}  // namespace
