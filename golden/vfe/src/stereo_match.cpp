#include "navion/golden/vfe/stereo_match.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace navion::golden::vfe {

const char* to_string(StereoStatus s) {
  switch (s) {
    case StereoStatus::kValid:
      return "valid";
    case StereoStatus::kOutOfImage:
      return "out of image";
    case StereoStatus::kLowTexture:
      return "low texture";
    case StereoStatus::kNoMatch:
      return "no match";
    case StereoStatus::kTooFar:
      return "too far (zero disparity)";
    case StereoStatus::kTooNear:
      return "too near";
    case StereoStatus::kNoRightImage:
      return "no right image";
  }
  return "?";
}

bool StereoMatcher::ssd_curve(const cv::Mat& left, const cv::Mat& right, int xi, int yi,
                              std::vector<std::int32_t>& ssd, int& x_first, int& n) const {
  const int htc = params_.template_cols / 2, htr = params_.template_rows / 2;
  const int extra = (params_.search_rows - params_.template_rows) / 2;
  const int max_disp = params_.search_cols - params_.template_cols;
  if (xi - htc < 0 || xi + htc >= left.cols || yi - htr < 0 || yi + htr >= left.rows) return false;
  x_first = std::max(htc, xi - max_disp);
  const int x_last = std::min(xi, right.cols - 1 - htc);
  n = x_last - x_first + 1;
  if (n <= 0 || yi - htr - extra < 0 || yi + htr + extra >= right.rows) return false;
  const int rows = 2 * extra + 1;
  ssd.assign(static_cast<std::size_t>(rows) * n, 0);
  for (int o = 0; o < rows; ++o) {
    std::int32_t* out = ssd.data() + o * n;
    for (int r = -htr; r <= htr; ++r) {
      const std::uint8_t* t = left.ptr<std::uint8_t>(yi + r) + xi - htc;
      const std::uint8_t* s = right.ptr<std::uint8_t>(yi + r + o - extra) + x_first - htc;
      for (int k = 0; k < n; ++k) {
        std::int32_t acc = 0;
        for (int c = 0; c < params_.template_cols; ++c) {
          const std::int32_t d =
              static_cast<std::int32_t>(t[c]) - static_cast<std::int32_t>(s[k + c]);
          acc += d * d;
        }
        out[k] += acc;
      }
    }
  }
  return true;
}

StereoPoint StereoMatcher::match(const cv::Mat& left, const cv::Mat& right,
                                 const Eigen::Vector2d& left_px) const {
  StereoPoint out;
  out.left_rect = left_px;
  if (right.empty()) return out;  // kNoRightImage
  const int xi = static_cast<int>(std::lround(left_px.x())),
            yi = static_cast<int>(std::lround(left_px.y()));
  int x_first = 0, n = 0;
  if (!ssd_curve(left, right, xi, yi, scratch_, x_first, n)) {
    out.status = StereoStatus::kOutOfImage;
    return out;
  }
  // Template contrast.
  const int htc = params_.template_cols / 2, htr = params_.template_rows / 2;
  const double area = static_cast<double>(params_.template_cols * params_.template_rows);
  double sum = 0, sum2 = 0;
  for (int r = -htr; r <= htr; ++r) {
    const std::uint8_t* t = left.ptr<std::uint8_t>(yi + r) + xi - htc;
    for (int c = 0; c < params_.template_cols; ++c) {
      sum += t[c];
      sum2 += static_cast<double>(t[c]) * t[c];
    }
  }
  const double var = std::max(0.0, sum2 / area - (sum / area) * (sum / area));
  if (std::sqrt(var) < params_.min_template_std) {
    out.status = StereoStatus::kLowTexture;
    return out;
  }
  // Best position; of equal minima the first in scan order (largest disparity).
  const int rows = static_cast<int>(scratch_.size()) / n;
  int best_o = 0, best_k = 0;
  std::int32_t best = std::numeric_limits<std::int32_t>::max();
  for (int o = 0; o < rows; ++o)
    for (int k = 0; k < n; ++k)
      if (scratch_[static_cast<std::size_t>(o) * n + k] < best) {
        best = scratch_[static_cast<std::size_t>(o) * n + k];
        best_o = o;
        best_k = k;
      }
  out.mean_ssd = best / area;
  if (out.mean_ssd > params_.max_mean_ssd) {
    out.status = StereoStatus::kNoMatch;
    return out;
  }
  double offset = 0;
  if (params_.subpixel && best_k > 0 && best_k + 1 < n) {
    const double sm = scratch_[static_cast<std::size_t>(best_o) * n + best_k - 1];
    const double s0 = best;
    const double sp = scratch_[static_cast<std::size_t>(best_o) * n + best_k + 1];
    const double den = sm - 2.0 * s0 + sp;
    if (den > 0) offset = std::clamp(0.5 * (sm - sp) / den, -0.5, 0.5);
  }
  const double x_right = x_first + best_k + offset;
  out.disparity = xi - x_right;
  const int extra = (params_.search_rows - params_.template_rows) / 2;
  out.right_rect = Eigen::Vector2d(left_px.x() - out.disparity, left_px.y() + (best_o - extra));
  if (out.disparity <= 0) {
    out.status = StereoStatus::kTooFar;
    return out;
  }
  const double f = rect_.focal();
  out.depth = f * rect_.baseline / out.disparity;
  if (out.depth > params_.max_depth) {
    out.status = StereoStatus::kTooFar;
    return out;
  }
  if (out.depth < params_.min_depth) {
    out.status = StereoStatus::kTooNear;
    return out;
  }
  const Eigen::Vector3d p_rect((left_px.x() - rect_.K_left(0, 2)) * out.depth / f,
                               (left_px.y() - rect_.K_left(1, 2)) * out.depth / f, out.depth);
  out.p_c0 = rect_.R_rl_c0.transpose() * p_rect;
  out.status = StereoStatus::kValid;
  return out;
}

}  // namespace navion::golden::vfe

namespace navion::golden::vfe {

StereoPoint StereoMatcher::point_from_disparity(const Eigen::Vector2d& left_px, double disparity,
                                                int row_shift, StereoStatus status) const {
  StereoPoint out;
  out.left_rect = left_px;
  out.status = status;
  if (status != StereoStatus::kValid && status != StereoStatus::kTooFar &&
      status != StereoStatus::kTooNear)
    return out;
  out.disparity = disparity;
  out.right_rect = Eigen::Vector2d(left_px.x() - disparity, left_px.y() + row_shift);
  if (status != StereoStatus::kValid || disparity <= 0) return out;
  const double f = rect_.focal();
  out.depth = f * rect_.baseline / disparity;
  const Eigen::Vector3d p_rect((left_px.x() - rect_.K_left(0, 2)) * out.depth / f,
                               (left_px.y() - rect_.K_left(1, 2)) * out.depth / f, out.depth);
  out.p_c0 = rect_.R_rl_c0.transpose() * p_rect;
  return out;
}

}  // namespace navion::golden::vfe
