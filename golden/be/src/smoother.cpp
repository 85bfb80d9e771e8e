#include "navion/golden/be/smoother.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Cholesky>

#include "navion/golden/be/cpu_timer.h"
#include "navion/golden/be/marginalization.h"
#include "navion/golden/ife/so3.h"

namespace navion::golden::be {

Smoother::Smoother(const BeParams& params, const VisionCamera& camera, bool stereo)
    : params_(params),
      stereo_(stereo),
      stereo_factor_(camera, params),
      mono_factor_(camera, params) {}

Mat15 Smoother::prior_information(const BeParams& p, const Mat3& R_w_b) {
  Mat15 I = Mat15::Zero();
  const auto inv2 = [](double s) { return 1.0 / (s * s); };
  const Eigen::Vector3d w(inv2(p.prior_roll_pitch_sigma), inv2(p.prior_roll_pitch_sigma),
                          inv2(p.prior_yaw_sigma));
  // d_theta is in the body frame; the world-frame error is R d_theta.
  I.block<3, 3>(kRot, kRot) = R_w_b.transpose() * w.asDiagonal() * R_w_b;
  I.block<3, 3>(kPos, kPos).diagonal().setConstant(inv2(p.prior_position_sigma));
  I.block<3, 3>(kVel, kVel).diagonal().setConstant(inv2(p.prior_velocity_sigma));
  I.block<3, 3>(kBg, kBg).diagonal().setConstant(inv2(p.prior_gyro_bias_sigma));
  I.block<3, 3>(kBa, kBa).diagonal().setConstant(inv2(p.prior_accel_bias_sigma));
  return I;
}

void Smoother::initialize(std::int64_t t_ns, const KeyframeState& x0,
                          const Mat15& prior_information,
                          const std::vector<FeatureObservation>& features) {
  states_.clear();
  rest_.clear();
  imu_.clear();
  landmarks_.clear();
  first_id_ = 0;
  KeyframeState x = x0;
  x.t_ns = t_ns;
  states_.push_back(x);
  rest_.push_back(stationary_);
  prior_ = LinearPrior::on_state(first_id_, x, prior_information);
  add_features(first_id_, features);
  report_ = KeyframeReport{};
  have_H_ = false;
  report_.t_ns = t_ns;
  report_.window = 1;
  report_.landmarks = static_cast<int>(landmarks_.size());
}

void Smoother::add_features(std::uint64_t kf, const std::vector<FeatureObservation>& features) {
  for (const FeatureObservation& f : features) {
    Landmark& l = landmarks_[f.id];
    l.obs.push_back({kf, f.z, stereo_ && f.has_right && params_.stereo_right_rows});
    ++l.total;
    if (static_cast<int>(l.obs.size()) > params_.max_track_age) l.obs.erase(l.obs.begin());
  }
}

bool Smoother::add_observations(std::uint64_t kf, const std::vector<FeatureObservation>& features) {
  if (kf < first_id_ || kf >= first_id_ + states_.size()) return false;
  for (const FeatureObservation& f : features) {
    Landmark& l = landmarks_[f.id];
    auto at = std::find_if(l.obs.begin(), l.obs.end(), [&](const Obs& o) { return o.kf >= kf; });
    if (at != l.obs.end() && at->kf == kf) continue;
    // Older than the landmark's kept observations: the track age limit keeps the newest.
    if (at == l.obs.begin() && static_cast<int>(l.obs.size()) >= params_.max_track_age) continue;
    l.obs.insert(at, {kf, f.z, stereo_ && f.has_right && params_.stereo_right_rows});
    ++l.total;
    if (static_cast<int>(l.obs.size()) > params_.max_track_age) l.obs.erase(l.obs.begin());
  }
  return true;
}

LandmarkLinearization Smoother::linearize_landmark(Landmark& l) const {
  std::vector<const KeyframeState*> xs;
  std::vector<VisionMeasurement> ms;
  xs.reserve(l.obs.size());
  ms.reserve(l.obs.size());
  for (const Obs& o : l.obs) {
    const int s = slot(o.kf);
    xs.push_back(&states_[static_cast<std::size_t>(s)]);
    ms.push_back({s, o.z, o.has_right});
  }
  LandmarkLinearization lin =
      stereo_ ? stereo_factor_.linearize(xs, ms) : mono_factor_.linearize(xs, ms);
  l.valid = lin.status == LandmarkStatus::kValid;
  if (l.valid) l.p_w = lin.p_w;
  return lin;
}

MapPoint Smoother::export_point(std::uint64_t id, const Landmark& l) const {
  MapPoint p{id, l.p_w, l.total};
  const SmartVisionFactor& f = stereo_ ? stereo_factor_.core() : mono_factor_.core();
  std::vector<const KeyframeState*> xs;
  std::vector<VisionMeasurement> ms;
  for (const Obs& o : l.obs) {
    const int s = slot(o.kf);
    if (s < 0 || s >= static_cast<int>(states_.size())) continue;
    xs.push_back(&states_[static_cast<std::size_t>(s)]);
    ms.push_back({s, o.z, o.has_right});
  }
  if (xs.empty()) return p;
  // p_w was triangulated at the states of the last linearization; the figures
  // describe the landmark at the window's current states (refined from p_w).
  Vec3 q = l.p_w;
  if (!f.refine(xs, ms, q)) q = l.p_w;
  Mat3 info = Mat3::Zero();
  double sq = 0;
  int rows = 0;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    Mat36 F;
    Mat3 E;
    const Vec3 r = f.linearize_observation(*xs[k], q, ms[k], F, E);
    const int n = ms[k].has_right ? 3 : 2;
    sq += r.head(n).squaredNorm();
    rows += n;
    info += E.topRows(n).transpose() * E.topRows(n);
  }
  p.reprojection_rms_px = std::sqrt(sq / rows);
  const Vec3 p_c = f.to_camera(*xs.back(), q);
  p.depth_m = p_c.norm();
  // The ray of the last observing camera, in the world.
  const Vec3 ray = (xs.back()->R_w_b * f.camera().R_c_b.transpose() * p_c).normalized();
  info /= params_.pixel_sigma * params_.pixel_sigma;
  const Eigen::LDLT<Mat3> ldlt(info);
  const bool regular =
      ldlt.info() == Eigen::Success && ldlt.isPositive() && ldlt.vectorD().minCoeff() > 0;
  p.depth_sigma_m = regular ? std::sqrt(std::max(0.0, ray.dot(ldlt.solve(ray))))
                            : std::numeric_limits<double>::infinity();
  return p;
}

