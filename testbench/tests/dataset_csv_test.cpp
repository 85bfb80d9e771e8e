// CSV and sensor.yaml parsing: quirks of real EuRoC files and rejected input.
#include <gtest/gtest.h>

#include "navion/dataset/csv.h"
#include "navion/dataset/sensor_yaml.h"

namespace navion::dataset {
namespace {

// Expects a DatasetError naming file `file` and line `line` whose message contains `what`.
template <class F>
void expect_error(F&& f, const std::string& file, std::size_t line, const std::string& what) {
  try {
    f();
    ADD_FAILURE() << "no error thrown; expected " << file << ":" << line << " " << what;
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), file) << e.what();
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos)
        << "message: " << e.what() << "\nexpected: " << what;
  }
}

TEST(DatasetCsv, HeaderCrlfBlankLinesAndSpaces) {
  const std::string text =
      "\xEF\xBB\xBF#timestamp [ns],filename\r\n"
      "1403636579763555584, 1403636579763555584.png\r\n"
      "\r\n"
      "   \n"
      "# a comment in the middle\n"
      "1403636579813555584,1403636579813555584.png";  // no final newline
  const std::vector<CameraRow> rows = parse_camera_csv(text, "cam0/data.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].timestamp_ns, 1403636579763555584);
  EXPECT_EQ(rows[0].filename, "1403636579763555584.png");
  EXPECT_EQ(rows[0].line, 2u);
  EXPECT_EQ(rows[1].line, 6u);
}

TEST(DatasetCsv, ImuAndGroundTruthRows) {
  const std::vector<ImuSample> imu =
      parse_imu_csv("#t\n10,0.1,-0.2,3e-3,9.81,+0.5,-1E2\n20,0,0,0,0,0,0\n", "imu0/data.csv");
  ASSERT_EQ(imu.size(), 2u);
  EXPECT_EQ(imu[0].gyro, Eigen::Vector3d(0.1, -0.2, 3e-3));
  EXPECT_EQ(imu[0].accel, Eigen::Vector3d(9.81, 0.5, -100.0));
  const std::vector<GroundTruthState> gt =
      parse_groundtruth_csv("5,1,2,3,0.5,0.5,0.5,0.5,4,5,6,7,8,9,10,11,12\n", "gt.csv");
  ASSERT_EQ(gt.size(), 1u);
  EXPECT_EQ(gt[0].p_w_b, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(gt[0].q_w_b.w(), 0.5);
  EXPECT_EQ(gt[0].v_w_b, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(gt[0].gyro_bias, Eigen::Vector3d(7, 8, 9));
  EXPECT_EQ(gt[0].accel_bias, Eigen::Vector3d(10, 11, 12));
}

TEST(DatasetCsv, RejectsMalformedFields) {
  expect_error([] { parse_imu_csv("#h\n10,0.1,0.2,0.3,1,2\n", "imu0/data.csv"); }, "imu0/data.csv",
               2, "expected 7 comma-separated fields");
  expect_error([] { parse_imu_csv("10,0.1,0.2,0.3,1,2,3x\n", "imu0/data.csv"); }, "imu0/data.csv",
               1, "'a_RS_S_z' is not a number");
  expect_error([] { parse_imu_csv("10,0.1,,0.3,1,2,3\n", "imu0/data.csv"); }, "imu0/data.csv", 1,
               "'w_RS_S_y' is empty");
  expect_error([] { parse_imu_csv("10.5,0.1,0.2,0.3,1,2,3\n", "imu0/data.csv"); }, "imu0/data.csv",
               1, "'timestamp' is not an integer");
  expect_error([] { parse_imu_csv("99999999999999999999,0,0,0,0,0,0\n", "imu0/data.csv"); },
               "imu0/data.csv", 1, "out of range");
  expect_error([] { parse_imu_csv("1,0,0,0,0,0,1e999\n", "imu0/data.csv"); }, "imu0/data.csv", 1,
               "out of range");
  expect_error([] { parse_camera_csv("1,\n", "cam0/data.csv"); }, "cam0/data.csv", 1,
               "'filename' is empty");
  expect_error([] { parse_camera_csv("1,../x.png\n", "cam0/data.csv"); }, "cam0/data.csv", 1,
               "plain file name");
  expect_error([] { parse_camera_csv("1,a\rb.png\n", "cam0/data.csv"); }, "cam0/data.csv", 1,
               "carriage return");
}

TEST(DatasetCsv, RejectsNanAndInf) {
  expect_error([] { parse_imu_csv("1,0,nan,0,0,0,0\n", "imu0/data.csv"); }, "imu0/data.csv", 1,
               "'w_RS_S_y' is not finite");
  expect_error([] { parse_imu_csv("1,0,0,0,0,0,-inf\n", "imu0/data.csv"); }, "imu0/data.csv", 1,
               "'a_RS_S_z' is not finite");
  expect_error([] { parse_groundtruth_csv("5,1,2,3,1,0,0,0,4,5,6,7,8,9,10,11,NaN\n", "gt.csv"); },
               "gt.csv", 1, "'b_a_RS_S_z' is not finite");
}

TEST(DatasetCsv, RejectsNonMonotonicAndDuplicatedStamps) {
  expect_error(
      [] {
        parse_imu_csv("#h\n10,0,0,0,0,0,0\n20,0,0,0,0,0,0\n15,0,0,0,0,0,0\n", "imu0/data.csv");
      },
      "imu0/data.csv", 4, "non-monotonic timestamp 15 after 20");
  expect_error([] { parse_camera_csv("10,a.png\n10,b.png\n", "cam0/data.csv"); }, "cam0/data.csv",
               2, "duplicated timestamp 10");
  expect_error([] { parse_camera_csv("-10,a.png\n", "cam0/data.csv"); }, "cam0/data.csv", 1,
               "negative timestamp");
}

TEST(DatasetCsv, RejectsNonUnitQuaternion) {
  expect_error([] { parse_groundtruth_csv("5,1,2,3,0.9,0,0,0,4,5,6,7,8,9,10,11,12\n", "gt.csv"); },
               "gt.csv", 1, "quaternion q_RS is not unit");
}

TEST(DatasetCsv, FormatDoubleRoundTripsExactly) {
  for (double v : {0.1, 1.0 / 3.0, -2.5e-300, 1.76187114e-05, 458.654, 6.02214076e23}) {
    EXPECT_EQ(parse_double_field(format_double(v), "x", 1, "v"), v) << format_double(v);
  }
}

TEST(DatasetSensorYaml, EurocCalibrationRoundTrip) {
  const Calibration c = euroc_calibration();
  for (int i = 0; i < 2; ++i) {
    const std::string text = camera_yaml(c.cameras[i]);
    EXPECT_EQ(parse_camera_yaml(text, "cam/sensor.yaml"), c.cameras[i]) << text;
  }
  EXPECT_EQ(parse_imu_yaml(imu_yaml(c.imu), "imu0/sensor.yaml"), c.imu);
}

TEST(DatasetSensorYaml, ReadsTheEurocFileLayout) {
  // As distributed with EuRoC (comments, line-wrapped flow sequence, integer rate).
  const std::string text =
      "# General sensor definitions.\nsensor_type: camera\ncomment: VI-Sensor cam0 (MT9M034)\n\n"
      "# Sensor extrinsics wrt. the body-frame.\nT_BS:\n  cols: 4\n  rows: 4\n"
      "  data: [0.0148655429818, -0.999880929698, 0.00414029679422, -0.0216401454975,\n"
      "         0.999557249008, 0.0149672133247, 0.025715529948, -0.064676986768,\n"
      "        -0.0257744366974, 0.00375618835797, 0.999660727178, 0.00981073058949,\n"
      "         0.0, 0.0, 0.0, 1.0]\n\n"
      "# Camera specific definitions.\nrate_hz: 20\nresolution: [752, 480]\ncamera_model: pinhole\n"
      "intrinsics: [458.654, 457.296, 367.215, 248.375] #fu, fv, cu, cv\n"
      "distortion_model: radial-tangential\n"
      "distortion_coefficients: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]\n";
  const CameraCalibration cam = parse_camera_yaml(text, "cam0/sensor.yaml");
  EXPECT_EQ(cam, euroc_calibration().cameras[0]);
}

TEST(DatasetSensorYaml, ErrorsNameFileLineAndKey) {
  const Calibration c = euroc_calibration();
  std::string text = camera_yaml(c.cameras[0]);
  const std::size_t at = text.find("intrinsics:");
  std::string missing = text.substr(0, at) + text.substr(text.find('\n', at) + 1);
  expect_error([&] { parse_camera_yaml(missing, "cam0/sensor.yaml"); }, "cam0/sensor.yaml", 2,
               "missing key 'intrinsics'");
  std::string bad = text;
  bad.replace(bad.find("458.654"), 7, ".nan");
  try {
    parse_camera_yaml(bad, "cam0/sensor.yaml");
    ADD_FAILURE() << "NaN intrinsics accepted";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), "cam0/sensor.yaml");
    EXPECT_GT(e.line(), 1u) << e.what();
    EXPECT_NE(e.message().find("intrinsics[0]"), std::string::npos) << e.what();
  }
  expect_error([] { parse_camera_yaml("a: [1, 2\nb: 3\n", "cam0/sensor.yaml"); },
               "cam0/sensor.yaml", 2, "YAML syntax");
  expect_error(
      [] { parse_camera_yaml(std::string(100, '[') + "1" + std::string(100, ']'), "y.yaml"); },
      "y.yaml", 1, "nesting deeper than 64");
  std::string model = text;
  model.replace(model.find("radial-tangential"), 17, "equidistant");
  expect_error([&] { parse_camera_yaml(model, "cam0/sensor.yaml"); }, "cam0/sensor.yaml", 19,
               "only 'radial-tangential' is supported");
  std::string skew = imu_yaml(c.imu);
  skew.replace(skew.find("data: [1"), 8, "data: [2");
  try {
    parse_imu_yaml(skew, "imu0/sensor.yaml");
    ADD_FAILURE() << "non-orthonormal T_BS accepted";
  } catch (const DatasetError& e) {
    EXPECT_NE(e.message().find("not orthonormal"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace navion::dataset
