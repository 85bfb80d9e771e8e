// In-memory form of a EuRoC ASL sequence: calibration, stereo frames (images loaded
// lazily), IMU samples and ground-truth states. The calibration and IMU sample types
// are the project's common ones (navion/common).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "navion/common/calibration.h"
#include "navion/common/imu_sample.h"
#include "navion/dataset/error.h"

namespace navion::dataset {

// cam0 and cam1 data.csv rows of one time: the stereo pair's image files.
struct StereoFrame {
  std::int64_t timestamp_ns = 0;
  std::array<std::filesystem::path, 2> image_paths;  // cam0, cam1 PNG files

  bool operator==(const StereoFrame&) const = default;
};

// state_groundtruth_estimate0/data.csv row (body frame R = world, S = body).
struct GroundTruthState {
  std::int64_t timestamp_ns = 0;
  Eigen::Vector3d p_w_b = Eigen::Vector3d::Zero();            // p_RS_R [m]
  Eigen::Quaterniond q_w_b = Eigen::Quaterniond::Identity();  // q_RS (w, x, y, z in the file)
  Eigen::Vector3d v_w_b = Eigen::Vector3d::Zero();            // v_RS_R [m/s]
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();        // b_w_RS_S [rad/s]
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();       // b_a_RS_S [m/s^2]

  bool operator==(const GroundTruthState& o) const;
};

// Loads an 8-bit grey image and checks its size; throws DatasetError naming the file.
cv::Mat load_image(const std::filesystem::path& file, int expected_width, int expected_height);

class Sequence {
 public:
  std::filesystem::path root;  // the mav0 folder
  Calibration calibration;
  std::vector<StereoFrame> frames;
  std::vector<ImuSample> imu;
  std::vector<GroundTruthState> ground_truth;  // may be empty or start late
  std::vector<DatasetWarning> warnings;        // quirks survived while reading
  // What the reader skipped, by reason (docs/datasets.md, "Reader policy").
  struct Skipped {
    std::size_t unpaired[2] = {0, 0};  // cam0 / cam1 rows whose timestamp the other lacks
    std::size_t missing_images = 0;    // stereo frames with a listed image missing
    std::size_t truncated_rows = 0;    // cut last rows of CSV files (no final newline)
    std::size_t header_rows = 0;       // header rows without '#'
    std::size_t total() const {
      return unpaired[0] + unpaired[1] + missing_images + truncated_rows + header_rows;
    }
  } skipped;

  // Lazy image access (cam 0 = left, 1 = right); each call reads the PNG.
  cv::Mat image(std::size_t frame, int cam) const;
  cv::Mat left(std::size_t frame) const { return image(frame, 0); }
  cv::Mat right(std::size_t frame) const { return image(frame, 1); }

  // IMU samples with t0 <= t < t1.
  std::span<const ImuSample> imu_between(std::int64_t t0_ns, std::int64_t t1_ns) const;
  // Ground truth linearly interpolated (slerp for rotation); nullopt outside its span.
  std::optional<GroundTruthState> ground_truth_at(std::int64_t t_ns) const;
};

}  // namespace navion::dataset
