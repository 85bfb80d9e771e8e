#include "navion/golden/ife/preintegration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "navion/golden/ife/so3.h"

namespace navion::golden::ife {

StepMatrices step_matrices(const Mat3& dR, const Vec3& w, const Vec3& a, double dt) {
  const Vec3 phi = w * dt;
  const Mat3 dRk = so3::Exp(phi);
  const Mat3 Jr = so3::right_jacobian(phi);
  const Mat3 dR_ahat = dR * so3::hat(a);
  const Mat3 I = Mat3::Identity();
  StepMatrices m;
  m.A.setIdentity();
  m.A.block<3, 3>(0, 0) = dRk.transpose();
  m.A.block<3, 3>(3, 0) = -dR_ahat * dt;
  m.A.block<3, 3>(6, 0) = -0.5 * dR_ahat * dt * dt;
  m.A.block<3, 3>(6, 3) = I * dt;
  m.A.block<3, 3>(0, 9) = -Jr * dt;
  m.A.block<3, 3>(3, 12) = -dR * dt;
  m.A.block<3, 3>(6, 12) = -0.5 * dR * dt * dt;
  m.B.setZero();
  m.B.block<3, 3>(0, 0) = Jr * dt;
  m.B.block<3, 3>(3, 3) = dR * dt;
  m.B.block<3, 3>(6, 3) = 0.5 * dR * dt * dt;
  m.B.block<3, 3>(9, 6) = I;
  m.B.block<3, 3>(12, 9) = I;
  return m;
}

Mat12 step_noise(const ImuParams& p, double dt) {
  Mat12 q = Mat12::Zero();
  const auto sq = [](double x) { return x * x; };
  q.block<3, 3>(0, 0).diagonal().setConstant(sq(p.gyro_noise_density) / dt);
  q.block<3, 3>(3, 3).diagonal().setConstant(sq(p.accel_noise_density) / dt);
  q.block<3, 3>(6, 6).diagonal().setConstant(sq(p.gyro_random_walk) * dt);
  q.block<3, 3>(9, 9).diagonal().setConstant(sq(p.accel_random_walk) * dt);
  return q;
}

Preintegration::Preintegration(const ImuParams& params, const Vec3& bias_gyro,
                               const Vec3& bias_accel)
    : params_(params) {
  reset(bias_gyro, bias_accel);
}

void Preintegration::reset(const Vec3& bias_gyro, const Vec3& bias_accel) {
  bg_ = bias_gyro;
  ba_ = bias_accel;
  dR_.setIdentity();
  dv_.setZero();
  dp_.setZero();
  dt_sum_ = 0.0;
  steps_ = 0;
  dR_dbg_.setZero();
  dv_dbg_.setZero();
  dv_dba_.setZero();
  dp_dbg_.setZero();
  dp_dba_.setZero();
  cov9_.setZero();
  cov15_.setZero();
}

void Preintegration::integrate(const Vec3& gyro, const Vec3& accel, double dt) {
  const Vec3 w = gyro - bg_;
  const Vec3 a = accel - ba_;
  const StepMatrices m = step_matrices(dR_, w, a, dt);
  const Mat12 q = step_noise(params_, dt);

  // Covariances (everything on the right-hand side is from step k).
  const auto A9 = m.A.block<9, 9>(0, 0);
  const auto B9 = m.B.block<9, 6>(0, 0);
  cov9_ = A9 * cov9_ * A9.transpose() + B9 * q.block<6, 6>(0, 0) * B9.transpose();
  if (params_.bias_random_walk) cov15_ = m.A * cov15_ * m.A.transpose() + m.B * q * m.B.transpose();

  // Bias Jacobians (Forster, appendix B), p before v before R: each update
  // reads the others' step-k values.
  const Mat3 dR_ahat = dR_ * so3::hat(a);
  const double dt2 = dt * dt;
  dp_dba_ += dv_dba_ * dt - 0.5 * dR_ * dt2;
  dp_dbg_ += dv_dbg_ * dt - 0.5 * dR_ahat * dR_dbg_ * dt2;
  dv_dba_ -= dR_ * dt;
  dv_dbg_ -= dR_ahat * dR_dbg_ * dt;
  // A's rotation block is Exp(w dt)^T and its bias block -Jr dt.
  dR_dbg_ = m.A.block<3, 3>(0, 0) * dR_dbg_ + m.A.block<3, 3>(0, 9);

  // Deltas.
  dp_ += dv_ * dt + 0.5 * dR_ * a * dt2;
  dv_ += dR_ * a * dt;
  dR_ = dR_ * m.A.block<3, 3>(0, 0).transpose();
  dt_sum_ += dt;
  ++steps_;
}

Deltas Preintegration::corrected(const Vec3& bias_gyro, const Vec3& bias_accel) const {
  const Vec3 dbg = bias_gyro - bg_;
  const Vec3 dba = bias_accel - ba_;
  Deltas d;
  d.R = dR_ * so3::Exp(dR_dbg_ * dbg);
  d.v = dv_ + dv_dbg_ * dbg + dv_dba_ * dba;
  d.p = dp_ + dp_dbg_ * dbg + dp_dba_ * dba;
  return d;
}

NavState Preintegration::predict(const NavState& i, const Vec3& bias_gyro,
                                 const Vec3& bias_accel) const {
  const Deltas d = corrected(bias_gyro, bias_accel);
  const Vec3 g(0.0, 0.0, -params_.gravity);
  const double T = dt_sum_;
  NavState j;
  j.R_w_b = i.R_w_b * d.R;
  j.v_w = i.v_w + g * T + i.R_w_b * d.v;
  j.p_w = i.p_w + i.v_w * T + 0.5 * g * T * T + i.R_w_b * d.p;
  return j;
}

std::string IntegrationReport::describe() const {
  if (issues == kImuOk) return "ok";
  std::ostringstream os;
  const char* sep = "";
  const auto item = [&](unsigned flag, const std::string& text) {
    if (issues & flag) {
      os << sep << text;
      sep = "; ";
    }
  };
  item(kImuBadInterval, "bad interval (end not after begin)");
  item(kImuNoSamples, "no IMU sample at or before the interval's end");
  std::ostringstream gap;
  gap << "IMU gap: " << largest_hold << " s without a sample";
  item(kImuGap, gap.str());
  item(kImuOutOfOrder, std::to_string(out_of_order) + " out-of-order sample(s) skipped");
  item(kImuDuplicate, std::to_string(duplicates) + " duplicate timestamp(s) skipped");
  item(kImuNonFinite, std::to_string(non_finite) + " non-finite sample(s) skipped");
  return os.str();
}

namespace {

// The rate of the samples a (stamp ta) and b (stamp tb > ta) at ta <= t <= tb,
// linear between them: a at ta and b at tb exactly.
Vec3 lerp(const Vec3& a, std::int64_t ta, const Vec3& b, std::int64_t tb, std::int64_t t) {
  const double span = static_cast<double>(tb - ta);
  const double wb = static_cast<double>(t - ta) / span;
  const double wa = static_cast<double>(tb - t) / span;
  return wa * a + wb * b;
}

// The interval logic of integrate_interval; `emit(seg)` receives every
// segment [from, to) in order.
template <class Emit>
IntegrationReport interval(Emit&& emit, double max_gap, std::span<const ImuSample> samples,
                           std::int64_t t_begin_ns, std::int64_t t_end_ns) {
  IntegrationReport rep;
  if (t_end_ns <= t_begin_ns) {
    rep.issues |= kImuBadInterval;
    return rep;
  }
  const std::int64_t max_gap_ns = static_cast<std::int64_t>(std::llround(max_gap * 1e9));
  bool have = false;       // a sample is in force
  bool held_used = false;  // it has contributed a segment
  bool have_last = false;  // an accepted sample exists (for ordering)
  std::int64_t last_t = 0;
  ImuSample h;
  std::int64_t cursor = t_begin_ns;

  const auto staleness = [&](std::int64_t stale) {
    rep.largest_hold = std::max(rep.largest_hold, stale * 1e-9);
    if (stale > max_gap_ns) rep.issues |= kImuGap;
  };
  const auto use_held = [&] {
    if (!held_used) ++rep.used;
    held_used = true;
  };
  // Holds the sample in force over [cursor, to).
  const auto hold = [&](std::int64_t to) {
    if (to <= cursor) return;
    staleness(h.t_ns <= cursor ? to - h.t_ns : std::max(h.t_ns - cursor, to - h.t_ns));
    emit(IntervalSegment{cursor, to, h.gyro, h.accel, h.gyro, h.accel});
    use_held();
    cursor = to;
  };

  for (const ImuSample& s : samples) {
    if (!s.gyro.allFinite() || !s.accel.allFinite()) {
      ++rep.non_finite;
      rep.issues |= kImuNonFinite;
      continue;
    }
    if (have_last && s.t_ns == last_t) {
      ++rep.duplicates;
      rep.issues |= kImuDuplicate;
      continue;
    }
    if (have_last && s.t_ns < last_t) {
      ++rep.out_of_order;
      rep.issues |= kImuOutOfOrder;
      continue;
    }
    have_last = true;
    last_t = s.t_ns;
    if (!have) {
      if (s.t_ns > t_end_ns) break;  // the first sample is after the interval
      h = s;
      have = true;
      held_used = false;
      hold(s.t_ns);  // after the start: held back to it
      if (s.t_ns >= t_end_ns) break;
      continue;
    }
    if (s.t_ns <= t_begin_ns) {  // a later sample still at or before the start
      h = s;
      held_used = false;
      continue;
    }
    // h.t_ns <= cursor < s.t_ns: between h and s, the rates linear in time.
    const std::int64_t to = std::min(s.t_ns, t_end_ns);
    staleness(s.t_ns - h.t_ns);
    emit(IntervalSegment{cursor, to, lerp(h.gyro, h.t_ns, s.gyro, s.t_ns, cursor),
                         lerp(h.accel, h.t_ns, s.accel, s.t_ns, cursor),
                         lerp(h.gyro, h.t_ns, s.gyro, s.t_ns, to),
                         lerp(h.accel, h.t_ns, s.accel, s.t_ns, to)});
    use_held();
    cursor = to;
    h = s;
    held_used = false;
    use_held();
    if (s.t_ns >= t_end_ns) break;
  }
  if (!have) {
    rep.issues |= kImuNoSamples;
    return rep;
  }
  if (cursor < t_end_ns) {  // no sample after the end: the last one held to it
    ++rep.end_holds;
    hold(t_end_ns);
  }
  return rep;
}

}  // namespace

IntegrationReport integrate_interval(Preintegration& pim, std::span<const ImuSample> samples,
                                     std::int64_t t_begin_ns, std::int64_t t_end_ns) {
  return interval(
      [&](const IntervalSegment& g) {
        pim.integrate(0.5 * (g.gyro_from + g.gyro_to), 0.5 * (g.accel_from + g.accel_to),
                      static_cast<double>(g.to_ns - g.from_ns) * 1e-9);
      },
      pim.params().max_gap, samples, t_begin_ns, t_end_ns);
}

IntegrationReport interval_segments(const ImuParams& params, std::span<const ImuSample> samples,
                                    std::int64_t t_begin_ns, std::int64_t t_end_ns,
                                    std::vector<IntervalSegment>& out) {
  return interval([&](const IntervalSegment& g) { out.push_back(g); }, params.max_gap, samples,
                  t_begin_ns, t_end_ns);
}

void Preintegration::assign(const Vec3& bias_gyro, const Vec3& bias_accel, const Mat3& dR,
                            const Vec3& dv, const Vec3& dp, double dt_sum, int steps,
                            const Mat3& dR_dbg, const Mat3& dv_dbg, const Mat3& dv_dba,
                            const Mat3& dp_dbg, const Mat3& dp_dba, const Mat9& cov9,
                            const Mat15& cov15) {
  bg_ = bias_gyro;
  ba_ = bias_accel;
  dR_ = dR;
  dv_ = dv;
  dp_ = dp;
  dt_sum_ = dt_sum;
  steps_ = steps;
  dR_dbg_ = dR_dbg;
  dv_dbg_ = dv_dbg;
  dv_dba_ = dv_dba;
  dp_dbg_ = dp_dbg;
  dp_dba_ = dp_dba;
  cov9_ = cov9;
  cov15_ = cov15;
}

}  // namespace navion::golden::ife
