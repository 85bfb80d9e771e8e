// The initialization oracle (oracle.h): the true state at the first keyframe.
#include <utility>

#include "navion/oracle/oracle.h"

namespace navion::oracle {

std::function<std::optional<golden::be::KeyframeState>(std::int64_t)> true_initial_state(
    std::shared_ptr<const SyntheticTruth> truth) {
  return [truth = std::move(truth)](std::int64_t t_ns) -> std::optional<golden::be::KeyframeState> {
    const synth::BodyState s = truth->body(t_ns);
    golden::be::KeyframeState x;
    x.t_ns = t_ns;
    x.R_w_b = s.R_w_b;
    x.p_w_b = s.p_w_b;
    x.v_w_b = s.v_w_b;
    x.bg = truth->gyro_bias(t_ns);
    x.ba = truth->accel_bias(t_ns);
    return x;
  };
}

}  // namespace navion::oracle