double Smoother::linearize(BlockSystem& H, bool only_oldest) {
  const int n = static_cast<int>(states_.size());
  H.reset(n);
  double cost = 0;
  report_.landmark_status.fill(0);
  report_.vision_factors = 0;

  if (!prior_.empty()) {
    std::vector<const KeyframeState*> xs;
    std::vector<int> slots;
    for (std::uint64_t id : prior_.ids()) {
      slots.push_back(slot(id));
      xs.push_back(&states_[static_cast<std::size_t>(slot(id))]);
    }
    Eigen::MatrixXd Hp;
    Eigen::VectorXd ep;
    cost += prior_.linearize(xs, Hp, ep);
    H.add_dense(slots, Hp);
    for (std::size_t k = 0; k < slots.size(); ++k)
      H.e().segment<kStateDim>(slots[k] * kStateDim) +=
          ep.segment<kStateDim>(static_cast<Eigen::Index>(kStateDim * k));
  }

  for (int k = 0; k + 1 < n; ++k) {
    if (only_oldest && k > 0) break;
    Mat15x30 J;
    const Vec15 r = imu_[static_cast<std::size_t>(k)].linearize(
        states_[static_cast<std::size_t>(k)], states_[static_cast<std::size_t>(k) + 1], J);
    const Mat15& S = imu_[static_cast<std::size_t>(k)].sqrt_information();
    const Mat15x30 Jw = S * J;
    const Vec15 rw = S * r;
    const Eigen::Matrix<double, 30, 30> Hl = Jw.transpose() * Jw;
    const Eigen::Matrix<double, 30, 1> el = -Jw.transpose() * rw;
    H.block(k, k) += Hl.block<15, 15>(0, 0);
    H.block(k + 1, k) += Hl.block<15, 15>(15, 0);
    H.block(k + 1, k + 1) += Hl.block<15, 15>(15, 15);
    H.e().segment<30>(k * kStateDim) += el;
    cost += 0.5 * rw.squaredNorm();
  }

  cost += linearize_zupt(H, only_oldest);

  for (auto& [id, l] : landmarks_) {
    if (only_oldest && (l.obs.empty() || l.obs.front().kf != first_id_)) continue;
    const LandmarkLinearization lin = linearize_landmark(l);
    ++report_.landmark_status[static_cast<std::size_t>(lin.status)];
    if (lin.status != LandmarkStatus::kValid) continue;
    ++report_.vision_factors;
    cost += lin.cost;
    const std::size_t m = lin.slots.size();
    for (std::size_t a = 0; a < m; ++a) {
      const auto ra = static_cast<Eigen::Index>(kPoseDim * a);
      for (std::size_t c = 0; c <= a; ++c) {
        const auto rc = static_cast<Eigen::Index>(kPoseDim * c);
        H.add(lin.slots[a], 0, lin.slots[c], 0, lin.H.block<6, 6>(ra, rc));
      }
      H.e().segment<6>(lin.slots[a] * kStateDim) += lin.e.segment<6>(ra);
    }
  }
  return cost;
}

