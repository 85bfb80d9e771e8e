// EuRoC ASL reader and writer: round trip, quirks of real folders, rejected input.
#include <gtest/gtest.h>

#include <functional>

#include <opencv2/imgcodecs.hpp>

#include "navion/dataset/reader.h"
#include "navion/dataset/writer.h"
#include "navion/synth/random.h"
#include "test_util.h"

namespace navion::dataset {
namespace {

namespace fs = std::filesystem;
using test::ScratchDir;

constexpr std::int64_t kT0 = 1403636579763555584;
constexpr std::int64_t kFrameNs = 50000000, kImuNs = 5000000;

// A small valid sequence (32x24 images) with full-precision random values.
struct Fixture {
  Calibration calib;
  std::vector<cv::Mat> left, right;
  std::vector<std::int64_t> stamps;
  std::vector<ImuSample> imu;
  std::vector<GroundTruthState> gt;

  Fixture(int frames = 6, int imu_per_frame = 10, int gt_offset = 0, int extra_imu = 0) {
    calib = euroc_calibration();
    for (auto& c : calib.cameras) {
      // The intrinsics scaled with the image, so the principal point stays inside.
      const double sx = 32.0 / c.width, sy = 24.0 / c.height;
      c.intrinsics = {c.intrinsics[0] * sx, c.intrinsics[1] * sy, c.intrinsics[2] * sx,
                      c.intrinsics[3] * sy};
      c.width = 32;
      c.height = 24;
    }
    synth::Rng rng(42);
    for (int k = 0; k < frames; ++k) {
      stamps.push_back(kT0 + k * kFrameNs);
      cv::Mat l(24, 32, CV_8UC1), r(24, 32, CV_8UC1);
      for (int i = 0; i < l.rows * l.cols; ++i) {
        l.data[i] = static_cast<std::uint8_t>(rng.next());
        r.data[i] = static_cast<std::uint8_t>(rng.next());
      }
      left.push_back(l);
      right.push_back(r);
    }
    const int n_imu = frames * imu_per_frame + extra_imu;
    for (int k = 0; k < n_imu; ++k) {
      ImuSample s;
      s.t_ns = kT0 + k * kImuNs;
      s.gyro = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
      s.accel = Eigen::Vector3d(rng.normal(), rng.normal(), 9.81 + rng.normal());
      imu.push_back(s);
      if (k >= gt_offset && k < frames * imu_per_frame) {
        GroundTruthState g;
        g.timestamp_ns = s.t_ns;
        g.p_w_b = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
        g.q_w_b = Eigen::Quaterniond(
            Eigen::Vector4d(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized());
        g.v_w_b = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
        g.gyro_bias = 1e-3 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
        g.accel_bias = 1e-2 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
        gt.push_back(g);
      }
    }
  }

  fs::path write(const fs::path& dir) const {
    SequenceWriter w(dir, calib);
    for (std::size_t k = 0; k < stamps.size(); ++k) w.add_frame(stamps[k], left[k], right[k]);
    for (const ImuSample& s : imu) w.add_imu(s);
    for (const GroundTruthState& g : gt) w.add_ground_truth(g);
    w.close();
    return dir / "mav0";
  }
};

bool same_image(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

// Expects read_sequence(dir) to throw a DatasetError whose file ends with `file_suffix`,
// at `line`, with `what` in the message.
void expect_read_error(const fs::path& dir, const std::string& file_suffix, std::size_t line,
                       const std::string& what) {
  try {
    read_sequence(dir);
    ADD_FAILURE() << "read succeeded; expected " << file_suffix << ":" << line << " " << what;
  } catch (const DatasetError& e) {
    EXPECT_TRUE(e.file().size() >= file_suffix.size() &&
                e.file().compare(e.file().size() - file_suffix.size(), file_suffix.size(),
                                 file_suffix) == 0)
        << "file " << e.file() << " does not end with " << file_suffix;
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos)
        << "message: " << e.what() << "\nexpected: " << what;
  }
}

TEST(DatasetReader, RoundTripIsIdentical) {
  ScratchDir dir("roundtrip");
  const Fixture f;
  f.write(dir.path() / "a");
  const Sequence s = read_sequence(dir.path() / "a");
  EXPECT_EQ(s.calibration, f.calib);
  ASSERT_EQ(s.frames.size(), f.stamps.size());
  for (std::size_t k = 0; k < s.frames.size(); ++k) {
    EXPECT_EQ(s.frames[k].timestamp_ns, f.stamps[k]);
    EXPECT_TRUE(same_image(s.left(k), f.left[k])) << "left image " << k;
    EXPECT_TRUE(same_image(s.right(k), f.right[k])) << "right image " << k;
  }
  EXPECT_EQ(s.imu, f.imu);
  EXPECT_EQ(s.ground_truth, f.gt);
  EXPECT_TRUE(s.warnings.empty()) << to_string(s.warnings.front());

  // Writing what was read gives the same files again.
  write_sequence(s, dir.path() / "b");
  for (const char* file : {"cam0/data.csv", "cam1/sensor.yaml", "imu0/data.csv", "imu0/sensor.yaml",
                           "state_groundtruth_estimate0/data.csv"}) {
    EXPECT_EQ(test::read_file(dir.path() / "a/mav0" / file),
              test::read_file(dir.path() / "b/mav0" / file))
        << file;
  }
  const Sequence s2 =
      read_sequence(dir.path() / "b/mav0");  // the mav0 folder itself is accepted too
  EXPECT_EQ(s2.imu, s.imu);
  EXPECT_EQ(s2.ground_truth, s.ground_truth);
  EXPECT_TRUE(same_image(s2.right(3), f.right[3]));
}

TEST(DatasetReader, SurvivesHeaderLinesAndCrlf) {
  ScratchDir dir("crlf");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  for (const char* file : {"cam0/data.csv", "cam1/data.csv", "imu0/data.csv",
                           "state_groundtruth_estimate0/data.csv"}) {
    std::string text = test::read_file(mav0 / file), crlf = "# extra header line\r\n";
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    test::write_file(mav0 / file, crlf);
  }
  const Sequence s = read_sequence(dir.path());
  EXPECT_EQ(s.frames.size(), f.stamps.size());
  EXPECT_EQ(s.imu, f.imu);
  EXPECT_EQ(s.ground_truth, f.gt);
}

TEST(DatasetReader, SkipsListedButMissingImageWithWarning) {
  ScratchDir dir("missing_img");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  fs::remove(mav0 / "cam1/data" / (std::to_string(f.stamps[2]) + ".png"));
  const Sequence s = read_sequence(dir.path());
  ASSERT_EQ(s.frames.size(), f.stamps.size() - 1);
  for (const StereoFrame& fr : s.frames) EXPECT_NE(fr.timestamp_ns, f.stamps[2]);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].file.find("cam1/data.csv"), std::string::npos)
      << to_string(s.warnings[0]);
  EXPECT_EQ(s.warnings[0].line, 4u) << to_string(s.warnings[0]);  // header + third row
  EXPECT_NE(s.warnings[0].message.find("missing"), std::string::npos);
}

TEST(DatasetReader, ImuPastImagesAndLateGroundTruth) {
  ScratchDir dir("late_gt");
  const Fixture f(6, 10, /*gt_offset=*/25, /*extra_imu=*/300);
  f.write(dir.path());
  const Sequence s = read_sequence(dir.path());
  EXPECT_EQ(s.imu.size(), f.imu.size());
  EXPECT_GT(s.imu.back().t_ns, s.frames.back().timestamp_ns + 1000000000);
  ASSERT_EQ(s.ground_truth.size(), f.gt.size());
  EXPECT_EQ(s.ground_truth.front().timestamp_ns, kT0 + 25 * kImuNs);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].message.find("ground truth starts 0.125 s after the first image"),
            std::string::npos)
      << to_string(s.warnings[0]);
  EXPECT_FALSE(s.ground_truth_at(kT0).has_value());
  // Interpolation half-way between two states; exact at a state.
  const auto mid = s.ground_truth_at(f.gt[3].timestamp_ns + kImuNs / 2);
  ASSERT_TRUE(mid.has_value());
  EXPECT_LT((mid->p_w_b - 0.5 * (f.gt[3].p_w_b + f.gt[4].p_w_b)).norm(), 1e-12);
  EXPECT_EQ(*s.ground_truth_at(f.gt[5].timestamp_ns), f.gt[5]);
  EXPECT_EQ(s.imu_between(kT0 + 10 * kImuNs, kT0 + 20 * kImuNs).size(), 10u);
}

