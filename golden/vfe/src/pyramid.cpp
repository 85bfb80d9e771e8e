#include "navion/golden/vfe/pyramid.h"

#include <cassert>

#include <opencv2/imgproc.hpp>

namespace navion::golden::vfe {

namespace {

inline int reflect101(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
  return i;
}

}  // namespace

void pyramid_down(const cv::Mat1f& src, cv::Mat1f& dst, cv::Mat1f& scratch) {
  const int w = src.cols, h = src.rows;
  const int w2 = (w + 1) / 2, h2 = (h + 1) / 2;
  // Horizontal pass at even columns: scratch is h x w2.
  scratch.create(h, w2);
  for (int y = 0; y < h; ++y) {
    const float* s = src[y];
    float* d = scratch[y];
    for (int x = 0; x < w2; ++x) {
      const int c = 2 * x;
      float v;
      if (c >= 2 && c + 2 < w) {
        v = s[c - 2] + 4.f * s[c - 1] + 6.f * s[c] + 4.f * s[c + 1] + s[c + 2];
      } else {
        v = s[reflect101(c - 2, w)] + 4.f * s[reflect101(c - 1, w)] + 6.f * s[c] +
            4.f * s[reflect101(c + 1, w)] + s[reflect101(c + 2, w)];
      }
      d[x] = v;
    }
  }
  // Vertical pass at even rows.
  dst.create(h2, w2);
  for (int y = 0; y < h2; ++y) {
    const int r = 2 * y;
    const float* a = scratch[reflect101(r - 2, h)];
    const float* b = scratch[reflect101(r - 1, h)];
    const float* c = scratch[r];
    const float* d = scratch[reflect101(r + 1, h)];
    const float* e = scratch[reflect101(r + 2, h)];
    float* o = dst[y];
    for (int x = 0; x < w2; ++x)
      o[x] = (a[x] + 4.f * b[x] + 6.f * c[x] + 4.f * d[x] + e[x]) * (1.f / 256.f);
  }
}

void scharr_gradients(const cv::Mat1f& src, cv::Mat1f& gx, cv::Mat1f& gy) {
  const int w = src.cols, h = src.rows;
  gx.create(h, w);
  gy.create(h, w);
  constexpr float k = 1.f / 32.f;
  for (int y = 0; y < h; ++y) {
    const float* up = src[reflect101(y - 1, h)];
    const float* mid = src[y];
    const float* dn = src[reflect101(y + 1, h)];
    float* ox = gx[y];
    float* oy = gy[y];
    const auto at = [&](int x) { return reflect101(x, w); };
    // Edges with reflected columns, the interior without index checks.
    for (int x : {0, w - 1}) {
      const int l = at(x - 1), r = at(x + 1);
      ox[x] = (3.f * (up[r] - up[l]) + 10.f * (mid[r] - mid[l]) + 3.f * (dn[r] - dn[l])) * k;
      oy[x] = (3.f * (dn[l] - up[l]) + 10.f * (dn[x] - up[x]) + 3.f * (dn[r] - up[r])) * k;
    }
    for (int x = 1; x + 1 < w; ++x) {
      ox[x] = (3.f * (up[x + 1] - up[x - 1]) + 10.f * (mid[x + 1] - mid[x - 1]) +
               3.f * (dn[x + 1] - dn[x - 1])) *
              k;
      oy[x] =
          (3.f * (dn[x - 1] - up[x - 1]) + 10.f * (dn[x] - up[x]) + 3.f * (dn[x + 1] - up[x + 1])) *
          k;
    }
  }
}

void ImagePyramid::build(const cv::Mat& grey8, int levels, bool smooth_level0) {
  assert(grey8.type() == CV_8UC1 && levels >= 1);
  if (static_cast<int>(levels_.size()) < levels) levels_.resize(static_cast<std::size_t>(levels));
  count_ = levels;
  if (smooth_level0) {
    grey8.convertTo(frame_, CV_32F);
    const cv::Mat1f k = (cv::Mat1f(3, 1) << 0.25f, 0.5f, 0.25f);
    cv::sepFilter2D(frame_, levels_[0].image, CV_32F, k, k, cv::Point(-1, -1), 0,
                    cv::BORDER_REPLICATE);
  } else {
    grey8.convertTo(levels_[0].image, CV_32F);
  }
  for (int i = 0; i < levels; ++i) {
    PyramidLevel& l = levels_[static_cast<std::size_t>(i)];
    if (i > 0) {
      const cv::Mat1f& src =
          i == 1 && smooth_level0 ? frame_ : levels_[static_cast<std::size_t>(i - 1)].image;
      pyramid_down(src, l.image, scratch_);
    }
    scharr_gradients(l.image, l.grad_x, l.grad_y);
  }
}

}  // namespace navion::golden::vfe
