#include "navion/eval/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <string_view>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "navion/common/atomic_file.h"

namespace navion::eval {
namespace {

const cv::Scalar kGt(40, 140, 40), kEst(40, 40, 220), kAxis(60, 60, 60), kGrid(225, 225, 225);

double nice_step(double range) {
  if (!(range > 0)) return 1;
  const double raw = range / 6, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

std::string label(double v, double step) {
  char buf[32];
  const int dec = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buf, sizeof(buf), "%.*f", dec, v);
  return buf;
}

// Pixel offset of `v` in [lo, hi] mapped to [0, size], clamped to a few
// panel sizes either side (a non-finite or far-away value would overflow int).
int pixel(double v, double lo, double hi, int size) {
  const double f = (v - lo) / (hi - lo) * size;
  if (!std::isfinite(f)) return f > 0 ? 4 * size : -4 * size;
  return static_cast<int>(std::lround(std::clamp(f, -4.0 * size, 4.0 * size)));
}

// Grid lines at most this many per axis: a step below one ulp of the axis
// values (coordinates near 1e16) cannot loop forever.
constexpr int kMaxTicks = 50;

struct Panel {
  cv::Rect box;
  double x0, x1, y0, y1;
  cv::Point to_px(double x, double y) const {
    return {box.x + pixel(x, x0, x1, box.width), box.y + box.height - pixel(y, y0, y1, box.height)};
  }
  void axes(cv::Mat& img, const std::string& xl, const std::string& yl,
            const std::string& title) const {
    const double sx = nice_step(x1 - x0), sy = nice_step(y1 - y0);
    const double fx = std::ceil(x0 / sx) * sx, fy = std::ceil(y0 / sy) * sy;
    for (int i = 0; i < kMaxTicks && fx + i * sx <= x1 + 1e-12; ++i) {
      const double x = fx + i * sx;
      cv::line(img, to_px(x, y0), to_px(x, y1), kGrid, 1);
      const cv::Point p = to_px(x, y0);
      cv::putText(img, label(x, sx), {p.x - 14, p.y + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kAxis, 1,
                  cv::LINE_AA);
    }
    for (int i = 0; i < kMaxTicks && fy + i * sy <= y1 + 1e-12; ++i) {
      const double y = fy + i * sy;
      cv::line(img, to_px(x0, y), to_px(x1, y), kGrid, 1);
      const cv::Point p = to_px(x0, y);
      cv::putText(img, label(y, sy), {p.x - 52, p.y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kAxis, 1,
                  cv::LINE_AA);
    }
    cv::rectangle(img, box, kAxis, 1);
    cv::putText(img, xl, {box.x + box.width / 2 - 30, box.y + box.height + 42},
                cv::FONT_HERSHEY_SIMPLEX, 0.55, kAxis, 1, cv::LINE_AA);
    cv::putText(img, yl, {box.x - 60, box.y - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kAxis, 1,
                cv::LINE_AA);
    cv::putText(img, title, {box.x, box.y - 32}, cv::FONT_HERSHEY_SIMPLEX, 0.65,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  // Drawn inside the box only (OpenCV clips to the sub-image).
  void polyline(cv::Mat& img, const std::vector<cv::Point2d>& pts, const cv::Scalar& color) const {
    cv::Mat roi = img(box);
    std::vector<cv::Point> px;
    for (const cv::Point2d& p : pts) {
      const cv::Point q = to_px(p.x, p.y);
      px.emplace_back(q.x - box.x, q.y - box.y);
    }
    if (px.size() >= 2) cv::polylines(roi, px, false, color, 2, cv::LINE_AA);
    if (px.size() == 1) cv::circle(roi, px[0], 3, color, cv::FILLED, cv::LINE_AA);
  }
};

// A square panel with equal scales around the points of `fit` (at least
// 0.1 m wide, 10 % margin).
Panel square_panel(const cv::Rect& box, const std::vector<const std::vector<cv::Point2d>*>& fit) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto* v : fit)
    for (const cv::Point2d& p : *v) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y),
      y1 = std::max(y1, p.y);
    }
  if (x0 > x1) x0 = y0 = -1, x1 = y1 = 1;
  const double half = 0.55 * std::max({x1 - x0, y1 - y0, 0.1});
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  return Panel{box, cx - half, cx + half, cy - half, cy + half};
}

void text_lines(cv::Mat& img, const std::vector<std::string>& lines, int x, int y) {
  for (const std::string& l : lines) {
    cv::putText(img, l, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    y += 30;
  }
}

std::string pct_text(double v) {
  char buf[32];
  if (std::isfinite(v))
    std::snprintf(buf, sizeof buf, "%.3f %%", v);
  else
    std::snprintf(buf, sizeof buf, "undefined");
  return buf;
}

void write_png(const std::filesystem::path& png, const cv::Mat& img) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", img, bytes)) throw std::runtime_error("cannot encode " + png.string());
  write_file_atomic(png,
                    std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace

cv::Mat plot_metrics(const Metrics& m, const Trajectory& full_gt) {
  cv::Mat img(820, 1500, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<cv::Point2d> gt_xy, est_xy, err;
  for (const Pose& p : full_gt) gt_xy.emplace_back(p.p.x(), p.p.y());
  for (const Pose& p : m.aligned_est) est_xy.emplace_back(p.p.x(), p.p.y());
  const std::int64_t t0 = m.aligned_est.empty() ? 0 : m.aligned_est.front().t_ns;
  for (std::size_t i = 0; i < m.aligned_est.size(); ++i) {
    err.emplace_back(1e-9 * static_cast<double>(m.aligned_est[i].t_ns - t0),
                     m.position_errors_m[i]);
  }

  // Top view with equal scales on both axes, fitted to the estimate and the
  // ground truth over the same span (the rest of the ground truth is drawn
  // clipped): a short estimate is not a dot in a long flight.
  std::vector<cv::Point2d> matched_xy;
  for (const Pose& p : m.matched_gt) matched_xy.emplace_back(p.p.x(), p.p.y());
  const Panel top = square_panel(cv::Rect(90, 80, 640, 640), {&matched_xy, &est_xy});
  top.axes(img, "x [m]", "y [m]", "Top view (ground truth green, aligned estimate red)");
  top.polyline(img, gt_xy, kGt);
  top.polyline(img, est_xy, kEst);

  double tmax = err.empty() ? 1 : std::max(err.back().x, 1e-3), emax = 1e-6;
  for (const cv::Point2d& p : err) emax = std::max(emax, p.y);
  const Panel ep{cv::Rect(860, 80, 600, 400), 0, tmax, 0, emax * 1.1};
  ep.axes(img, "time [s]", "position error [m]", "Position error after alignment");
  ep.polyline(img, err, kEst);

  std::vector<std::string> lines;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "alignment %s, %zu matched poses", to_string(m.alignment).c_str(),
                m.matched);
  lines.emplace_back(buf);
  if (m.alignment == Alignment::kSim3) {
    std::snprintf(buf, sizeof(buf), "Sim(3) scale %.4f", m.transform.s);
    lines.emplace_back(buf);
  }
  std::snprintf(buf, sizeof(buf), "ATE RMSE %.4f m (mean %.4f, max %.4f)", m.ate_rmse_m,
                m.ate_mean_m, m.ate_max_m);
  lines.emplace_back(buf);
  std::snprintf(buf, sizeof(buf), "path length %.2f m, normalized error %s", m.path_length_m,
                pct_text(m.normalized_error_pct).c_str());
  lines.emplace_back(buf);
  std::snprintf(buf, sizeof(buf), "relative error %s, %.3f deg (10-50%% of path)",
                pct_text(m.rpe_trans_mean_pct).c_str(), m.rpe_rot_mean_deg);
  lines.emplace_back(buf);
  std::snprintf(buf, sizeof(buf), "unaligned drift %.4f m (%s), rotation %.2f deg RMSE",
                m.drift_final_m, pct_text(m.drift_pct).c_str(), m.first_pose_rot_rmse_deg);
  lines.emplace_back(buf);
  for (const std::string& w : m.warnings) lines.push_back("warning: " + w.substr(0, w.find(':')));
  text_lines(img, lines, 860, 560);
  return img;
}

cv::Mat plot_estimate(const Trajectory& est) {
  cv::Mat img(820, 1500, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<cv::Point2d> xy, z;
  const std::int64_t t0 = est.empty() ? 0 : est.front().t_ns;
  for (const Pose& p : est) {
    xy.emplace_back(p.p.x(), p.p.y());
    z.emplace_back(1e-9 * static_cast<double>(p.t_ns - t0), p.p.z());
  }
  const Panel top = square_panel(cv::Rect(90, 80, 640, 640), {&xy});
  top.axes(img, "x [m]", "y [m]", "Top view of the estimate (no ground truth)");
  top.polyline(img, xy, kEst);
  double zlo = 1e300, zhi = -1e300;
  for (const cv::Point2d& p : z) zlo = std::min(zlo, p.y), zhi = std::max(zhi, p.y);
  if (zlo > zhi) zlo = -1, zhi = 1;
  const double pad = 0.05 * std::max(zhi - zlo, 0.1);
  const double tmax = z.empty() ? 1 : std::max(z.back().x, 1e-3);
  const Panel hp{cv::Rect(860, 80, 600, 400), 0, tmax, zlo - pad, zhi + pad};
  hp.axes(img, "time [s]", "z [m]", "Height of the estimate");
  hp.polyline(img, z, kEst);
  double len = 0;
  for (std::size_t i = 1; i < est.size(); ++i) len += (est[i].p - est[i - 1].p).norm();
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%zu poses over %.2f s, path %.2f m", est.size(), tmax, len);
  text_lines(img, {buf, "no ground truth: not evaluated"}, 860, 560);
  return img;
}

void write_plot(const std::filesystem::path& png, const Metrics& m, const Trajectory& full_gt) {
  write_png(png, plot_metrics(m, full_gt));
}

void write_estimate_plot(const std::filesystem::path& png, const Trajectory& est) {
  write_png(png, plot_estimate(est));
}

}  // namespace navion::eval