TEST(DatasetReader, RejectsMissingFoldersAndFiles) {
  ScratchDir dir("missing");
  const Fixture f;
  expect_read_error(dir.path() / "nope", "nope", 0, "dataset folder does not exist");
  const fs::path mav0 = f.write(dir.path());
  fs::remove(mav0 / "cam1/sensor.yaml");
  expect_read_error(dir.path(), "cam1/sensor.yaml", 0, "missing file");
  f.write(dir.path());
  fs::remove_all(mav0 / "imu0");
  expect_read_error(dir.path(), "imu0", 0, "missing folder");
  f.write(dir.path());
  fs::remove(mav0 / "cam0/data.csv");
  expect_read_error(dir.path(), "cam0/data.csv", 0, "missing file");
  f.write(dir.path());
  ReadOptions strict;
  strict.require_ground_truth = true;
  fs::remove(mav0 / "state_groundtruth_estimate0/data.csv");
  EXPECT_THROW(read_sequence(dir.path(), strict), DatasetError);
  const Sequence s = read_sequence(dir.path());
  EXPECT_TRUE(s.ground_truth.empty());
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].message.find("no ground truth"), std::string::npos);
}

TEST(DatasetReader, RejectsMalformedRows) {
  ScratchDir dir("malformed");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  test::replace_data_line(mav0 / "imu0/data.csv", 7,
                          std::to_string(kT0 + 7 * kImuNs) + ",0.1,0.2,0.3,1,2");
  expect_read_error(dir.path(), "imu0/data.csv", 9, "expected 7 comma-separated fields");
  f.write(dir.path());
  test::replace_data_line(mav0 / "state_groundtruth_estimate0/data.csv", 2,
                          std::to_string(kT0 + 2 * kImuNs) + ",1,2,abc,1,0,0,0,0,0,0,0,0,0,0,0,0");
  expect_read_error(dir.path(), "state_groundtruth_estimate0/data.csv", 4,
                    "'p_RS_R_z' is not a number");
}

