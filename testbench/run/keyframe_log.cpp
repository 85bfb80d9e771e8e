#include "navion/run/keyframe_log.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "navion/common/atomic_file.h"

namespace navion::run {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kMaxGapS = 0.1;  // largest ground-truth gap interpolated over

struct TruePose {
  Eigen::Matrix3d R;  // of the IMU in the ground truth's world
  Eigen::Vector3d p;
  Eigen::Vector3d bg, ba;
};

Eigen::Isometry3d iso(const Eigen::Matrix4d& m) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = m.block<3, 3>(0, 0);
  T.translation() = m.block<3, 1>(0, 3);
  return T;
}

// The ground truth at t_ns (pose interpolated, biases of the nearest state),
// converted from the body frame B to the IMU.
std::optional<TruePose> truth_at(const std::vector<dataset::GroundTruthState>& gt,
                                 std::int64_t t_ns, const Eigen::Isometry3d& T_B_imu) {
  const auto it = std::lower_bound(
      gt.begin(), gt.end(), t_ns,
      [](const dataset::GroundTruthState& g, std::int64_t t) { return g.timestamp_ns < t; });
  if (it == gt.end()) return std::nullopt;
  const dataset::GroundTruthState& b = *it;
  Eigen::Quaterniond q = b.q_w_b;
  Eigen::Vector3d p = b.p_w_b;
  const dataset::GroundTruthState* near = &b;
  if (b.timestamp_ns != t_ns) {
    if (it == gt.begin()) return std::nullopt;
    const dataset::GroundTruthState& a = *std::prev(it);
    const double gap = 1e-9 * static_cast<double>(b.timestamp_ns - a.timestamp_ns);
    if (gap > kMaxGapS) return std::nullopt;
    const double u = 1e-9 * static_cast<double>(t_ns - a.timestamp_ns) / gap;
    q = a.q_w_b.slerp(u, b.q_w_b);
    p = (1 - u) * a.p_w_b + u * b.p_w_b;
    if (u < 0.5) near = &a;
  }
  Eigen::Isometry3d T_w_B = Eigen::Isometry3d::Identity();
  T_w_B.linear() = q.normalized().toRotationMatrix();
  T_w_B.translation() = p;
  const Eigen::Isometry3d T_w_imu = T_w_B * T_B_imu;
  return TruePose{T_w_imu.linear(), T_w_imu.translation(), near->gyro_bias, near->accel_bias};
}

double angle_deg(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle() * 180.0 / M_PI; }

double yaw(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

double mean(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  return n > 0 ? s / n : kNan;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNan;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double rms(const std::vector<double>& v) {
  double s = 0;
  int n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += x * x;
      ++n;
    }
  return n > 0 ? std::sqrt(s / n) : kNan;
}

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

}  // namespace

