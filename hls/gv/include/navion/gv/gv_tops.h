// Synthesizable entry points of GV (tops/gv_stereo_top.cpp,
// tops/gv_mono_top.cpp): stereo 1-point and mono 2-point RANSAC over up to
// 200 correspondences, 100 iterations at most (gv_config.h), random samples
// from the shared xorshift32 generator (navion/common/lfsr.h).
#pragma once

#include <cstdint>

#include "navion/gv/gv_config.h"
#include "navion/gv/gv_mono.h"
#include "navion/gv/gv_stereo.h"

namespace navion::tops {
using gv_point = kernels::gvk::point;
using gv_bearing = kernels::gvk::bearing;
using gv_rot = kernels::gvk::rot;
}  // namespace navion::tops

// p_prev / p_curr: 3D points (x, y, z per match, metres); R: R_curr_prev
// row-major; threshold_raw: metres at 16 fraction bits; needed_for[c]: the
// iteration budget when the best sample has c inliers; outputs: inlier
// flags, t (16 fraction bits), result = {status, inlier count, iterations}.
extern "C" void navion_gv_stereo_top(
    const navion::tops::gv_point p_prev[3 * navion::tops::kGvMaxMatches],
    const navion::tops::gv_point p_curr[3 * navion::tops::kGvMaxMatches],
    const navion::tops::gv_rot R[9], int n, int max_iterations, int min_inliers, int threshold_raw,
    std::uint32_t seed, const std::uint8_t needed_for[navion::tops::kGvMaxMatches + 1],
    std::uint8_t inliers[navion::tops::kGvMaxMatches], std::int32_t t[3], std::int32_t result[3]);

// f_prev / f_curr: unit bearings; thr2_raw: squared angle bound at 32
// fraction bits; outputs as above, t the best hypothesis direction.
extern "C" void navion_gv_mono_top(
    const navion::tops::gv_bearing f_prev[3 * navion::tops::kGvMaxMatches],
    const navion::tops::gv_bearing f_curr[3 * navion::tops::kGvMaxMatches],
    const navion::tops::gv_rot R[9], int n, int max_iterations, int min_inliers, int thr2_raw,
    std::uint32_t seed, const std::uint8_t needed_for[navion::tops::kGvMaxMatches + 1],
    std::uint8_t inliers[navion::tops::kGvMaxMatches], std::int32_t t[3], std::int32_t result[3]);
