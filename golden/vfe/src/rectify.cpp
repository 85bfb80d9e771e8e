#include "navion/golden/vfe/rectify.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace navion::golden::vfe {

namespace {

Eigen::Matrix3d rodrigues(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

Eigen::Matrix<double, 3, 4> StereoRectification::P_left() const {
  Eigen::Matrix<double, 3, 4> p = Eigen::Matrix<double, 3, 4>::Zero();
  p.leftCols<3>() = K_left;
  return p;
}

Eigen::Matrix<double, 3, 4> StereoRectification::P_right() const {
  Eigen::Matrix<double, 3, 4> p = Eigen::Matrix<double, 3, 4>::Zero();
  p.leftCols<3>() = K_right;
  p(0, 3) = -K_right(0, 0) * baseline;
  return p;
}

StereoRectification stereo_rectify(const PinholeRadtan& left, const PinholeRadtan& right,
                                   const UrParams& params) {
  const Eigen::Isometry3d T_c1_c0 = right.T_b_c.inverse() * left.T_b_c;
  const Eigen::Matrix3d R = T_c1_c0.rotation();
  const Eigen::Vector3d T = T_c1_c0.translation();

  // Half of the relative rotation for each camera.
  const Eigen::Matrix3d r_r = rodrigues(-0.5 * log_so3(R));
  const Eigen::Vector3d t = r_r * T;
  // Turn both so that t lies along the x axis (horizontal stereo).
  const int idx = std::abs(t.x()) > std::abs(t.y()) ? 0 : 1;
  const double c = t[idx], nt = t.norm();
  Eigen::Vector3d uu = Eigen::Vector3d::Zero();
  uu[idx] = c > 0 ? 1 : -1;
  Eigen::Vector3d ww = t.cross(uu);
  const double nw = ww.norm();
  if (nw > 0) ww *= std::acos(std::abs(c) / nt) / nw;
  const Eigen::Matrix3d wR = rodrigues(ww);

  StereoRectification out;
  out.R_rl_c0 = wR * r_r.transpose();
  out.R_rr_c1 = wR * r_r;
  const Eigen::Vector3d t_rect = out.R_rr_c1 * T;  // right camera offset in rectified coordinates

  double f = params.focal > 0 ? params.focal : 0.5 * (left.fv + right.fv);
  // Principal points: the undistorted, rotated image corners centred.
  Eigen::Vector2d cc[2];
  for (int k = 0; k < 2; ++k) {
    const PinholeRadtan& cam = k == 0 ? left : right;
    const Eigen::Matrix3d& Rk = k == 0 ? out.R_rl_c0 : out.R_rr_c1;
    Eigen::Vector2d avg = Eigen::Vector2d::Zero();
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d px((i % 2) * (cam.width - 1), (i / 2) * (cam.height - 1));
      const Eigen::Vector3d v =
          Rk * cam.pixel_to_normalized(px, params.undistort_iterations).homogeneous();
      avg += f * v.head<2>() / v.z();
    }
    avg /= 4.0;
    cc[k] = Eigen::Vector2d((cam.width - 1) / 2.0, (cam.height - 1) / 2.0) - avg;
  }
  if (params.zero_disparity) {
    cc[0] = cc[1] = 0.5 * (cc[0] + cc[1]);
  } else {
    cc[0].y() = cc[1].y() = 0.5 * (cc[0].y() + cc[1].y());
  }
  const auto set_K = [&] {
    for (int k = 0; k < 2; ++k) {
      Eigen::Matrix3d K;
      K << f, 0, cc[k].x(), 0, f, cc[k].y(), 0, 0, 1;
      (k == 0 ? out.K_left : out.K_right) = K;
    }
  };
  set_K();
  if (params.alpha >= 0 && params.focal <= 0) {
    // Scale f between the largest rectangle of valid pixels (alpha 0) and the
    // bounding box of all source pixels (alpha 1), from the rectified
    // positions of a 9x9 grid of source pixels, as stereoRectify does.
    double s0 = 0, s1 = 1e300;
    for (int k = 0; k < 2; ++k) {
      const PinholeRadtan& cam = k == 0 ? left : right;
      const Eigen::Matrix3d& Rk = k == 0 ? out.R_rl_c0 : out.R_rr_c1;
      const Eigen::Matrix3d& Kk = k == 0 ? out.K_left : out.K_right;
      constexpr int N = 9;
      double ix0 = -1e300, ix1 = 1e300, iy0 = -1e300, iy1 = 1e300;
      double ox0 = 1e300, ox1 = -1e300, oy0 = 1e300, oy1 = -1e300;
      for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
          const Eigen::Vector2d src(static_cast<double>(x) * cam.width / (N - 1),
                                    static_cast<double>(y) * cam.height / (N - 1));
          const Eigen::Vector2d p = rectify_point(cam, Rk, Kk, src, params.undistort_iterations);
          ox0 = std::min(ox0, p.x());
          ox1 = std::max(ox1, p.x());
          oy0 = std::min(oy0, p.y());
          oy1 = std::max(oy1, p.y());
          if (x == 0) ix0 = std::max(ix0, p.x());
          if (x == N - 1) ix1 = std::min(ix1, p.x());
          if (y == 0) iy0 = std::max(iy0, p.y());
          if (y == N - 1) iy1 = std::min(iy1, p.y());
        }
      const double cx = cc[k].x(), cy = cc[k].y();
      const double w1 = cam.width - 1.0 - cx, h1 = cam.height - 1.0 - cy;
      s0 = std::max({s0, cx / (cx - ix0), cy / (cy - iy0), w1 / (ix1 - cx), h1 / (iy1 - cy)});
      s1 = std::min({s1, cx / (cx - ox0), cy / (cy - oy0), w1 / (ox1 - cx), h1 / (oy1 - cy)});
    }
    f *= s0 * (1.0 - params.alpha) + s1 * params.alpha;
    set_K();
  }
  out.baseline = -t_rect[idx];  // the right camera sits at +baseline along rectified x
  if (params.binary32) {
    // As the chip's RECT registers hold it: the rotations, f, the principal
    // points and the baseline rounded to binary32.
    const auto r32 = [](double& x) { x = static_cast<double>(static_cast<float>(x)); };
    for (int k = 0; k < 9; ++k) {
      r32(out.R_rl_c0(k / 3, k % 3));
      r32(out.R_rr_c1(k / 3, k % 3));
    }
    for (Eigen::Matrix3d* K : {&out.K_left, &out.K_right}) {
      r32((*K)(0, 0));
      r32((*K)(1, 1));
      r32((*K)(0, 2));
      r32((*K)(1, 2));
    }
    r32(out.baseline);
  }
  return out;
}

