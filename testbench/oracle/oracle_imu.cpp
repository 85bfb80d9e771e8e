// The IMU oracle (oracle.h): the motion's own angular rate and specific force.
#include "navion/oracle/oracle.h"

namespace navion::oracle {

std::vector<ImuSample> ideal_imu(const SyntheticTruth& truth, std::span<const ImuSample> samples) {
  std::vector<ImuSample> out;
  out.reserve(samples.size());
  for (const ImuSample& m : samples) {
    const synth::BodyState s = truth.body(m.t_ns);
    out.push_back({m.t_ns, s.omega_b, s.specific_force_b()});
  }
  return out;
}

}  // namespace navion::oracle
