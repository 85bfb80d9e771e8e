// Synthesizable entry point of the IFE (tops/ife_preintegrate_top.cpp):
// preintegration of one keyframe interval from up to kIfeMaxSamples
// single-precision IMU samples (ife_config.h).
#pragma once

#include <cstdint>

#include "navion/ife/ife_config.h"
#include "navion/ife/ife_preintegrate.h"

namespace navion::tops {
using ife_preint = kernels::ife::preint<double>;
using ife_params = kernels::ife::imu_params;
using ife_report = kernels::ife::interval_report;
}  // namespace navion::tops

// Resets *out to the bias point (bg, ba) and integrates [t_begin, t_end]
// from samples 0 .. n-1 (n <= kIfeMaxSamples): t_ns, gyro (x, y, z rad/s per
// sample), accel (m/s^2). *rep: golden's IntegrationReport fields.
extern "C" void navion_ife_preintegrate_top(const navion::tops::ife_params* params,
                                            const double bg[3], const double ba[3],
                                            const std::int64_t t_ns[navion::tops::kIfeMaxSamples],
                                            const float gyro[3 * navion::tops::kIfeMaxSamples],
                                            const float accel[3 * navion::tops::kIfeMaxSamples],
                                            int n, std::int64_t t_begin, std::int64_t t_end,
                                            navion::tops::ife_preint* out,
                                            navion::tops::ife_report* rep);
