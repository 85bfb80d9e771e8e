#include "navion/eval/metrics.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace navion::eval {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

Pose interpolate(const Pose& a, const Pose& b, std::int64_t t) {
  const double f = static_cast<double>(t - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  return {t, a.p + f * (b.p - a.p), a.q.slerp(f, b.q)};
}

double rotation_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd((a.conjugate() * b).normalized()).angle();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  double med = v[m];
  if (v.size() % 2 == 0)
    med = 0.5 * (med + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m)));
  return med;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double seconds(std::int64_t t_ns) { return 1e-9 * static_cast<double>(t_ns); }

// "12.50..42.10 s" for a trajectory's time span.
std::string span_text(const Trajectory& t) {
  if (t.empty()) return "empty";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f..%.2f s", seconds(t.front().t_ns), seconds(t.back().t_ns));
  return buf;
}

void require_finite(const Trajectory& t, const char* which) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Pose& p = t[i];
    if (!p.p.allFinite() || !p.q.coeffs().allFinite())
      throw std::invalid_argument(std::string("not_finite: ") + which + " pose " +
                                  std::to_string(i) + " (t " + number(seconds(p.t_ns)) +
                                  " s) has a non-finite position or orientation");
  }
}

Eigen::Matrix3Xd positions(const Trajectory& t) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = t[i].p;
  return m;
}

}  // namespace

Association associate(const Trajectory& est, const Trajectory& gt, const AssociationOptions& opt) {
  for (const auto& [name, v] : {std::pair{"max_gap_s", opt.max_gap_s}, {"max_dt_s", opt.max_dt_s}})
    if (!(v >= 0 && v <= kMaxAssociationS))
      throw std::invalid_argument(std::string("association ") + name + " " + number(v) +
                                  " is outside [0, " + number(kMaxAssociationS) + "] s");
  Association a;
  const auto max_gap = static_cast<std::int64_t>(std::llround(opt.max_gap_s * 1e9));
  const auto max_dt = static_cast<std::int64_t>(std::llround(opt.max_dt_s * 1e9));
  for (const Pose& e : est) {
    auto it = std::lower_bound(gt.begin(), gt.end(), e.t_ns,
                               [](const Pose& p, std::int64_t t) { return p.t_ns < t; });
    if (it != gt.end() && it->t_ns == e.t_ns) {
      a.est.push_back(e);
      a.gt.push_back(*it);
      continue;
    }
    const bool has_prev = it != gt.begin(), has_next = it != gt.end();
    if (opt.interpolate && has_prev && has_next && it->t_ns - (it - 1)->t_ns <= max_gap) {
      a.est.push_back(e);
      a.gt.push_back(interpolate(*(it - 1), *it, e.t_ns));
      continue;
    }
    const Pose* best = nullptr;
    if (has_next && it->t_ns - e.t_ns <= max_dt) best = &*it;
    if (has_prev && e.t_ns - (it - 1)->t_ns <= max_dt &&
        (!best || e.t_ns - (it - 1)->t_ns < best->t_ns - e.t_ns)) {
      best = &*(it - 1);
    }
    if (best) {
      a.est.push_back(e);
      a.gt.push_back(*best);
    }
  }
  return a;
}

