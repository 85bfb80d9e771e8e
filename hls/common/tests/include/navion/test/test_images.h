// Deterministic test frames for the kernel tests (OpenCV drawing, fixed seeds).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace navion::test {

// A textured grey frame: smoothed noise at two scales, filled shapes of random
// grey levels (sharp corners), and a gentle illumination gradient.
inline cv::Mat textured_frame(int rows, int cols, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat coarse(rows / 16 + 1, cols / 16 + 1, CV_32F);
  rng.fill(coarse, cv::RNG::UNIFORM, 0.0, 255.0);
  cv::Mat base;
  cv::resize(coarse, base, cv::Size(cols, rows), 0, 0, cv::INTER_CUBIC);
  cv::Mat fine(rows, cols, CV_32F);
  rng.fill(fine, cv::RNG::NORMAL, 0.0, 30.0);
  cv::GaussianBlur(fine, fine, cv::Size(0, 0), 1.2);
  cv::Mat img = 0.6 * base + fine;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      img.at<float>(r, c) += 40.0f * static_cast<float>(c) / cols - 20.0f;
  cv::Mat out;
  img.convertTo(out, CV_8U);  // saturating
  const int shapes = rows * cols / 4000;
  for (int k = 0; k < shapes; ++k) {
    const cv::Point p(rng.uniform(0, cols), rng.uniform(0, rows));
    const int s = rng.uniform(4, 40);
    const cv::Scalar grey(rng.uniform(0, 256));
    switch (rng.uniform(0, 3)) {
      case 0:
        cv::rectangle(out, p, p + cv::Point(s, rng.uniform(4, 40)), grey, cv::FILLED);
        break;
      case 1:
        cv::circle(out, p, s / 2, grey, cv::FILLED);
        break;
      default: {
        const cv::Point tri[3] = {p, p + cv::Point(s, rng.uniform(-s, s)),
                                  p + cv::Point(rng.uniform(-s, s), s)};
        cv::fillConvexPoly(out, tri, 3, grey);
      }
    }
  }
  return out;
}

// Uniform random pixels over the whole 0..255 range.
inline cv::Mat noise_frame(int rows, int cols, std::uint64_t seed) {
  cv::RNG rng(seed);
  cv::Mat out(rows, cols, CV_8U);
  rng.fill(out, cv::RNG::UNIFORM, 0, 256);
  return out;
}

inline std::vector<std::uint8_t> to_vector(const cv::Mat& m) {
  CV_Assert(m.type() == CV_8U && m.isContinuous());
  return std::vector<std::uint8_t>(m.data, m.data + m.total());
}

}  // namespace navion::test
