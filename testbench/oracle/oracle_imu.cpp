// The IMU oracle (oracle.h): the motion's own angular rate and specific force.
#include "navion/oracle/oracle.h"

namespace navion::oracle {

std::vector<ImuSample> ideal_imu(const SyntheticTruth& truth, std::span<const ImuSample> samples,
                                 bool midpoint) {
  std::vector<ImuSample> out;
  out.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::int64_t t_ns = samples[i].t_ns;
    std::int64_t half_ns = 0;
    if (midpoint && i + 1 < samples.size()) half_ns = (samples[i + 1].t_ns - t_ns) / 2;
    if (midpoint && i + 1 == samples.size() && i > 0) half_ns = (t_ns - samples[i - 1].t_ns) / 2;
    const synth::BodyState s = truth.body(t_ns + half_ns);
    out.push_back({t_ns, s.omega_b, s.specific_force_b()});
  }
  return out;
}

}  // namespace navion::oracle