double Smoother::linearize_zupt(BlockSystem& H, bool only_oldest) {
  report_.zupt_factors = 0;
  if (!zupt_.enabled) return 0;
  double cost = 0;
  const int n = static_cast<int>(states_.size());
  const ZeroVelocityFactor zv(zupt_.velocity_sigma);
  const ZeroMotionFactor zm(zupt_.rotation_sigma, zupt_.position_sigma);
  for (int k = 0; k < n; ++k) {
    if (only_oldest && k > 0) break;
    if (!rest_[static_cast<std::size_t>(k)]) continue;
    const KeyframeState& x = states_[static_cast<std::size_t>(k)];
    Mat3x15 J;
    const double w = 1.0 / zv.sigma();
    const Vec3 rw = w * zv.linearize(x, J);
    const Mat3x15 Jw = w * J;
    H.block(k, k) += Jw.transpose() * Jw;
    H.e().segment<kStateDim>(k * kStateDim) -= Jw.transpose() * rw;
    cost += 0.5 * rw.squaredNorm();
    ++report_.zupt_factors;
  }
  for (int k = 0; k + 1 < n; ++k) {
    if (only_oldest && k > 0) break;
    if (!rest_[static_cast<std::size_t>(k)] || !rest_[static_cast<std::size_t>(k) + 1]) continue;
    Mat6x30 J;
    const Vec6 s = zm.sqrt_information();
    const Vec6 rw = s.cwiseProduct(zm.linearize(states_[static_cast<std::size_t>(k)],
                                                states_[static_cast<std::size_t>(k) + 1], J));
    const Mat6x30 Jw = s.asDiagonal() * J;
    const Eigen::Matrix<double, 30, 30> Hl = Jw.transpose() * Jw;
    H.block(k, k) += Hl.block<15, 15>(0, 0);
    H.block(k + 1, k) += Hl.block<15, 15>(15, 0);
    H.block(k + 1, k + 1) += Hl.block<15, 15>(15, 15);
    H.e().segment<30>(k * kStateDim) -= Jw.transpose() * rw;
    cost += 0.5 * rw.squaredNorm();
    ++report_.zupt_factors;
  }
  return cost;
}

