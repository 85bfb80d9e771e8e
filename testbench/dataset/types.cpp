#include "navion/dataset/types.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>

namespace navion::dataset {

bool GroundTruthState::operator==(const GroundTruthState& o) const {
  return timestamp_ns == o.timestamp_ns && p_w_b == o.p_w_b && q_w_b.coeffs() == o.q_w_b.coeffs() &&
         v_w_b == o.v_w_b && gyro_bias == o.gyro_bias && accel_bias == o.accel_bias;
}

cv::Mat load_image(const std::filesystem::path& file, int expected_width, int expected_height) {
  cv::Mat img = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (img.empty()) throw DatasetError(file.string(), 0, "cannot read image");
  if (img.type() != CV_8UC1) {
    throw DatasetError(file.string(), 0,
                       "image is not 8-bit grey (" + std::to_string(img.channels()) +
                           " channels, depth " + std::to_string(img.depth()) + ")");
  }
  if (img.cols != expected_width || img.rows != expected_height) {
    throw DatasetError(file.string(), 0,
                       "image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                           ", calibration says " + std::to_string(expected_width) + "x" +
                           std::to_string(expected_height));
  }
  return img;
}

cv::Mat Sequence::image(std::size_t frame, int cam) const {
  if (frame >= frames.size() || cam < 0 || cam > 1) {
    throw std::out_of_range("Sequence::image: frame " + std::to_string(frame) + " cam " +
                            std::to_string(cam));
  }
  const CameraCalibration& c = calibration.cameras[static_cast<std::size_t>(cam)];
  return load_image(frames[frame].image_paths[static_cast<std::size_t>(cam)], c.width, c.height);
}

std::span<const ImuSample> Sequence::imu_between(std::int64_t t0_ns, std::int64_t t1_ns) const {
  auto by_time = [](const ImuSample& s, std::int64_t t) { return s.t_ns < t; };
  auto b = std::lower_bound(imu.begin(), imu.end(), t0_ns, by_time);
  auto e = std::lower_bound(b, imu.end(), t1_ns, by_time);
  return {b, e};
}

std::optional<GroundTruthState> Sequence::ground_truth_at(std::int64_t t_ns) const {
  if (ground_truth.empty() || t_ns < ground_truth.front().timestamp_ns ||
      t_ns > ground_truth.back().timestamp_ns) {
    return std::nullopt;
  }
  auto it = std::lower_bound(
      ground_truth.begin(), ground_truth.end(), t_ns,
      [](const GroundTruthState& s, std::int64_t t) { return s.timestamp_ns < t; });
  if (it->timestamp_ns == t_ns) return *it;
  const GroundTruthState& b = *it;
  const GroundTruthState& a = *(it - 1);
  const double f = static_cast<double>(t_ns - a.timestamp_ns) /
                   static_cast<double>(b.timestamp_ns - a.timestamp_ns);
  GroundTruthState s;
  s.timestamp_ns = t_ns;
  s.p_w_b = a.p_w_b + f * (b.p_w_b - a.p_w_b);
  s.q_w_b = a.q_w_b.normalized().slerp(f, b.q_w_b.normalized());
  s.v_w_b = a.v_w_b + f * (b.v_w_b - a.v_w_b);
  s.gyro_bias = a.gyro_bias + f * (b.gyro_bias - a.gyro_bias);
  s.accel_bias = a.accel_bias + f * (b.accel_bias - a.accel_bias);
  return s;
}

}  // namespace navion::dataset
