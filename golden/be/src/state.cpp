#include "navion/golden/be/state.h"

#include "navion/golden/ife/so3.h"

namespace navion::golden::be {

KeyframeState KeyframeState::retract(const Vec15& dx) const {
  KeyframeState s = *this;
  s.R_w_b = R_w_b * so3::Exp(dx.segment<3>(kRot));
  // Keep R orthonormal over long runs (retractions accumulate rounding).
  const Eigen::Quaterniond q(s.R_w_b);
  s.R_w_b = q.normalized().toRotationMatrix();
  s.p_w_b += dx.segment<3>(kPos);
  s.v_w_b += dx.segment<3>(kVel);
  s.bg += dx.segment<3>(kBg);
  s.ba += dx.segment<3>(kBa);
  return s;
}

Vec15 KeyframeState::local(const KeyframeState& o) const {
  Vec15 d;
  d.segment<3>(kRot) = so3::Log(R_w_b.transpose() * o.R_w_b);
  d.segment<3>(kPos) = o.p_w_b - p_w_b;
  d.segment<3>(kVel) = o.v_w_b - v_w_b;
  d.segment<3>(kBg) = o.bg - bg;
  d.segment<3>(kBa) = o.ba - ba;
  return d;
}

bool KeyframeState::finite() const {
  return R_w_b.allFinite() && p_w_b.allFinite() && v_w_b.allFinite() && bg.allFinite() &&
         ba.allFinite();
}

}  // namespace navion::golden::be