std::vector<RelativeError> relative_errors(const Trajectory& est, const Trajectory& gt,
                                           const std::vector<double>& distances_m,
                                           double path_length_m) {
  std::vector<double> cum(gt.size(), 0.0);
  for (std::size_t i = 1; i < gt.size(); ++i) cum[i] = cum[i - 1] + (gt[i].p - gt[i - 1].p).norm();
  std::vector<RelativeError> out;
  for (double d : distances_m) {
    RelativeError r;
    r.distance_m = d;
    r.fraction = path_length_m > 0 ? d / path_length_m : 0;
    std::vector<double> trans;
    double sq_t = 0, sum_pct = 0, sq_r = 0, sum_r = 0;
    std::size_t j = 0;
    for (std::size_t i = 0; i < gt.size(); ++i) {
      j = std::max(j, i + 1);
      while (j < gt.size() && cum[j] - cum[i] < d) ++j;
      if (j >= gt.size()) break;
      const double travelled = cum[j] - cum[i];
      if (!(travelled > 0)) continue;  // d = 0 on a path that does not move
      const Eigen::Quaterniond qg = gt[i].q.conjugate() * gt[j].q;
      const Eigen::Quaterniond qe = est[i].q.conjugate() * est[j].q;
      const Eigen::Vector3d tg = gt[i].q.conjugate() * (gt[j].p - gt[i].p);
      const Eigen::Vector3d te = est[i].q.conjugate() * (est[j].p - est[i].p);
      const double et = (te - tg).norm();
      const double er = rotation_angle(qg, qe) * kRadToDeg;
      trans.push_back(et);
      sq_t += et * et;
      sum_pct += 100.0 * et / travelled;
      sq_r += er * er;
      sum_r += er;
    }
    r.pairs = trans.size();
    if (r.pairs > 0) {
      const double n = static_cast<double>(r.pairs);
      r.trans_rmse_m = std::sqrt(sq_t / n);
      double s = 0;
      for (double v : trans) s += v;
      r.trans_mean_m = s / n;
      r.trans_median_m = median(trans);
      r.trans_mean_pct = sum_pct / n;
      r.rot_rmse_deg = std::sqrt(sq_r / n);
      r.rot_mean_deg = sum_r / n;
    }
    out.push_back(r);
  }
  return out;
}

