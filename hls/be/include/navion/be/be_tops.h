// Synthesizable entry points of the BE at the chip's maximum configuration
// (be_config.h: horizon 20, track age 10, 200 features per keyframe), one
// top per file in tops/: the track memory (be_track), the band and dense
// solvers (be_solve, be_dense_solve), window linearization (be_linearize),
// one IMU factor (be_imu_factor), one vision factor (be_vision_factor),
// marginalization (be_marginalize), prediction (be_predict), retraction
// (be_retract), the damped Gauss-Newton step (be_step) and the back end as
// one module (be_module).
#pragma once

#include <cstdint>

#include "navion/be/be_config.h"
#include "navion/be/be_band.h"
#include "navion/be/be_cholesky.h"
#include "navion/be/be_gn_step.h"
#include "navion/be/be_linearize.h"
#include "navion/be/be_marginalize.h"
#include "navion/be/be_track_store.h"

// Synthesizable entry point of the BE feature-track memory: one operation
// per call on the two-stage store (20 keyframes x 200 features x age 10
// sparse 12-bit pointers, 4,000 dense observations). Each array of the
// store is its own port (the memories of the chip); be_track_call runs the
// top on a be_track_store struct.

namespace navion::tops {
using be_track_store = kernels::be::track_store<kBeHorizon, kBeFeatures, kBeAge, kBeDenseObs>;
using be_track_ptr = be_track_store::ptr;
using be_track_kf = be_track_store::kf_id;
using be_track_bit = navion::integer<1, false>;
enum be_track_op : int { kTrackInit = 0, kTrackInsert = 1, kTrackLookup = 2, kTrackAgeOut = 3 };
}  // namespace navion::tops

// op: be_track_op. Insert writes (obs_kf, z, right) at (k, f, a), z the
// binary64 bits of (u_l, v, u_r); lookup reads them into obs_kf_out /
// z_out / right_out; age-out frees row k. result[0]: track_status (insert,
// lookup) or freed entries (age-out); result[1]: free dense words after the
// operation. free_count[0] is the free-list depth (state kept by the caller
// with the memories).
extern "C" void navion_be_track_top(
    int op, int k, int f, int a, int obs_kf, const std::uint64_t z[3], int right,
    navion::tops::be_track_ptr
        sparse[navion::tops::kBeHorizon * navion::tops::kBeFeatures * navion::tops::kBeAge],
    std::uint64_t dense_z[3 * navion::tops::kBeDenseObs],
    navion::tops::be_track_kf dense_kf[navion::tops::kBeDenseObs],
    navion::tops::be_track_bit dense_right[navion::tops::kBeDenseObs],
    navion::tops::be_track_ptr free_list[navion::tops::kBeDenseObs], int free_count[1],
    int* obs_kf_out, std::uint64_t z_out[3], int* right_out, int result[2]);

namespace navion::tops {
// The top on a struct holding the memories (C simulation).
inline void be_track_call(int op, int k, int f, int a, int obs_kf, const std::uint64_t z[3],
                          int right, be_track_store* s, int* obs_kf_out, std::uint64_t z_out[3],
                          int* right_out, int result[2]) {
  navion_be_track_top(op, k, f, a, obs_kf, z, right, s->sparse, &s->z[0][0], s->obs_kf, s->right,
                      s->free_list, &s->free_count, obs_kf_out, z_out, right_out, result);
}
}  // namespace navion::tops

// Synthesizable entry points of the BE linear solver at the chip's maximum
// configuration (horizon 20, track age 10): the fixed-pattern Cholesky with
// forward and back substitution, and the dense one for comparison.

namespace navion::tops {
using be_system = kernels::be::band_system<double, kBeHorizon, kBeAge>;
}  // namespace navion::tops

// Factors sys's first n keyframes in place (H becomes L) and, when the
// factorization succeeds, overwrites sys->e with the solution of H dx = e.
// rep = {chol_status, failed row}; piv = {min pivot, max pivot}.
extern "C" void navion_be_solve_top(navion::tops::be_system* sys, int n, double pivot_floor,
                                    double condition_limit, int rep[2], double piv[2]);

// The same on a dense row-major (15 n)^2 matrix H (becomes L) and x (e in,
// dx out).
extern "C" void navion_be_dense_solve_top(
    double H[navion::tops::kBeDenseDim * navion::tops::kBeDenseDim],
    double x[navion::tops::kBeDenseDim], int n, double pivot_floor, double condition_limit,
    int rep[2], double piv[2]);

// Window linearization into the fixed-pattern H, one IMU factor, one vision
// factor, marginalization of the oldest keyframe (with the track memory's
// age-out and the window shift), the IFE prediction of a new keyframe, and
// the retraction of all states. The solver is in navion_be_solve_top.

namespace navion::tops {
using be_window = kernels::be::be_window<double, kBeHorizon, kBeAge>;
using be_state = kernels::be::kf_state<double>;
using be_params = kernels::be::be_params;
using be_camera = kernels::be::vision_camera;
using be_landmark = kernels::be::landmark_lin<double, kBeAge>;
using be_preint = kernels::ife::preint<double>;
}  // namespace navion::tops

