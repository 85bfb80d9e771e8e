#include "navion/synth/spline_trajectory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "navion/common/time.h"

namespace navion::synth {
namespace {

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  if (q.w() < 0) q.coeffs() *= -1.0;
  const double n = q.vec().norm();
  if (n < 1e-12) return 2.0 * q.vec() / q.w();
  return 2.0 * std::atan2(n, q.w()) / n * q.vec();
}

Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double theta = w.norm();
  if (theta < 1e-12) {
    Eigen::Matrix3d W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    return Eigen::Matrix3d::Identity() + W;
  }
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

// Cumulative cubic B-spline basis B~_1..3 and their first two derivatives in u.
struct Basis {
  double b[3], d1[3], d2[3];
  explicit Basis(double u) {
    const double u2 = u * u, u3 = u2 * u;
    b[0] = (5 + 3 * u - 3 * u2 + u3) / 6;
    b[1] = (1 + 3 * u + 3 * u2 - 2 * u3) / 6;
    b[2] = u3 / 6;
    d1[0] = (3 - 6 * u + 3 * u2) / 6;
    d1[1] = (3 + 6 * u - 6 * u2) / 6;
    d1[2] = 3 * u2 / 6;
    d2[0] = (-6 + 6 * u) / 6;
    d2[1] = (6 - 12 * u) / 6;
    d2[2] = u;
  }
};

std::string where(const std::string& source, std::size_t k, std::int64_t t_ns) {
  std::ostringstream os;
  os << source << ": pose " << k + 1 << " (t = " << format_seconds(t_ns) << " s)";
  return os.str();
}

}  // namespace

std::size_t SplineTrajectory::first_at(const Trajectory& poses, double t) const {
  const auto it = std::lower_bound(poses.begin(), poses.end(), t, [&](const Pose& p, double x) {
    return static_cast<double>(p.t_ns - start_ns_) * 1e-9 < x;
  });
  return static_cast<std::size_t>(it - poses.begin());
}

SplineTrajectory::SplineTrajectory(const Trajectory& poses, const std::string& source,
                                   const SplineOptions& options)
    : options_(options) {
  if (poses.size() < 2)
    throw std::invalid_argument(source + ": " + std::to_string(poses.size()) +
                                " pose(s); a trajectory needs at least two");
  if (!(options.knot_s > 0) || !(options.smoothing_s >= 0) || !(options.max_gap_s > 0))
    throw std::invalid_argument(source + ": knot spacing, smoothing or gap out of range");
  start_ns_ = poses.front().t_ns;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const std::int64_t dt = poses[k].t_ns - poses[k - 1].t_ns;
    if (dt <= 0)
      throw std::invalid_argument(where(source, k, poses[k].t_ns) + ": timestamps must increase");
    if (static_cast<double>(dt) * 1e-9 > options.max_gap_s) {
      std::ostringstream os;
      os << where(source, k, poses[k].t_ns) << ": gap of " << static_cast<double>(dt) * 1e-9
         << " s after the previous pose (at most " << options.max_gap_s << " s)";
      throw std::invalid_argument(os.str());
    }
  }
  duration_ = static_cast<double>(poses.back().t_ns - start_ns_) * 1e-9;
  segments_ = static_cast<int>(std::ceil(duration_ / options.knot_s - 1e-9));
  margin_ = std::max(2 * options.knot_s, 3 * options.smoothing_s);
  if (segments_ < 2 || duration_ <= 2 * margin_ + options.knot_s) {
    std::ostringstream os;
    os << source << ": the poses span " << duration_ << " s, less than two knots and the "
       << margin_ << " s margins at each end (" << 2 * margin_ + options.knot_s << " s)";
    throw std::invalid_argument(os.str());
  }

  // Knot values y_j, j = -1 .. segments + 1 (index j + 1).
  const int m = segments_ + 3;
  std::vector<Eigen::Vector3d> yp(static_cast<std::size_t>(m));
  std::vector<Eigen::Matrix3d> yr(static_cast<std::size_t>(m));
  for (int j = -1; j <= segments_ + 1; ++j) {
    const double t = j * options.knot_s;
    yp[static_cast<std::size_t>(j + 1)] = knot_position(poses, t);
    yr[static_cast<std::size_t>(j + 1)] = knot_rotation(poses, t);
  }
  // Control points through the knot values (Jacobi on the (1 4 1) / 6 system; the
  // end rows use c_{-2} = c_{-1} and c_{n+2} = c_{n+1}).
  cp_ = yp;
  cr_ = yr;
  double worst = 0;
  for (int it = 0; it < 400; ++it) {
    worst = 0;
    std::vector<Eigen::Vector3d> np = cp_;
    std::vector<Eigen::Matrix3d> nr = cr_;
    for (int j = 0; j < m; ++j) {
      const auto sj = static_cast<std::size_t>(j);
      const Eigen::Vector3d dp = 1.5 * (yp[sj] - position_at_knot(j));
      const Eigen::Vector3d dr = 1.5 * log_so3(rotation_at_knot(j).transpose() * yr[sj]);
      np[sj] += dp;
      nr[sj] = cr_[sj] * exp_so3(dr);
      worst = std::max({worst, dp.norm(), dr.norm()});
    }
    cp_.swap(np);
    cr_.swap(nr);
    if (worst < 1e-12) break;
  }
  if (!(worst < 1e-9)) {
    std::ostringstream os;
    os << source << ": the spline through the poses does not converge (residual " << worst
       << "); the rotation changes too fast between knots";
    throw std::invalid_argument(os.str());
  }
  lo_ = hi_ = spline_at(margin_).p_w_b;
  for (double t = margin_; t <= duration_ - margin_; t += 0.01) {
    const Eigen::Vector3d p = spline_at(t).p_w_b;
    lo_ = lo_.cwiseMin(p);
    hi_ = hi_.cwiseMax(p);
  }
}