RemapTable make_remap_table(const PinholeRadtan& cam, const Eigen::Matrix3d& R_rect_cam,
                            const Eigen::Matrix3d& K_rect) {
  RemapTable t;
  t.map_x.create(cam.height, cam.width);
  t.map_y.create(cam.height, cam.width);
  // Ray of a rectified pixel in the raw camera: R^T K^-1 (u, v, 1).
  const Eigen::Matrix3d M = R_rect_cam.transpose() * K_rect.inverse();
  for (int v = 0; v < cam.height; ++v) {
    float* mx = t.map_x[v];
    float* my = t.map_y[v];
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3d ray = M * Eigen::Vector3d(u, v, 1.0);
      const Eigen::Vector2d px = cam.normalized_to_pixel(ray.head<2>() / ray.z());
      mx[u] = static_cast<float>(px.x());
      my[u] = static_cast<float>(px.y());
    }
  }
  return t;
}

void remap_bilinear(const cv::Mat& src8, const RemapTable& table, cv::Mat& dst8) {
  CV_Assert(src8.type() == CV_8UC1);
  const int w = src8.cols, h = src8.rows;
  dst8.create(table.map_x.size(), CV_8UC1);
  for (int y = 0; y < dst8.rows; ++y) {
    const float* mx = table.map_x[y];
    const float* my = table.map_y[y];
    std::uint8_t* d = dst8.ptr<std::uint8_t>(y);
    for (int x = 0; x < dst8.cols; ++x) {
      const float sx = mx[x], sy = my[x];
      if (!(sx >= 0.f && sy >= 0.f && sx <= static_cast<float>(w - 1) &&
            sy <= static_cast<float>(h - 1))) {
        d[x] = 0;
        continue;
      }
      const int ix = std::min(static_cast<int>(sx), w - 2),
                iy = std::min(static_cast<int>(sy), h - 2);
      const float a = sx - static_cast<float>(ix), b = sy - static_cast<float>(iy);
      const std::uint8_t* r0 = src8.ptr<std::uint8_t>(iy) + ix;
      const std::uint8_t* r1 = src8.ptr<std::uint8_t>(iy + 1) + ix;
      const float v =
          (1.f - a) * ((1.f - b) * r0[0] + b * r1[0]) + a * ((1.f - b) * r0[1] + b * r1[1]);
      d[x] = static_cast<std::uint8_t>(std::min(255.f, v + 0.5f));
    }
  }
}

Eigen::Vector2d rectify_point(const PinholeRadtan& cam, const Eigen::Matrix3d& R_rect_cam,
                              const Eigen::Matrix3d& K_rect, const Eigen::Vector2d& px,
                              int iterations) {
  const Eigen::Vector3d v =
      K_rect * R_rect_cam * cam.pixel_to_normalized(px, iterations).homogeneous();
  return v.head<2>() / v.z();
}

StereoRectifier::StereoRectifier(const PinholeRadtan& left, const PinholeRadtan& right,
                                 const UrParams& params)
    : left_(left), right_(right), params_(params), rect_(stereo_rectify(left, right, params)) {
  left_table_ = make_remap_table(left_, rect_.R_rl_c0, rect_.K_left);
  right_table_ = make_remap_table(right_, rect_.R_rr_c1, rect_.K_right);
}

void StereoRectifier::rectify(const cv::Mat& left8, const cv::Mat& right8, cv::Mat& left_rect,
                              cv::Mat& right_rect) const {
  remap_bilinear(left8, left_table_, left_rect);
  remap_bilinear(right8, right_table_, right_rect);
}

Eigen::Vector2d StereoRectifier::rectify_left(const Eigen::Vector2d& px) const {
  return rectify_point(left_, rect_.R_rl_c0, rect_.K_left, px, params_.undistort_iterations);
}

Eigen::Vector2d StereoRectifier::rectify_right(const Eigen::Vector2d& px) const {
  return rectify_point(right_, rect_.R_rr_c1, rect_.K_right, px, params_.undistort_iterations);
}

}  // namespace navion::golden::vfe