TEST(DatasetReader, RejectsNonMonotonicAndDuplicatedTimestamps) {
  ScratchDir dir("order");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  const std::string row5 = test::data_line(mav0 / "imu0/data.csv", 5);
  test::replace_data_line(mav0 / "imu0/data.csv", 6, row5);
  expect_read_error(dir.path(), "imu0/data.csv", 8, "duplicated timestamp");
  f.write(dir.path());
  test::replace_data_line(mav0 / "cam0/data.csv", 3, std::to_string(kT0) + ",x.png");
  expect_read_error(dir.path(), "cam0/data.csv", 5, "non-monotonic timestamp");
}

TEST(DatasetReader, RejectsNanAndInf) {
  ScratchDir dir("nan");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  test::replace_data_line(mav0 / "imu0/data.csv", 3,
                          std::to_string(kT0 + 3 * kImuNs) + ",0,0,inf,0,0,9.8");
  expect_read_error(dir.path(), "imu0/data.csv", 5, "'w_RS_S_z' is not finite");
  f.write(dir.path());
  test::replace_data_line(mav0 / "state_groundtruth_estimate0/data.csv", 0,
                          std::to_string(kT0) + ",nan,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0");
  expect_read_error(dir.path(), "state_groundtruth_estimate0/data.csv", 2,
                    "'p_RS_R_x' is not finite");
}