bool Smoother::solve_step(BlockSystem& H, Eigen::VectorXd& dx) {
  double lambda = params_.damping_initial;
  for (int attempt = 0; attempt <= params_.damping_retries; ++attempt) {
    BlockSystem D = H;
    if (attempt > 0) {
      D.damp(lambda, lambda);
      lambda *= params_.damping_factor;
      ++report_.damping_retries;
    }
    report_.cholesky = cholesky_.factor(D, params_.pivot_floor, params_.condition_limit);
    std::ostringstream why;
    if (report_.cholesky.status == CholeskyStatus::kOk) {
      dx = cholesky_.solve(D.e());
      double rot = 0, pos = 0;
      for (int k = 0; k < H.blocks(); ++k) {
        rot = std::max(rot, dx.segment<3>(k * kStateDim + kRot).norm());
        pos = std::max(pos, dx.segment<3>(k * kStateDim + kPos).norm());
      }
      if (dx.allFinite() && rot <= params_.max_step_rotation && pos <= params_.max_step_position) {
        if (attempt > 0) {
          std::ostringstream os;
          os << "back end: solved with damping " << lambda / params_.damping_factor << " after "
             << attempt << " retr" << (attempt == 1 ? "y" : "ies");
          report_.messages.push_back(os.str());
        }
        return true;
      }
      why << "implausible step (rotation " << rot << " rad, position " << pos << " m)";
    } else if (report_.cholesky.status == CholeskyStatus::kNotPositive) {
      why << "H not positive definite (pivot at row " << report_.cholesky.failed_row << ")";
    } else {
      why << "H ill-conditioned (pivot ratio " << report_.cholesky.condition() << ")";
    }
    report_.messages.push_back("back end: " + why.str() +
                               (attempt < params_.damping_retries ? ", damping" : ""));
  }
  return false;
}

void Smoother::reset_window(const std::string& why) {
  report_.reset = true;
  report_.messages.push_back("back end: reset to the newest keyframe (" + why + ")");
  const KeyframeState x = states_.back();
  const std::uint64_t id = first_id_ + states_.size() - 1;
  // Observations at the newest keyframe start the new landmarks.
  std::map<std::uint64_t, Landmark> kept;
  for (auto& [lid, l] : landmarks_) {
    if (!l.obs.empty() && l.obs.back().kf == id) {
      Landmark n;
      n.obs.push_back(l.obs.back());
      n.total = 1;
      kept.emplace(lid, n);
    }
  }
  landmarks_.swap(kept);
  const bool rest = rest_.back();
  states_.clear();
  rest_.clear();
  imu_.clear();
  states_.push_back(x);
  rest_.push_back(rest);
  first_id_ = id;
  BeParams loose = params_;
  loose.prior_velocity_sigma = std::max(params_.prior_velocity_sigma, 0.5);
  loose.prior_roll_pitch_sigma = std::max(params_.prior_roll_pitch_sigma, 0.05);
  prior_ = LinearPrior::on_state(id, x, prior_information(loose, x.R_w_b));
}

const KeyframeReport& Smoother::add_keyframe(std::int64_t t_ns, const ife::Preintegration& pim,
                                             const std::vector<FeatureObservation>& features) {
  report_ = KeyframeReport{};
  report_.t_ns = t_ns;
  if (static_cast<int>(states_.size()) >= params_.horizon) {
    const CpuTimer t0;
    marginalize_oldest();
    report_.marginalize_ms = t0.ms();
    report_.marginalized = true;
  }
  // IMU prediction of the new keyframe.
  const KeyframeState& prev = states_.back();
  ife::NavState ni;
  ni.R_w_b = prev.R_w_b;
  ni.v_w = prev.v_w_b;
  ni.p_w = prev.p_w_b;
  const ife::NavState nj = pim.predict(ni, prev.bg, prev.ba);
  KeyframeState x = prev;
  x.t_ns = t_ns;
  x.R_w_b = nj.R_w_b;
  x.v_w_b = nj.v_w;
  x.p_w_b = nj.p_w;
  states_.push_back(x);
  rest_.push_back(stationary_);
  report_.stationary = stationary_;
  imu_.emplace_back(pim);
  add_features(first_id_ + states_.size() - 1, features);

  BlockSystem H;
  Eigen::VectorXd dx;
  for (int it = 0; it < params_.iterations; ++it) {
    const CpuTimer t_lin;
    const double cost = linearize(H);
    report_.linearize_ms += t_lin.ms();
    if (it == 0) report_.initial_cost = cost;
    report_.h_nonzero_blocks = H.nonzero_blocks();
    report_.final_cost = cost;
    const CpuTimer t_solve;
    const bool ok = solve_step(H, dx);
    report_.solve_ms += t_solve.ms();
    ++report_.iterations;
    if (!ok) {
      reset_window("the linear system could not be solved");
      break;
    }
    const CpuTimer t_retract;
    for (std::size_t k = 0; k < states_.size(); ++k)
      states_[k] =
          states_[k].retract(dx.segment<kStateDim>(static_cast<Eigen::Index>(kStateDim * k)));
    report_.retract_ms += t_retract.ms();
    report_.step_norm = dx.norm();
    if (report_.step_norm < params_.step_tolerance) break;
  }
  report_.window = static_cast<int>(states_.size());
  report_.landmarks = static_cast<int>(landmarks_.size());
  have_H_ = !report_.reset && report_.iterations > 0 && H.blocks() == report_.window;
  if (have_H_) last_H_ = std::move(H);
  return report_;
}

