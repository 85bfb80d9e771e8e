// navion synth --trajectory end to end: a TUM file of the analytic flight
// renders a sequence whose ground truth is that flight at the file's stamps; a
// EuRoC ground truth replays the same way; bad rows, gaps and an --out that is
// not a sequence folder are errors naming the file, line or pose; the IMU noise
// comes from --imu-yaml.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "navion/dataset/reader.h"
#include "navion/dataset/sensor_yaml.h"
#include "navion/eval/trajectory.h"
#include "navion/synth/trajectory.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using navion::test::run_command;

std::string cli(const std::string& args) { return std::string(NAVION_CLI) + " " + args; }

// The easy flight of seed 2 as TUM rows at 100 Hz from t = 1000.5 s.
navion::Trajectory flight(double seconds) {
  const navion::synth::Trajectory t(2, navion::synth::preset_by_name("easy"));
  navion::Trajectory out;
  for (int k = 0; k <= static_cast<int>(seconds * 100); ++k) {
    const navion::synth::BodyState s = t.at(k * 0.01);
    navion::Pose p;
    p.t_ns = 1'000'500'000'000 + k * 10'000'000LL;
    p.p = s.p_w_b;
    p.q = Eigen::Quaterniond(s.R_w_b);
    out.push_back(p);
  }
  return out;
}

double angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.inverse() * b).angle() * 180 / M_PI;
}

TEST(SynthTrajectoryCli, GroundTruthIsTheGivenTrajectory) {
  navion::test::ScratchDir dir("traj");
  const navion::Trajectory in = flight(4.0);
  navion::eval::write_tum(dir.path() / "f.tum", in);
  const fs::path seq = dir.path() / "seq";
  const auto r = run_command(cli("synth --trajectory " + (dir.path() / "f.tum").string() +
                                 " --preset medium --out " + seq.string()));
  std::printf("%s", r.output.c_str());
  ASSERT_EQ(r.status, 0);
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".partial-"), std::string::npos) << "left " << e.path();
  const navion::dataset::Sequence s = navion::dataset::read_sequence(seq);
  EXPECT_TRUE(s.warnings.empty());
  // Frames every 50 ms from the first stamp + the 0.15 s margin to the last - 0.15 s.
  ASSERT_EQ(s.frames.size(), 75u);
  EXPECT_EQ(s.frames.front().timestamp_ns, in.front().t_ns + 150'000'000);
  double pos = 0, rot = 0;
  int matched = 0;
  for (const navion::Pose& p : in) {
    const auto g = s.ground_truth_at(p.t_ns);
    if (!g) continue;
    pos = std::max(pos, (g->p_w_b - p.p).norm());
    rot = std::max(rot, angle_deg(g->q_w_b, p.q));
    ++matched;
  }
  std::printf("ground truth at %d input stamps: position %.4f m, rotation %.4f deg\n", matched, pos,
              rot);
  EXPECT_GE(matched, 360);
  EXPECT_LT(pos, 0.003);
  EXPECT_LT(rot, 0.2);

  // Its EuRoC ground truth replays to the same path (less a margin at each end).
  const fs::path seq2 = dir.path() / "seq2";
  ASSERT_EQ(run_command(cli("synth --trajectory " +
                            (seq / "mav0/state_groundtruth_estimate0/data.csv").string() +
                            " --out " + seq2.string()))
                .status,
            0);
  const navion::dataset::Sequence s2 = navion::dataset::read_sequence(seq2);
  EXPECT_EQ(s2.frames.front().timestamp_ns, s.frames.front().timestamp_ns + 150'000'000);
  double pos2 = 0;
  for (const auto& g : s2.ground_truth)
    pos2 = std::max(pos2, (s.ground_truth_at(g.timestamp_ns)->p_w_b - g.p_w_b).norm());
  std::printf("EuRoC replay: position %.4f m\n", pos2);
  EXPECT_LT(pos2, 0.002);
}

TEST(SynthTrajectoryCli, BadInputIsAnErrorNamingWhere) {
  navion::test::ScratchDir dir("trajbad");
  const fs::path f = dir.path() / "f.tum";
  navion::eval::write_tum(f, flight(2.0));
  navion::test::replace_data_line(f, 2, "1000.52 0 0 1 0 0 0");  // 7 fields
  auto r = run_command(
      cli("synth --trajectory " + f.string() + " --out " + (dir.path() / "o").string()));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find(f.string() + ":4"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "o"));

  navion::Trajectory gap = flight(2.0);
  for (std::size_t k = 100; k < gap.size(); ++k) gap[k].t_ns += 1'000'000'000;
  navion::eval::write_tum(f, gap);
  r = run_command(
      cli("synth --trajectory " + f.string() + " --out " + (dir.path() / "o").string()));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("pose 101"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gap of 1.01 s"), std::string::npos) << r.output;

  // An --out holding other files is not replaced.
  navion::eval::write_tum(f, flight(2.0));
  fs::create_directories(dir.path() / "busy");
  navion::test::write_file(dir.path() / "busy" / "keep.txt", "x");
  r = run_command(
      cli("synth --trajectory " + f.string() + " --out " + (dir.path() / "busy").string()));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("not a sequence folder"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "busy" / "keep.txt"));
}

TEST(SynthTrajectoryCli, ImuNoiseFromASensorYaml) {
  navion::test::ScratchDir dir("trajimu");
  const fs::path f = dir.path() / "f.tum";
  navion::eval::write_tum(f, flight(1.0));
  navion::ImuCalibration imu;
  imu.gyroscope_noise_density = 5e-4;
  imu.gyroscope_random_walk = 4e-5;
  imu.accelerometer_noise_density = 3e-3;
  imu.accelerometer_random_walk = 5e-3;
  navion::test::write_file(dir.path() / "imu.yaml", navion::dataset::imu_yaml(imu));
  const fs::path seq = dir.path() / "seq";
  ASSERT_EQ(run_command(cli("synth --trajectory " + f.string() + " --imu-yaml " +
                            (dir.path() / "imu.yaml").string() + " --out " + seq.string()))
                .status,
            0);
  const navion::ImuCalibration got = navion::dataset::read_sequence(seq).calibration.imu;
  EXPECT_EQ(got.gyroscope_noise_density, 5e-4);
  EXPECT_EQ(got.gyroscope_random_walk, 4e-5);
  EXPECT_EQ(got.accelerometer_noise_density, 3e-3);
  EXPECT_EQ(got.accelerometer_random_walk, 5e-3);
  EXPECT_EQ(got.rate_hz, 200.0);
}

}  // namespace
