// Test images whose motion is known exactly: a smooth random texture (sum of
// blurred noise at several scales, so every pixel has gradient) warped by
// chosen homographies. A canvas point u appears at H u in the frame.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>

namespace navion::golden::vfe::testing {

// Float texture, mean 128, roughly 40 grey levels of contrast. Coarse scales
// are blurred at a reduced resolution and upsampled (cubic): smooth, and fast.
inline cv::Mat1f make_texture(int width, int height, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat1f out(height, width, 128.f);
  for (double sigma : {1.2, 2.5, 5.0, 10.0}) {
    const int f = sigma >= 5.0 ? 4 : 1;
    cv::Mat1f noise((height + f - 1) / f, (width + f - 1) / f);
    rng.fill(noise, cv::RNG::UNIFORM, -1.0, 1.0);
    cv::GaussianBlur(noise, noise, cv::Size(), sigma / f, sigma / f, cv::BORDER_REFLECT);
    if (f > 1) cv::resize(noise, noise, cv::Size(width, height), 0, 0, cv::INTER_CUBIC);
    cv::Scalar mean, std;
    cv::meanStdDev(noise, mean, std);
    out += noise * (20.0 / std[0]);
  }
  return out;
}

// The frame showing `canvas` through H (frame pixel x sees canvas point H^-1 x),
// 8-bit, width x height.
inline cv::Mat render(const cv::Mat1f& canvas, const cv::Matx33d& H, int width, int height) {
  cv::Mat1f f;
  cv::warpPerspective(canvas, f, cv::Mat(H), cv::Size(width, height), cv::INTER_CUBIC,
                      cv::BORDER_REFLECT);
  cv::Mat out;
  f.convertTo(out, CV_8U);
  return out;
}

inline cv::Point2f apply(const cv::Matx33d& H, cv::Point2f p) {
  const cv::Vec3d v = H * cv::Vec3d(p.x, p.y, 1.0);
  return {static_cast<float>(v[0] / v[2]), static_cast<float>(v[1] / v[2])};
}

// Similarity about the image centre (cx, cy): rotation (rad), scale, shift.
inline cv::Matx33d similarity(double angle, double scale, double tx, double ty, double cx,
                              double cy) {
  const double c = std::cos(angle) * scale, s = std::sin(angle) * scale;
  return cv::Matx33d(c, -s, cx - c * cx + s * cy + tx, s, c, cy - s * cx - c * cy + ty, 0, 0, 1);
}

// Grid of points with a margin.
inline std::vector<cv::Point2f> grid_points(int width, int height, int nx, int ny, float margin) {
  std::vector<cv::Point2f> pts;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      pts.emplace_back(
          margin + (static_cast<float>(width) - 2 * margin) * (static_cast<float>(i) + 0.37f) / nx,
          margin +
              (static_cast<float>(height) - 2 * margin) * (static_cast<float>(j) + 0.61f) / ny);
  return pts;
}

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(
      v.size() - 1, static_cast<std::size_t>(std::lround(p * static_cast<double>(v.size() - 1))));
  return v[i];
}

}  // namespace navion::golden::vfe::testing
