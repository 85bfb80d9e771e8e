// Synthesizable entry point of the back end's keyframe control at the chip's
// maximum configuration (horizon 20, track age 10): one damped Gauss-Newton
// step on the fixed-pattern system (kernels/be/gn_step.h), the Levenberg
// retries, the step checks and the convergence test of golden
// Smoother::solve_step around the band Cholesky of be_solver_top.h.
#pragma once

#include "be_solver_top.h"
#include "navion/kernels/be/gn_step.h"

namespace navion::tops {
using be_step_params = kernels::be::step_params;
inline constexpr int kBeStepRepWords = kernels::be::kStepRepWords;
inline constexpr int kBeStepValWords = kernels::be::kStepValWords;
}  // namespace navion::tops

// The step of sys's first n keyframes (n clamped to 1 .. 20); *work is the
// damped copy the solver factors (H becomes L, e becomes dx). dx: 300 words
// (zero past 15 n, all zero without a good step); rep and val as gn_step.h.
extern "C" void navion_be_step_top(const navion::tops::be_system* sys, navion::tops::be_system* work, int n,
                                   const navion::tops::be_step_params* prm, double dx[300], int rep[19],
                                   double val[34]);