Eigen::Vector3d SplineTrajectory::knot_position(const Trajectory& poses, double t_knot) const {
  const auto tau = [&](std::size_t k) {
    return static_cast<double>(poses[k].t_ns - start_ns_) * 1e-9;
  };
  // Knots beyond the poses' span extrapolate the fit at the span's end linearly.
  const double t = std::clamp(t_knot, 0.0, duration_), ext = t_knot - t;
  const double s = options_.smoothing_s;
  if (s > 0) {
    double S0 = 0, S1 = 0, S2 = 0;
    Eigen::Vector3d Y0 = Eigen::Vector3d::Zero(), Y1 = Eigen::Vector3d::Zero();
    for (std::size_t k = first_at(poses, t - 3 * s); k < poses.size(); ++k) {
      const double d = tau(k) - t;
      if (d > 3 * s) break;
      const double w = std::exp(-0.5 * d * d / (s * s));
      S0 += w;
      S1 += w * d;
      S2 += w * d * d;
      Y0 += w * poses[k].p;
      Y1 += w * d * poses[k].p;
    }
    const double det = S0 * S2 - S1 * S1;
    if (S0 > 0 && det > 1e-12 * S0 * S0 * s * s)
      return (S2 * Y0 - S1 * Y1) / det + ext * (S0 * Y1 - S1 * Y0) / det;
  }
  const std::size_t k = std::clamp<std::size_t>(first_at(poses, t), 1, poses.size() - 1);
  const double a = (t_knot - tau(k - 1)) / (tau(k) - tau(k - 1));
  return poses[k - 1].p + a * (poses[k].p - poses[k - 1].p);
}

