// Synthesizable entry points of the BE at the chip's maximum configuration
// (horizon 20, track age 10, 200 features per keyframe): window
// linearization into the fixed-pattern H, one IMU factor, one vision
// factor, marginalization of the oldest keyframe (with the track memory's
// age-out and the window shift), the IFE prediction of a new keyframe, and
// the retraction of all states. The solver is in be_solver_top.h.
#pragma once

#include "be_solver_top.h"
#include "be_track_store_top.h"
#include "navion/kernels/be/linearize.h"
#include "navion/kernels/be/marginalize.h"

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
extern "C" void navion_be_linearize_top(const navion::tops::be_window* w, const navion::tops::be_track_store* tracks,
                                        const navion::tops::be_camera* cam, const navion::tops::be_params* prm,
                                        int only_oldest, navion::tops::be_system* sys, int report[9], double* cost);

// One IMU factor: whitened Jacobian (15 x 30) and residual; returns 0 when
// the covariance is not positive definite.
extern "C" int navion_be_imu_factor_top(const navion::tops::be_preint* pim, const navion::tops::be_params* prm,
                                        const navion::tops::be_state* xi, const navion::tops::be_state* xj,
                                        double Jw[450], double rw[15], double* cost);

// One landmark over n <= 10 observations: slot[k] indexes states, z[3k..]
// is (u_l, v, u_r), right[k] the right-image flag.
extern "C" void navion_be_vision_factor_top(const navion::tops::be_camera* cam, const navion::tops::be_params* prm,
                                            const navion::tops::be_state states[20], const int slot[10],
                                            const double z[30], const int right[10], int n,
                                            navion::tops::be_landmark* out);

// Marginalizes slot 0 from *sys, the factors of slot 0 linearized by
// navion_be_linearize_top with only_oldest = 1 (the same datapath, called
// first): replaces the prior by their Schur complement, frees the oldest
// track row, and shifts the window by one keyframe. rep = {keyframes in
// the prior, regularized}; a window of fewer than 2 keyframes is left as it
// is (rep = {0, 0}).
extern "C" void navion_be_marginalize_top(navion::tops::be_window* w, navion::tops::be_track_store* tracks,
                                          navion::tops::be_system* sys, int rep[2]);

// Appends a keyframe predicted from the newest one by *pim (which becomes
// the IMU factor to it); returns 0 when the window is full.
extern "C" int navion_be_predict_top(navion::tops::be_window* w, const navion::tops::be_preint* pim,
                                     const navion::tops::be_params* prm);

// Retracts every state of the window by dx (15 per keyframe).
extern "C" void navion_be_retract_top(navion::tops::be_window* w, const double dx[300]);
