#pragma once
#include "navion/types/fixed.h"
// The project's fixed-point types: full-precision products and sums, then
// rounding and saturation into narrower formats, and a division.
using q4_12 = navion::fixed<16, 4>;  // input samples
using q2_14 = navion::fixed<16, 2>;  // coefficients
using q8_8_sat =
    navion::fixed<16, 8, true, navion::RND_CONV, navion::SAT>;  // rounded, saturated output
using u6_10 =
    navion::fixed<16, 6, false, navion::RND, navion::SAT_ZERO>;  // unsigned, saturate to zero
void fixed_point(const q4_12* x, const q2_14* k, q8_8_sat* y, u6_10* z, int n);