// H dx = e of the window (only_oldest: the factors marginalization
// removes). report: landmarks by status (7), vision factors, IMU factors
// skipped; *cost: total cost.
extern "C" void navion_be_linearize_top(const navion::tops::be_window* w,
                                        const navion::tops::be_track_store* tracks,
                                        const navion::tops::be_camera* cam,
                                        const navion::tops::be_params* prm, int only_oldest,
                                        navion::tops::be_system* sys, int report[9], double* cost);

// One IMU factor: whitened Jacobian (15 x 30) and residual; returns 0 when
// the covariance is not positive definite.
extern "C" int navion_be_imu_factor_top(const navion::tops::be_preint* pim,
                                        const navion::tops::be_params* prm,
                                        const navion::tops::be_state* xi,
                                        const navion::tops::be_state* xj, double Jw[450],
                                        double rw[15], double* cost);

// One landmark over n <= 10 observations: slot[k] indexes states, z[3k..]
// is (u_l, v, u_r), right[k] the right-image flag.
extern "C" void navion_be_vision_factor_top(
    const navion::tops::be_camera* cam, const navion::tops::be_params* prm,
    const navion::tops::be_state states[navion::tops::kBeHorizon],
    const int slot[navion::tops::kBeAge], const double z[3 * navion::tops::kBeAge],
    const int right[navion::tops::kBeAge], int n, navion::tops::be_landmark* out);

// Marginalizes slot 0 from *sys, the factors of slot 0 linearized by
// navion_be_linearize_top with only_oldest = 1 (the same datapath, called
// first): replaces the prior by their Schur complement, frees the oldest
// track row, and shifts the window by one keyframe. rep = {keyframes in
// the prior, regularized}; a window of fewer than 2 keyframes is left as it
// is (rep = {0, 0}).
extern "C" void navion_be_marginalize_top(navion::tops::be_window* w,
                                          navion::tops::be_track_store* tracks,
                                          navion::tops::be_system* sys, int rep[2]);

// Appends a keyframe predicted from the newest one by *pim (which becomes
// the IMU factor to it); returns 0 when the window is full.
extern "C" int navion_be_predict_top(navion::tops::be_window* w, const navion::tops::be_preint* pim,
                                     const navion::tops::be_params* prm);

// Retracts every state of the window by dx (15 per keyframe).
extern "C" void navion_be_retract_top(navion::tops::be_window* w,
                                      const double dx[navion::tops::kBeDenseDim]);

// Synthesizable entry point of the back end's keyframe control at the chip's
// maximum configuration (horizon 20, track age 10): one damped Gauss-Newton
// step on the fixed-pattern system (navion/be/be_gn_step.h), the Levenberg
// retries, the step checks and the convergence test of golden
// Smoother::solve_step around the band Cholesky of navion_be_solve_top.

namespace navion::tops {
using be_step_params = kernels::be::step_params;
inline constexpr int kBeStepRepWords = kernels::be::kStepRepWords;
inline constexpr int kBeStepValWords = kernels::be::kStepValWords;
}  // namespace navion::tops

// The step of sys's first n keyframes (n clamped to 1 .. 20); *work is the
// damped copy the solver factors (H becomes L, e becomes dx). dx: 300 words
// (zero past 15 n, all zero without a good step); rep and val as be_gn_step.h.
extern "C" void navion_be_step_top(const navion::tops::be_system* sys,
                                   navion::tops::be_system* work, int n,
                                   const navion::tops::be_step_params* prm,
                                   double dx[navion::tops::kBeDenseDim],
                                   int rep[navion::tops::kBeStepRepWords],
                                   double val[navion::tops::kBeStepValWords]);

// The back end as one module for synthesis: one call runs one phase, each
// phase exactly the top of its name (this header),
// called with the same arguments. The phases never run at once, so in one
// module they share one pool of binary64 units (rtl_gen's unit binding) and
// their registers (rtl_gen's register sharing) instead of a pool and
// registers per top. The host's sequencing (testbench be_adapter.h) is
// the same; the cycles of a phase are its top's plus the dispatch.

namespace navion::tops {
enum be_phase : int {
  // navion_be_linearize_top(w, tracks, cam, prm, only_oldest, sys, rep, &val[0])
  kBePhaseLinearize = 0,
  kBePhaseStep = 1,         // navion_be_step_top(sys, work, n, sprm, dx, rep, val)
  kBePhaseRetract = 2,      // navion_be_retract_top(w, dx)
  kBePhaseMarginalize = 3,  // navion_be_marginalize_top(w, tracks, sys, rep)
  kBePhasePredict = 4,      // returns navion_be_predict_top(w, pim, prm)
};
}  // namespace navion::tops

// One phase of the back end (navion::tops::be_phase); returns the predict
// phase's result, 0 for the other phases and for an unknown phase (which
// writes nothing).
extern "C" int navion_be_module_top(
    int phase, navion::tops::be_window* w, navion::tops::be_track_store* tracks,
    const navion::tops::be_camera* cam, const navion::tops::be_params* prm,
    const navion::tops::be_step_params* sprm, const navion::tops::be_preint* pim, int n,
    int only_oldest, navion::tops::be_system* sys, navion::tops::be_system* work,
    double dx[navion::tops::kBeDenseDim], int rep[navion::tops::kBeStepRepWords],
    double val[navion::tops::kBeStepValWords]);