Eigen::Matrix3d SplineTrajectory::knot_rotation(const Trajectory& poses, double t_knot) const {
  const auto tau = [&](std::size_t k) {
    return static_cast<double>(poses[k].t_ns - start_ns_) * 1e-9;
  };
  const double t = std::clamp(t_knot, 0.0, duration_), ext = t_knot - t;
  const auto it = std::lower_bound(poses.begin(), poses.end(), t, [&](const Pose& p, double x) {
    return static_cast<double>(p.t_ns - start_ns_) * 1e-9 < x;
  });
  const double s = options_.smoothing_s;
  if (s > 0) {
    std::size_t nearest = static_cast<std::size_t>(it - poses.begin());
    if (nearest == poses.size() || (nearest > 0 && t - tau(nearest - 1) < tau(nearest) - t))
      nearest = nearest == 0 ? 0 : nearest - 1;
    const Eigen::Matrix3d R0 = poses[nearest].q.toRotationMatrix();
    double S0 = 0, S1 = 0, S2 = 0;
    Eigen::Vector3d Y0 = Eigen::Vector3d::Zero(), Y1 = Eigen::Vector3d::Zero();
    for (std::size_t k = first_at(poses, t - 3 * s); k < poses.size(); ++k) {
      const double d = tau(k) - t;
      if (d > 3 * s) break;
      const double w = std::exp(-0.5 * d * d / (s * s));
      const Eigen::Vector3d y = log_so3(R0.transpose() * poses[k].q.toRotationMatrix());
      S0 += w;
      S1 += w * d;
      S2 += w * d * d;
      Y0 += w * y;
      Y1 += w * d * y;
    }
    const double det = S0 * S2 - S1 * S1;
    if (S0 > 0 && det > 1e-12 * S0 * S0 * s * s)
      return R0 * exp_so3((S2 * Y0 - S1 * Y1) / det + ext * (S0 * Y1 - S1 * Y0) / det);
  }
  const std::size_t k = std::clamp<std::size_t>(first_at(poses, t), 1, poses.size() - 1);
  const double a = (t_knot - tau(k - 1)) / (tau(k) - tau(k - 1));
  const Eigen::Matrix3d R0 = poses[k - 1].q.toRotationMatrix();
  return R0 * exp_so3(a * log_so3(R0.transpose() * poses[k].q.toRotationMatrix()));
}

Eigen::Vector3d SplineTrajectory::position_at_knot(int j) const {
  const int last = static_cast<int>(cp_.size()) - 1;
  const auto c = [&](int i) { return cp_[static_cast<std::size_t>(std::clamp(i, 0, last))]; };
  return (c(j - 1) + 4.0 * c(j) + c(j + 1)) / 6.0;
}

Eigen::Matrix3d SplineTrajectory::rotation_at_knot(int j) const {
  const int last = static_cast<int>(cr_.size()) - 1;
  const auto c = [&](int i) { return cr_[static_cast<std::size_t>(std::clamp(i, 0, last))]; };
  const Eigen::Matrix3d& a = c(j - 1);
  const Eigen::Matrix3d& b = c(j);
  return a * exp_so3(5.0 / 6.0 * log_so3(a.transpose() * b)) *
         exp_so3(1.0 / 6.0 * log_so3(b.transpose() * c(j + 1)));
}

BodyState SplineTrajectory::at(double t) const {
  BodyState s = spline_at(std::clamp(t, 0.0, duration()) + margin_);
  s.t = t;
  return s;
}

std::int64_t SplineTrajectory::start_ns() const { return start_ns_ + std::llround(margin_ * 1e9); }

BodyState SplineTrajectory::spline_at(double t) const {
  const double dt = options_.knot_s;
  const double tc = std::clamp(t, 0.0, duration_);
  const double x = tc / dt;
  const int i = std::clamp(static_cast<int>(std::floor(x)), 0, segments_ - 1);
  const Basis B(x - i);
  // Control point c_k is stored at index k + 1; segment i uses c_{i-1} .. c_{i+2}.
  const auto P = [&](int k) -> const Eigen::Vector3d& {
    return cp_[static_cast<std::size_t>(k + 1)];
  };
  const auto C = [&](int k) -> const Eigen::Matrix3d& {
    return cr_[static_cast<std::size_t>(k + 1)];
  };
  BodyState s;
  s.t = t;
  s.p_w_b = P(i - 1);
  Eigen::Matrix3d R = C(i - 1);
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d dp = P(i + j) - P(i + j - 1);
    s.p_w_b += B.b[j] * dp;
    s.v_w_b += B.d1[j] / dt * dp;
    s.a_w_b += B.d2[j] / (dt * dt) * dp;
    const Eigen::Vector3d d = log_so3(C(i + j - 1).transpose() * C(i + j));
    const Eigen::Matrix3d A = exp_so3(B.b[j] * d);
    R = R * A;
    omega = A.transpose() * omega + B.d1[j] / dt * d;
  }
  s.R_w_b = R;
  s.omega_b = omega;
  return s;
}

}  // namespace navion::synth
