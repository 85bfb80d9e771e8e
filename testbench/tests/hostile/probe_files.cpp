#include "probe_files.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

#include "navion/dataset/writer.h"

namespace navion::probe {

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tum(int n, const std::function<std::array<double, 3>(int)>& p, double t0, double dt) {
  std::string out;
  char line[256];
  for (int i = 0; i < n; ++i) {
    const auto x = p(i);
    std::snprintf(line, sizeof line, "%.9f %.17g %.17g %.17g 0 0 0 1\n", t0 + i * dt, x[0], x[1],
                  x[2]);
    out += line;
  }
  return out;
}

namespace {
constexpr std::int64_t kT0 = 1403636579763555584, kFrameNs = 50'000'000, kImuNs = 5'000'000;
constexpr int kFrames = 6, kImuPerFrame = 10;
}  // namespace

SmallSequence::SmallSequence() {
  calibration = euroc_calibration();
  for (auto& c : calibration.cameras) {
    const double sx = 32.0 / c.width, sy = 24.0 / c.height;
    c.intrinsics = {c.intrinsics[0] * sx, c.intrinsics[1] * sy, c.intrinsics[2] * sx,
                    c.intrinsics[3] * sy};
    c.width = 32;
    c.height = 24;
  }
  for (int k = 0; k < kFrames * kImuPerFrame; ++k) {
    ImuSample s;
    s.t_ns = kT0 + k * kImuNs;
    s.gyro = Eigen::Vector3d(0.01, -0.02, 0.03);
    s.accel = Eigen::Vector3d(0.1, 0.2, 9.81);
    imu.push_back(s);
    dataset::GroundTruthState g;
    g.timestamp_ns = s.t_ns;
    g.p_w_b = Eigen::Vector3d(0.01 * k, 0.02 * k, 1.0);
    g.q_w_b = Eigen::Quaterniond::Identity();
    ground_truth.push_back(g);
  }
}

std::filesystem::path SmallSequence::write(const std::filesystem::path& dir) const {
  dataset::SequenceWriter w(dir, calibration);
  for (int k = 0; k < kFrames; ++k) {
    cv::Mat l(24, 32, CV_8UC1), r(24, 32, CV_8UC1);
    cv::randu(l, 0, 255);
    cv::randu(r, 0, 255);
    w.add_frame(kT0 + k * kFrameNs, l, r);
  }
  for (const ImuSample& s : imu) w.add_imu(s);
  for (const auto& g : ground_truth) w.add_ground_truth(g);
  w.close();
  return dir;
}

}  // namespace navion::probe