bool Smoother::pose_covariance(int slot, Eigen::Matrix<double, 6, 6>& covariance) const {
  if (!have_H_ || slot < 0 || slot >= last_H_.blocks()) return false;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(last_H_.dense());
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive() || !(ldlt.vectorD().minCoeff() > 0))
    return false;
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(last_H_.dim(), kPoseDim);
  for (int k = 0; k < kPoseDim; ++k) unit(slot * kStateDim + k, k) = 1.0;
  const Eigen::MatrixXd columns = ldlt.solve(unit);
  covariance = columns.block<kPoseDim, kPoseDim>(slot * kStateDim, 0);
  covariance = 0.5 * (covariance + covariance.transpose()).eval();
  return covariance.allFinite();
}

void Smoother::marginalize_oldest() {
  const int n = static_cast<int>(states_.size());
  if (n < 2) return;
  BlockSystem H;
  linearize(H, true);
  // Variables kept in the new prior: every keyframe the removed factors touch.
  std::vector<int> keep;
  for (int s = 1; s < n; ++s)
    if (H.nonzero(s, s)) keep.push_back(s);
  const auto m = static_cast<Eigen::Index>(kStateDim * (keep.size() + 1));
  Eigen::MatrixXd D(m, m);
  Eigen::VectorXd e(m);
  const Eigen::MatrixXd full = H.dense();
  std::vector<int> order{0};
  order.insert(order.end(), keep.begin(), keep.end());
  for (std::size_t a = 0; a < order.size(); ++a) {
    e.segment<kStateDim>(static_cast<Eigen::Index>(kStateDim * a)) =
        H.e().segment<kStateDim>(order[a] * kStateDim);
    for (std::size_t b = 0; b < order.size(); ++b)
      D.block<kStateDim, kStateDim>(static_cast<Eigen::Index>(kStateDim * a),
                                    static_cast<Eigen::Index>(kStateDim * b)) =
          full.block<kStateDim, kStateDim>(order[a] * kStateDim, order[b] * kStateDim);
  }
  const SchurComplement sc = schur_complement(D, e, kStateDim);
  if (sc.regularized)
    report_.messages.push_back(
        "back end: oldest keyframe's block not positive definite, marginalized on its positive "
        "eigenvalues");
  std::vector<std::uint64_t> ids;
  std::vector<KeyframeState> lin;
  for (int s : keep) {
    ids.push_back(first_id_ + static_cast<std::uint64_t>(s));
    lin.push_back(states_[static_cast<std::size_t>(s)]);
  }
  prior_ = LinearPrior(ids, lin, sc.H, sc.e);

  // Landmarks seen from the oldest keyframe went into the prior.
  for (auto it = landmarks_.begin(); it != landmarks_.end();) {
    Landmark& l = it->second;
    if (l.obs.empty() || l.obs.front().kf == first_id_) {
      if (l.valid) finished_.push_back(export_point(it->first, l));
      it = landmarks_.erase(it);
    } else {
      ++it;
    }
  }
  states_.pop_front();
  rest_.pop_front();
  imu_.pop_front();
  ++first_id_;
}

std::vector<MapPoint> Smoother::take_finished_points() {
  std::vector<MapPoint> out;
  out.swap(finished_);
  return out;
}

std::vector<MapPoint> Smoother::active_points() const {
  std::vector<MapPoint> out;
  for (const auto& [id, l] : landmarks_)
    if (l.valid) out.push_back(export_point(id, l));
  return out;
}

}  // namespace navion::golden::be
