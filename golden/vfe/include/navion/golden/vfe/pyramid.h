// Image pyramid for Lucas-Kanade tracking: level 0 is the frame as float
// grey levels, each next level a 5x5 binomial blur ([1 4 6 4 1]/16 both ways)
// sampled at even pixels, (w+1)/2 x (h+1)/2, borders reflected (101). The
// Scharr gradients of every level are kept as well (they are needed for the
// frame that becomes the previous one).
#pragma once

#include <opencv2/core.hpp>

#include <vector>

namespace navion::golden::vfe {

struct PyramidLevel {
  cv::Mat1f image;   // grey levels 0..255
  cv::Mat1f grad_x;  // d image / dx, grey levels per pixel (Scharr 3-10-3 / 32)
  cv::Mat1f grad_y;  // d image / dy
};

class ImagePyramid {
 public:
  // Builds `levels` levels from an 8-bit grey frame. Buffers are reused when
  // the frame size does not change. With `smooth_level0`, level 0 is the
  // frame through a 3x3 binomial ([1 2 1]/4 both ways, border replicated)
  // while the coarse levels are built from the frame itself: the model of the
  // fixed-point tracker, which tracks level 0 of a compressed frame buffer
  // through that smoothing (hls lk_track_solve.h).
  void build(const cv::Mat& grey8, int levels, bool smooth_level0 = false);

  int levels() const { return count_; }
  const PyramidLevel& level(int i) const { return levels_[static_cast<std::size_t>(i)]; }
  bool empty() const { return count_ == 0; }

 private:
  std::vector<PyramidLevel> levels_;
  cv::Mat1f scratch_;
  cv::Mat1f frame_;  // the unsmoothed level 0 (smooth_level0)
  int count_ = 0;
};

// One pyramid step: 5x5 binomial blur then decimation by 2.
void pyramid_down(const cv::Mat1f& src, cv::Mat1f& dst, cv::Mat1f& scratch);

// Scharr gradients divided by 32, borders reflected (101).
void scharr_gradients(const cv::Mat1f& src, cv::Mat1f& gx, cv::Mat1f& gy);

}  // namespace navion::golden::vfe