// Reader policy (docs/datasets.md): a row of one camera whose timestamp the
// other lacks is skipped with a warning naming it, and counted; no common
// timestamp at all is an error.
TEST(DatasetReader, SkipsUnpairedStereoRowsWithWarning) {
  ScratchDir dir("stereo");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  const std::int64_t odd = f.stamps[3] + 1000;
  test::replace_data_line(mav0 / "cam1/data.csv", 3,
                          std::to_string(odd) + "," + std::to_string(f.stamps[3]) + ".png");
  {
    const Sequence s = read_sequence(dir.path());
    ASSERT_EQ(s.frames.size(), f.stamps.size() - 1);
    for (const StereoFrame& fr : s.frames) EXPECT_NE(fr.timestamp_ns, f.stamps[3]);
    EXPECT_EQ(s.skipped.unpaired[0], 1u);
    EXPECT_EQ(s.skipped.unpaired[1], 1u);
    ASSERT_EQ(s.warnings.size(), 2u);
    EXPECT_NE(s.warnings[0].file.find("cam0/data.csv"), std::string::npos);
    EXPECT_EQ(s.warnings[0].line, 5u) << to_string(s.warnings[0]);
    EXPECT_NE(s.warnings[0].message.find("has no partner"), std::string::npos);
    EXPECT_NE(s.warnings[1].file.find("cam1/data.csv"), std::string::npos);
    EXPECT_EQ(s.warnings[1].line, 5u) << to_string(s.warnings[1]);
  }
  // cam1 lists four more rows than cam0 (as a real download did).
  f.write(dir.path());
  std::string cam1 = test::read_file(mav0 / "cam1/data.csv");
  for (int k = 1; k <= 4; ++k)
    cam1 += std::to_string(f.stamps.back() + k * kFrameNs) + "," +
            std::to_string(f.stamps.back() + k * kFrameNs) + ".png\n";
  test::write_file(mav0 / "cam1/data.csv", cam1);
  {
    const Sequence s = read_sequence(dir.path());
    EXPECT_EQ(s.frames.size(), f.stamps.size());
    EXPECT_EQ(s.skipped.unpaired[1], 4u);
    EXPECT_EQ(s.skipped.total(), 4u);
    EXPECT_EQ(s.warnings.size(), 4u);
  }
  // No timestamp in common.
  f.write(dir.path());
  std::string shifted = "#timestamp [ns],filename\n";
  for (std::int64_t t : f.stamps)
    shifted += std::to_string(t + 7) + "," + std::to_string(t) + ".png\n";
  test::write_file(mav0 / "cam1/data.csv", shifted);
  expect_read_error(dir.path(), "cam1/data.csv", 2, "no stereo pair");
}

// A last row cut short (no final newline: an interrupted copy) is skipped
// with a warning in every CSV; the same row in the middle is an error; a
// complete last row without a newline is read.
TEST(DatasetReader, SkipsTruncatedLastRowWithWarning) {
  ScratchDir dir("truncated");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  for (const char* file :
       {"cam0/data.csv", "imu0/data.csv", "state_groundtruth_estimate0/data.csv"}) {
    f.write(dir.path());
    std::string text = test::read_file(mav0 / file);
    text.pop_back();                            // the final newline
    const std::size_t last = text.rfind('\n');  // start of the last row
    const std::string complete = text;
    text.erase(last + 1 + 10);  // the last row cut inside its timestamp
    test::write_file(mav0 / file, text);
    const Sequence s = read_sequence(dir.path());
    EXPECT_EQ(s.skipped.truncated_rows, 1u) << file;
    bool named = false;
    for (const DatasetWarning& w : s.warnings)
      named |= w.file.find(file) != std::string::npos &&
               w.message.find("last row skipped") != std::string::npos;
    EXPECT_TRUE(named) << file << ": no warning names the cut row";
    if (std::string(file) == "imu0/data.csv") EXPECT_EQ(s.imu.size(), f.imu.size() - 1);
    if (std::string(file) == "state_groundtruth_estimate0/data.csv")
      EXPECT_EQ(s.ground_truth.size(), f.gt.size() - 1);
    // The complete row without a final newline is read as any other.
    test::write_file(mav0 / file, complete);
    const Sequence full = read_sequence(dir.path());
    EXPECT_EQ(full.skipped.total(), 0u) << file;
    EXPECT_EQ(full.imu.size(), f.imu.size()) << file;
  }
  // Cut in the middle of the file: still an error naming the line.
  f.write(dir.path());
  test::replace_data_line(mav0 / "imu0/data.csv", 7, std::to_string(kT0 + 7 * kImuNs) + ",0.1,0.");
  expect_read_error(dir.path(), "imu0/data.csv", 9, "expected 7 comma-separated fields");
}

// A header row without '#' ("timestamp,filename") is read as a header, first
// row only; the same text further down is an error.
TEST(DatasetReader, ReadsHeaderWithoutHash) {
  ScratchDir dir("header");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  std::string text = test::read_file(mav0 / "cam0/data.csv");
  text = "timestamp,filename\n" + text.substr(text.find('\n') + 1);
  test::write_file(mav0 / "cam0/data.csv", text);
  const Sequence s = read_sequence(dir.path());
  EXPECT_EQ(s.frames.size(), f.stamps.size());
  EXPECT_EQ(s.skipped.header_rows, 1u);
  f.write(dir.path());
  test::replace_data_line(mav0 / "imu0/data.csv", 4, "timestamp,wx,wy,wz,ax,ay,az");
  expect_read_error(dir.path(), "imu0/data.csv", 6, "field 'timestamp' is not an integer");
}