std::vector<KeyframeErrors> keyframe_errors(const golden::vio::VioResult& r,
                                            const dataset::Sequence& seq,
                                            const Eigen::Matrix3d& R_align,
                                            const Eigen::Vector3d& t_align, double s_align) {
  const Eigen::Isometry3d T_B_imu = iso(seq.calibration.imu.T_B_S);
  const std::int64_t t0 = seq.frames.empty() ? 0 : seq.frames.front().timestamp_ns;
  // The estimator's world in the ground truth's: rotation about z and
  // translation that put the initialization keyframe's position and yaw on
  // the truth's.
  Eigen::Matrix3d Rz = Eigen::Matrix3d::Identity();
  Eigen::Vector3d tz = Eigen::Vector3d::Zero();
  bool gauge = false;
  std::vector<KeyframeErrors> out;
  out.reserve(r.keyframe_log.size());
  for (const golden::vio::KeyframeDiagnostics& d : r.keyframe_log) {
    KeyframeErrors e{1e-9 * static_cast<double>(d.t_ns - t0),
                     kNan,
                     kNan,
                     kNan,
                     kNan,
                     kNan,
                     kNan,
                     Eigen::Vector3d::Constant(kNan),
                     Eigen::Vector3d::Constant(kNan)};
    const std::optional<TruePose> g = truth_at(seq.ground_truth, d.t_ns, T_B_imu);
    if (g) {
      e.bg_true = g->bg;
      e.ba_true = g->ba;
      // The run's alignment acts on the body-frame (B) poses of the trajectory.
      Eigen::Isometry3d T_w_imu = Eigen::Isometry3d::Identity();
      T_w_imu.linear() = d.R_w_b;
      T_w_imu.translation() = d.p_w_b;
      const Eigen::Isometry3d T_w_B = T_w_imu * T_B_imu.inverse();
      Eigen::Isometry3d T_gt_B = Eigen::Isometry3d::Identity();
      T_gt_B.linear() = g->R;
      T_gt_B.translation() = g->p;
      T_gt_B = T_gt_B * T_B_imu.inverse();
      const Eigen::Matrix3d R_aligned = R_align * T_w_B.linear();
      const Eigen::Vector3d p_aligned = s_align * (R_align * T_w_B.translation()) + t_align;
      e.rot_err_deg = angle_deg(T_gt_B.linear().transpose() * R_aligned);
      e.trans_err_m = (p_aligned - T_gt_B.translation()).norm();
      if (!gauge && d.initialization) {
        // Yaw of the world-to-world rotation (the body's x axis may be vertical).
        const double dyaw = yaw(g->R * d.R_w_b.transpose());
        Rz = Eigen::AngleAxisd(dyaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        tz = g->p - Rz * d.p_w_b;
        gauge = true;
      }
      Eigen::Matrix<double, 6, 1> err;
      if (gauge) {
        const Eigen::Matrix3d R_true = Rz.transpose() * g->R;
        const Eigen::Vector3d p_true = Rz.transpose() * (g->p - tz);
        err.head<3>() = log_so3(d.R_w_b.transpose() * R_true);
        err.tail<3>() = p_true - d.p_w_b;
        e.rot_err_init_deg = err.head<3>().norm() * 180.0 / M_PI;
        e.trans_err_init_m = err.tail<3>().norm();
      }
      if (gauge && d.has_covariance) {
        const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> full(d.pose_covariance);
        const Eigen::Matrix3d Crr = d.pose_covariance.topLeftCorner<3, 3>();
        const Eigen::LDLT<Eigen::Matrix3d> rot(Crr);
        if (full.info() == Eigen::Success && full.isPositive())
          e.nees_pose = err.dot(full.solve(err));
        if (rot.info() == Eigen::Success && rot.isPositive())
          e.nees_rot = err.head<3>().dot(rot.solve(err.head<3>()));
      }
    }
    out.push_back(e);
  }
  return out;
}

nlohmann::json write_keyframe_log(const std::filesystem::path& file,
                                  const golden::vio::VioResult& r,
                                  const std::vector<KeyframeErrors>& errors) {
  std::ostringstream os;
  os.precision(9);
  os << "index,t_s,initialization,features,continued,track_len_mean,track_len_min,mono_inliers,"
        "stereo_inliers,vision_factors,parallax_px,rot_err_deg,trans_err_m,rot_err_init_deg,"
        "trans_err_init_m,nees_pose,nees_rot,"
        "bg_x,bg_y,bg_z,ba_x,ba_y,ba_z,bg_true_x,bg_true_y,bg_true_z,ba_true_x,ba_true_y,"
        "ba_true_z\n";
  const auto put = [&](double x) {
    if (std::isfinite(x)) {
      os << ',' << x;
    } else {
      os << ",nan";
    }
  };
  std::vector<double> nees, nees_rot, rot, trans, rot_init, track, factors, parallax;
  int with_cov = 0;
  for (std::size_t k = 0; k < r.keyframe_log.size() && k < errors.size(); ++k) {
    const golden::vio::KeyframeDiagnostics& d = r.keyframe_log[k];
    const KeyframeErrors& e = errors[k];
    os << k;
    put(e.t_s);
    os << ',' << (d.initialization ? 1 : 0) << ',' << d.features << ',' << d.continued;
    put(d.track_length_mean);
    os << ',' << d.track_length_min << ',' << d.mono_inliers << ',' << d.stereo_inliers << ','
       << d.vision_factors;
    put(d.parallax_px);
    put(e.rot_err_deg);
    put(e.trans_err_m);
    put(e.rot_err_init_deg);
    put(e.trans_err_init_m);
    put(e.nees_pose);
    put(e.nees_rot);
    for (const Eigen::Vector3d* v : {&d.bg, &d.ba, &e.bg_true, &e.ba_true})
      for (int i = 0; i < 3; ++i) put((*v)[i]);
    os << '\n';
    with_cov += d.has_covariance;
    nees.push_back(e.nees_pose);
    nees_rot.push_back(e.nees_rot);
    rot.push_back(e.rot_err_deg);
    trans.push_back(e.trans_err_m);
    rot_init.push_back(e.rot_err_init_deg);
    track.push_back(d.track_length_mean);
    factors.push_back(d.vision_factors);
    parallax.push_back(d.parallax_px);
  }
  write_file_atomic(file, os.str());
  nlohmann::json j;
  j["keyframes"] = r.keyframe_log.size();
  j["with_covariance"] = with_cov;
  j["nees_pose_mean"] = number(mean(nees));
  j["nees_pose_median"] = number(median(nees));
  j["nees_rot_mean"] = number(mean(nees_rot));
  j["nees_rot_median"] = number(median(nees_rot));
  j["rot_err_rmse_deg"] = number(rms(rot));
  j["trans_err_rmse_m"] = number(rms(trans));
  j["rot_err_init_rmse_deg"] = number(rms(rot_init));
  j["track_len_mean"] = number(mean(track));
  j["vision_factors_mean"] = number(mean(factors));
  j["parallax_px_mean"] = number(mean(parallax));
  if (!r.keyframe_log.empty() && !errors.empty()) {
    const golden::vio::KeyframeDiagnostics& d = r.keyframe_log.back();
    const KeyframeErrors& e = errors[std::min(errors.size(), r.keyframe_log.size()) - 1];
    j["final_gyro_bias_error"] = number((d.bg - e.bg_true).norm());
    j["final_accel_bias_error"] = number((d.ba - e.ba_true).norm());
  }
  j["alignment_of_errors"] = "the run's (metrics.json transform)";
  j["nees_gauge"] = "position and yaw of the initialization keyframe";
  return j;
}

}  // namespace navion::run
