#include "navion/golden/vfe/lk_tracker.h"

#include <array>
#include <cassert>
#include <cmath>

namespace navion::golden::vfe {

const char* to_string(TrackStatus s) {
  switch (s) {
    case TrackStatus::kTracked:
      return "tracked";
    case TrackStatus::kOutOfBounds:
      return "out of bounds";
    case TrackStatus::kLowTexture:
      return "low texture";
    case TrackStatus::kMismatch:
      return "mismatch";
  }
  return "?";
}

namespace {

constexpr int kMaxWindow = 31;  // FtParams::check bounds the window to this
constexpr int kMaxArea = kMaxWindow * kMaxWindow;

// Integer part of a position, clamped to +-2^30 (a point predicted from a
// huge or tiny focal length lies far outside any image; the cast of a float
// beyond int is undefined). NaN maps outside the image too.
inline int to_index(float f) {
  constexpr float kFar = 1073741824.f;
  if (!(f > -kFar)) return -static_cast<int>(kFar);
  return f < kFar ? static_cast<int>(f) : static_cast<int>(kFar);
}

// Bilinear weights of a position whose integer part is (ix, iy).
struct Bilinear {
  int ix, iy;
  float w00, w01, w10, w11;
  Bilinear(float x, float y) {
    const float fx = std::floor(x), fy = std::floor(y);
    ix = to_index(fx);
    iy = to_index(fy);
    const float a = x - fx, b = y - fy;
    w00 = (1.f - a) * (1.f - b);
    w01 = a * (1.f - b);
    w10 = (1.f - a) * b;
    w11 = a * b;
  }
  // The window of side `win` with top-left (ix, iy) plus the bilinear
  // neighbour column/row lies inside a cols x rows image.
  bool inside(int win, int cols, int rows) const {
    return ix >= 0 && iy >= 0 && ix + win < cols && iy + win < rows;
  }
  float at(const cv::Mat1f& m, int r, int c) const {
    const float* p0 = m[iy + r] + ix + c;
    const float* p1 = m[iy + r + 1] + ix + c;
    return w00 * p0[0] + w01 * p0[1] + w10 * p1[0] + w11 * p1[1];
  }
};

}  // namespace

void LkTracker::track(const ImagePyramid& prev, const ImagePyramid& next,
                      std::span<const cv::Point2f> prev_pts, std::span<cv::Point2f> next_pts,
                      std::span<TrackInfo> info) const {
  assert(prev_pts.size() == next_pts.size() && info.size() == prev_pts.size());
  assert(prev.levels() >= params_.levels && next.levels() >= params_.levels);
  const int win = params_.window;
  const int half = (win - 1) / 2;
  const int area = win * win;
  const float eps2 = static_cast<float>(params_.epsilon * params_.epsilon);
  const int top = params_.levels - 1;

  std::array<float, kMaxArea> tmpl, tgx, tgy;

  for (std::size_t k = 0; k < prev_pts.size(); ++k) {
    TrackInfo& out = info[k];
    out = TrackInfo{};
    const float top_scale = 1.f / static_cast<float>(1 << top);
    cv::Point2f q = next_pts[k] * top_scale;  // estimate at the current level
    for (int level = top; level >= 0; --level) {
      if (level != top) q *= 2.f;
      const float scale = 1.f / static_cast<float>(1 << level);
      const PyramidLevel& P = prev.level(level);
      const cv::Mat1f& J = next.level(level).image;
      const cv::Point2f p = prev_pts[k] * scale;

      // Template window, its gradients and G, once per level.
      const Bilinear bp(p.x - static_cast<float>(half), p.y - static_cast<float>(half));
      if (!bp.inside(win, P.image.cols, P.image.rows)) {
        if (level == 0) out.status = TrackStatus::kOutOfBounds;
        continue;
      }
      float gxx = 0.f, gxy = 0.f, gyy = 0.f;
      for (int r = 0, i = 0; r < win; ++r) {
        for (int c = 0; c < win; ++c, ++i) {
          tmpl[i] = bp.at(P.image, r, c);
          const float dx = bp.at(P.grad_x, r, c);
          const float dy = bp.at(P.grad_y, r, c);
          tgx[i] = dx;
          tgy[i] = dy;
          gxx += dx * dx;
          gxy += dx * dy;
          gyy += dy * dy;
        }
      }
      const float det = gxx * gyy - gxy * gxy;
      const float min_eig = (gxx + gyy - std::sqrt((gxx - gyy) * (gxx - gyy) + 4.f * gxy * gxy)) /
                            (2.f * static_cast<float>(area));
      if (level == 0) out.min_eigen = min_eig;
      if (min_eig < static_cast<float>(params_.min_eigen) || det < 1e-12f) {
        if (level == 0) out.status = TrackStatus::kLowTexture;
        continue;
      }
      const float inv_det = 1.f / det;

      cv::Point2f prev_step(0.f, 0.f);
      int it = 0;
      for (; it < params_.max_iterations; ++it) {
        const Bilinear bq(q.x - static_cast<float>(half), q.y - static_cast<float>(half));
        if (!bq.inside(win, J.cols, J.rows)) {
          if (level == 0) out.status = TrackStatus::kOutOfBounds;
          break;
        }
        float bx = 0.f, by = 0.f;
        for (int r = 0, i = 0; r < win; ++r) {
          const float* j0 = J[bq.iy + r] + bq.ix;
          const float* j1 = J[bq.iy + r + 1] + bq.ix;
          for (int c = 0; c < win; ++c, ++i) {
            const float jv =
                bq.w00 * j0[c] + bq.w01 * j0[c + 1] + bq.w10 * j1[c] + bq.w11 * j1[c + 1];
            const float diff = tmpl[i] - jv;
            bx += diff * tgx[i];
            by += diff * tgy[i];
          }
        }
        const cv::Point2f step((gyy * bx - gxy * by) * inv_det, (gxx * by - gxy * bx) * inv_det);
        q += step;
        if (step.x * step.x + step.y * step.y <= eps2) {
          ++it;
          break;
        }
        // A step that undoes the previous one: settle in the middle.
        if (it > 0 && std::abs(step.x + prev_step.x) < 0.01f &&
            std::abs(step.y + prev_step.y) < 0.01f) {
          q -= step * 0.5f;
          ++it;
          break;
        }
        prev_step = step;
      }
      if (level == 0) {
        out.iterations = it;
        // Photometric check at the final position.
        const Bilinear bq(q.x - static_cast<float>(half), q.y - static_cast<float>(half));
        if (out.status == TrackStatus::kTracked && bq.inside(win, J.cols, J.rows)) {
          float sad = 0.f;
          for (int r = 0, i = 0; r < win; ++r)
            for (int c = 0; c < win; ++c, ++i) sad += std::abs(tmpl[i] - bq.at(J, r, c));
          out.residual = sad / static_cast<float>(area);
          if (params_.max_residual > 0 && out.residual > static_cast<float>(params_.max_residual))
            out.status = TrackStatus::kMismatch;
        } else if (out.status == TrackStatus::kTracked) {
          out.status = TrackStatus::kOutOfBounds;
        }
      }
    }
    next_pts[k] = q;
  }
}

void predict_from_rotation(const PinholeRadtan& cam, const Eigen::Matrix3d& R_curr_prev,
                           std::span<const cv::Point2f> prev_pts,
                           std::span<cv::Point2f> predicted) {
  assert(prev_pts.size() == predicted.size());
  for (std::size_t k = 0; k < prev_pts.size(); ++k) {
    const Eigen::Vector3d f = cam.pixel_to_normalized({prev_pts[k].x, prev_pts[k].y}).homogeneous();
    const Eigen::Vector3d g = R_curr_prev * f;
    if (g.z() <= 1e-6) {  // rotated behind the camera: keep the old position
      predicted[k] = prev_pts[k];
      continue;
    }
    const Eigen::Vector2d px = cam.project(g);
    predicted[k] = cv::Point2f(static_cast<float>(px.x()), static_cast<float>(px.y()));
  }
}

}  // namespace navion::golden::vfe