TEST(DatasetReader, RejectsWrongImageSize) {
  ScratchDir dir("size");
  const Fixture f;
  const fs::path mav0 = f.write(dir.path());
  const fs::path img = mav0 / "cam0/data" / (std::to_string(f.stamps[1]) + ".png");
  cv::imwrite(img.string(), cv::Mat(20, 32, CV_8UC1, cv::Scalar(7)));
  expect_read_error(dir.path(), std::to_string(f.stamps[1]) + ".png", 0,
                    "image is 32x20, sensor.yaml says 32x24");
  // Without the header check, the lazy load reports it.
  ReadOptions lazy;
  lazy.check_image_headers = false;
  const Sequence s = read_sequence(dir.path(), lazy);
  EXPECT_NO_THROW(s.left(0));
  try {
    s.left(1);
    ADD_FAILURE() << "wrong-size image loaded";
  } catch (const DatasetError& e) {
    EXPECT_EQ(e.file(), img.string());
    EXPECT_NE(e.message().find("image is 32x20"), std::string::npos) << e.what();
  }
  cv::imwrite(img.string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_THROW(s.left(1), DatasetError);
}

// Physically implausible calibration and IMU samples beyond the full scale
// are errors naming the file and the key (they used to be accepted and the
// stereo pipeline silently degraded to IMU only).
TEST(DatasetReader, RejectsImplausibleCalibrationAndImuBeyondFullScale) {
  ScratchDir dir("plausible");
  struct Case {
    const char* name;
    std::function<void(Fixture&)> edit;
    const char* file;
    const char* what;
  } cases[] = {
      {"zero baseline", [](Fixture& f) { f.calib.cameras[1].T_B_S = f.calib.cameras[0].T_B_S; },
       "cam1/sensor.yaml", "stereo baseline 0 m"},
      {"focal 1e-300", [](Fixture& f) { f.calib.cameras[0].intrinsics[0] = 1e-300; },
       "cam0/sensor.yaml", "focal length fu"},
      {"focal 1e300", [](Fixture& f) { f.calib.cameras[1].intrinsics[1] = 1e300; },
       "cam1/sensor.yaml", "focal length fv"},
      {"principal point 1e7", [](Fixture& f) { f.calib.cameras[0].intrinsics[2] = 1e7; },
       "cam0/sensor.yaml", "principal point cu"},
      {"camera rate 1e-300", [](Fixture& f) { f.calib.cameras[0].rate_hz = 1e-300; },
       "cam0/sensor.yaml", "'rate_hz'"},
      {"distortion 1e6", [](Fixture& f) { f.calib.cameras[1].distortion[0] = 1e6; },
       "cam1/sensor.yaml", "'distortion_coefficients[0]'"},
      {"translation 1e9 m", [](Fixture& f) { f.calib.cameras[0].T_B_S(0, 3) = 1e9; },
       "cam0/sensor.yaml", "translation"},
      {"imu rate 1e-300", [](Fixture& f) { f.calib.imu.rate_hz = 1e-300; }, "imu0/sensor.yaml",
       "'rate_hz'"},
      {"imu noise 1e300", [](Fixture& f) { f.calib.imu.gyroscope_noise_density = 1e300; },
       "imu0/sensor.yaml", "'gyroscope_noise_density'"},
      {"a_z 1e300", [](Fixture& f) { f.imu[4].accel.z() = 1e300; }, "imu0/data.csv",
       "'a_RS_S_z' 1e+300 m/s^2 is beyond the IMU full scale"},
      {"gyro 100 rad/s", [](Fixture& f) { f.imu[2].gyro.x() = -100; }, "imu0/data.csv",
       "'w_RS_S_x' -100 rad/s is beyond the IMU full scale"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Fixture f;
    c.edit(f);
    fs::remove_all(dir.path());
    f.write(dir.path());
    try {
      read_sequence(dir.path());
      ADD_FAILURE() << c.name << ": accepted";
    } catch (const DatasetError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.file), std::string::npos) << what;
      EXPECT_NE(what.find(c.what), std::string::npos) << what << "\nexpected: " << c.what;
    }
  }
}

}  // namespace
}  // namespace navion::dataset