Metrics evaluate(const Trajectory& est, const Trajectory& gt, const EvalOptions& opt) {
  Metrics m;
  m.est_poses = est.size();
  m.gt_poses = gt.size();
  m.alignment = opt.alignment;
  if (gt.size() < 2)
    throw std::invalid_argument("too_few_ground_truth_poses: the ground truth has " +
                                std::to_string(gt.size()) + " pose(s), need at least 2");
  require_finite(est, "estimate");
  require_finite(gt, "ground-truth");
  const Association a = associate(est, gt, opt.association);
  m.matched = a.est.size();
  if (m.matched < 3) {
    throw std::invalid_argument("no_overlap: only " + std::to_string(m.matched) + " of " +
                                std::to_string(est.size()) +
                                " estimate poses match ground-truth stamps (need at least 3; "
                                "estimate " +
                                span_text(est) + ", ground truth " + span_text(gt) + ")");
  }
  const Eigen::Matrix3Xd pe = positions(a.est), pg = positions(a.gt);
  m.transform = align(pe, pg, opt.alignment);
  // The closed form is optimal up to rounding; never keep a transform that does worse
  // than the identity (which every alignment family contains), e.g. on identical input.
  double cost_aligned = 0;
  for (Eigen::Index i = 0; i < pe.cols(); ++i)
    cost_aligned += (m.transform(pe.col(i)) - pg.col(i)).squaredNorm();
  if ((pe - pg).squaredNorm() <= cost_aligned) m.transform = Similarity{};
  const Eigen::Quaterniond qT(m.transform.R);
  const bool identity = m.transform.R.isIdentity(0.0);
  m.matched_gt = a.gt;
  double sq = 0, sum = 0, sq_rot = 0;
  for (std::size_t i = 0; i < a.est.size(); ++i) {
    Pose p{a.est[i].t_ns, m.transform(a.est[i].p), qT * a.est[i].q};
    if (!identity) p.q.normalize();
    const double e = (p.p - a.gt[i].p).norm();
    const double r = rotation_angle(a.gt[i].q, p.q) * kRadToDeg;
    m.position_errors_m.push_back(e);
    sq += e * e;
    sum += e;
    sq_rot += r * r;
    m.ate_max_m = std::max(m.ate_max_m, e);
    m.aligned_est.push_back(p);
  }
  const double n = static_cast<double>(m.matched);
  m.ate_rmse_m = std::sqrt(sq / n);
  m.ate_mean_m = sum / n;
  m.ate_median_m = median(m.position_errors_m);
  m.ate_std_m = std::sqrt(std::max(0.0, sq / n - m.ate_mean_m * m.ate_mean_m));
  m.ate_rot_rmse_deg = std::sqrt(sq_rot / n);
  if (!std::isfinite(m.ate_rmse_m))
    throw std::invalid_argument("estimate_diverged: the ATE is not finite (largest position " +
                                number(pe.cwiseAbs().maxCoeff()) + " m)");

  // Ground-truth path length over the matched span, from the full-rate ground truth.
  Trajectory span{a.gt.front()};
  for (const Pose& g : gt)
    if (g.t_ns > a.gt.front().t_ns && g.t_ns < a.gt.back().t_ns) span.push_back(g);
  span.push_back(a.gt.back());
  m.path_length_m = path_length(span);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const bool stationary = !(m.path_length_m >= kMinPathM);
  m.normalized_error_pct = stationary ? kNaN : 100.0 * m.ate_rmse_m / m.path_length_m;
  if (stationary)
    m.warnings.push_back("stationary_ground_truth: the ground truth moves " +
                         number(m.path_length_m) + " m over the matched span (under " +
                         number(kMinPathM) + " m): normalized and relative errors undefined");
  const double span_s = seconds(a.est.back().t_ns - a.est.front().t_ns);
  if (span_s < kMinSpanS || 2 * m.matched < m.est_poses)
    m.warnings.push_back("short_overlap: " + std::to_string(m.matched) + " of " +
                         std::to_string(m.est_poses) + " estimate poses matched over " +
                         number(span_s) + " s (estimate " + span_text(est) + ", ground truth " +
                         span_text(gt) + ")");

  // Without alignment: the first matched pose put on the ground truth's.
  {
    const Eigen::Quaterniond dq = a.gt.front().q * a.est.front().q.conjugate();
    const Eigen::Vector3d e0 = a.est.front().p, g0 = a.gt.front().p;
    double sq_p = 0, sq_r = 0;
    for (std::size_t i = 0; i < a.est.size(); ++i) {
      const Eigen::Vector3d p = g0 + dq * (a.est[i].p - e0);
      const double e = (p - a.gt[i].p).norm();
      const double r = rotation_angle(a.gt[i].q, (dq * a.est[i].q).normalized()) * kRadToDeg;
      sq_p += e * e;
      sq_r += r * r;
      if (i + 1 == a.est.size()) m.drift_final_m = e;
    }
    m.first_pose_rmse_m = std::sqrt(sq_p / n);
    m.first_pose_rot_rmse_deg = std::sqrt(sq_r / n);
    m.drift_pct = stationary ? kNaN : 100.0 * m.drift_final_m / m.path_length_m;
  }
  // Whether the alignment's rotation is determined by the path.
  {
    const Eigen::Vector3d mean = pg.rowwise().mean();
    const Eigen::Matrix3Xd c = pg.colwise() - mean;
    const Eigen::Matrix3d cov = c * c.transpose() / n;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    for (int k = 0; k < 3; ++k) m.spread_m[k] = std::sqrt(std::max(0.0, es.eigenvalues()[2 - k]));
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eh(cov.topLeftCorner<2, 2>());
    m.horizontal_spread_m = std::sqrt(std::max(0.0, eh.eigenvalues()[1]));
    std::string why;
    if ((opt.alignment == Alignment::kSE3 || opt.alignment == Alignment::kSim3) &&
        !(m.spread_m[1] >= kMinSpreadM))
      why = "its second principal axis spreads " + number(m.spread_m[1]) + " m";
    if (opt.alignment == Alignment::kPosYaw && !(m.horizontal_spread_m >= kMinSpreadM))
      why = "it spreads " + number(m.horizontal_spread_m) + " m horizontally";
    if (!why.empty())
      m.warnings.push_back(
          "rotation_unobservable: the matched ground truth is too short or too "
          "straight for the " +
          to_string(opt.alignment) + " alignment's rotation (" + why + ", under " +
          number(kMinSpreadM) +
          " m): ate_rot_rmse_deg and the aligned errors are not meaningful; "
          "first_pose_rot_rmse_deg " +
          number(m.first_pose_rot_rmse_deg) + " deg is");
  }
  if (opt.alignment == Alignment::kSim3 && !(std::abs(m.transform.s - 1.0) <= kMaxScaleError))
    m.warnings.push_back("scale_far_from_one: the Sim(3) alignment scales the estimate by " +
                         number(m.transform.s) + " (more than " + number(100 * kMaxScaleError) +
                         " % off 1): the free scale hides a scale error of the estimate; "
                         "drift_pct " +
                         number(m.drift_pct) + " % is without it");

  const double matched_len = path_length(a.gt);
  std::vector<double> distances;
  if (!stationary)
    for (double f : opt.rpe_fractions) distances.push_back(f * matched_len);
  m.rpe = relative_errors(m.aligned_est, m.matched_gt, distances, matched_len);
  std::size_t used = 0;
  for (const RelativeError& r : m.rpe) {
    if (r.pairs == 0) continue;
    m.rpe_trans_mean_m += r.trans_mean_m;
    m.rpe_trans_mean_pct += r.trans_mean_pct;
    m.rpe_rot_mean_deg += r.rot_mean_deg;
    ++used;
  }
  if (used > 0 && !stationary) {
    m.rpe_trans_mean_m /= static_cast<double>(used);
    m.rpe_trans_mean_pct /= static_cast<double>(used);
    m.rpe_rot_mean_deg /= static_cast<double>(used);
  } else {
    m.rpe_trans_mean_m = m.rpe_trans_mean_pct = m.rpe_rot_mean_deg = kNaN;
    if (!stationary)
      m.warnings.push_back("no_relative_error: no pair of matched poses spans " +
                           number(opt.rpe_fractions.empty() ? 0 : opt.rpe_fractions.front()) +
                           " of the path: relative errors undefined");
  }
  return m;
}

