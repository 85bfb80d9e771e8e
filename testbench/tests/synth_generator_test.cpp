// The generator end to end: writes a EuRoC folder that the reader reads back, same bytes
// for the same seed.
#include <gtest/gtest.h>

#include "navion/dataset/reader.h"
#include "navion/synth/generator.h"
#include "test_util.h"

namespace navion::synth {
namespace {

TEST(SynthGenerator, WritesAReadableEurocFolder) {
  test::ScratchDir dir("gen");
  GeneratorOptions o;
  o.preset = "medium";
  o.duration_s = 1.5;
  o.seed = 4;
  Generator g(o);
  const GeneratorStats st = g.write(dir.path());
  EXPECT_EQ(st.frames, 30u);
  EXPECT_EQ(st.imu_samples, 301u);
  const dataset::Sequence s = dataset::read_sequence(dir.path(), {true, true});
  EXPECT_TRUE(s.warnings.empty());
  ASSERT_EQ(s.frames.size(), 30u);
  EXPECT_EQ(s.frames[1].timestamp_ns - s.frames[0].timestamp_ns, 50000000);
  EXPECT_EQ(s.imu[1].t_ns - s.imu[0].t_ns, 5000000);
  EXPECT_EQ(s.imu.front().t_ns, s.frames.front().timestamp_ns);
  EXPECT_EQ(s.ground_truth.size(), s.imu.size());
  EXPECT_EQ(s.calibration, euroc_calibration());
  const cv::Mat img = s.left(29);
  EXPECT_EQ(img.cols, 752);
  EXPECT_EQ(img.rows, 480);
  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  EXPECT_GT(stddev[0], 15.0) << "image has little contrast";
  // Ground truth holds the trajectory the images were rendered from.
  const BodyState b = g.trajectory().at(1.0);
  const auto gt = s.ground_truth_at(s.frames[20].timestamp_ns);
  ASSERT_TRUE(gt.has_value());
  EXPECT_LT((gt->p_w_b - b.p_w_b).norm(), 1e-12);
  EXPECT_LT((gt->v_w_b - b.v_w_b).norm(), 1e-12);
  // The medium preset's turn-on biases start the ground truth's bias columns.
  EXPECT_FALSE(g.imu_options().initial_gyro_bias.isZero());
  EXPECT_EQ(s.ground_truth.front().gyro_bias, g.imu_options().initial_gyro_bias);
  EXPECT_EQ(s.ground_truth.front().accel_bias, g.imu_options().initial_accel_bias);
}

TEST(SynthGenerator, SameSeedSameBytesOtherSeedOtherScene) {
  test::ScratchDir dir("det");
  GeneratorOptions o;
  o.duration_s = 0.2;
  o.seed = 9;
  Generator(o).write(dir.path() / "a");
  Generator(o).write(dir.path() / "b");
  o.seed = 10;
  Generator(o).write(dir.path() / "c");
  const std::string png = "mav0/cam1/data/" + std::to_string(o.start_ns + 150000000) + ".png";
  for (const char* f : {"mav0/imu0/data.csv", "mav0/state_groundtruth_estimate0/data.csv"}) {
    EXPECT_EQ(test::read_file(dir.path() / "a" / f), test::read_file(dir.path() / "b" / f)) << f;
    EXPECT_NE(test::read_file(dir.path() / "a" / f), test::read_file(dir.path() / "c" / f)) << f;
  }
  EXPECT_EQ(test::read_file(dir.path() / "a" / png), test::read_file(dir.path() / "b" / png));
  EXPECT_NE(test::read_file(dir.path() / "a" / png), test::read_file(dir.path() / "c" / png));
}

TEST(SynthGenerator, DefaultsAreEasyThirtySeconds) {
  const GeneratorOptions o;
  EXPECT_EQ(o.preset, "easy");
  EXPECT_EQ(o.duration_s, 30.0);
  EXPECT_EQ(Generator(o).frame_count(), 600u);
  EXPECT_THROW(preset_by_name("hard"), std::invalid_argument);
}

}  // namespace
}  // namespace navion::synth