nlohmann::json to_json(const Metrics& m) {
  nlohmann::json j;
  j["est_poses"] = m.est_poses;
  j["gt_poses"] = m.gt_poses;
  j["matched_poses"] = m.matched;
  j["alignment"] = to_string(m.alignment);
  j["ate_rmse_m"] = m.ate_rmse_m;
  j["ate_mean_m"] = m.ate_mean_m;
  j["ate_median_m"] = m.ate_median_m;
  j["ate_max_m"] = m.ate_max_m;
  j["ate_std_m"] = m.ate_std_m;
  j["ate_rot_rmse_deg"] = m.ate_rot_rmse_deg;
  j["path_length_m"] = m.path_length_m;
  j["normalized_error_pct"] = m.normalized_error_pct;
  j["rpe_trans_mean_m"] = m.rpe_trans_mean_m;
  j["rpe_trans_mean_pct"] = m.rpe_trans_mean_pct;
  j["rpe_rot_mean_deg"] = m.rpe_rot_mean_deg;
  j["scale"] = m.transform.s;
  j["drift_final_m"] = m.drift_final_m;
  j["drift_pct"] = m.drift_pct;
  j["first_pose_rmse_m"] = m.first_pose_rmse_m;
  j["first_pose_rot_rmse_deg"] = m.first_pose_rot_rmse_deg;
  j["spread_m"] = {m.spread_m[0], m.spread_m[1], m.spread_m[2]};
  j["horizontal_spread_m"] = m.horizontal_spread_m;
  nlohmann::json rpe = nlohmann::json::array();
  for (const RelativeError& r : m.rpe) {
    rpe.push_back({{"fraction", r.fraction},
                   {"distance_m", r.distance_m},
                   {"pairs", r.pairs},
                   {"trans_rmse_m", r.trans_rmse_m},
                   {"trans_mean_m", r.trans_mean_m},
                   {"trans_median_m", r.trans_median_m},
                   {"trans_mean_pct", r.trans_mean_pct},
                   {"rot_rmse_deg", r.rot_rmse_deg},
                   {"rot_mean_deg", r.rot_mean_deg}});
  }
  j["rpe"] = rpe;
  j["warnings"] = m.warnings;
  nlohmann::json R = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    R.push_back({m.transform.R(r, 0), m.transform.R(r, 1), m.transform.R(r, 2)});
  j["transform"] = {{"R", R},
                    {"t", {m.transform.t.x(), m.transform.t.y(), m.transform.t.z()}},
                    {"s", m.transform.s}};
  return j;
}

}  // namespace navion::eval
