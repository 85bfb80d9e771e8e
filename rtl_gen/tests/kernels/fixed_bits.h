#pragma once
#include "navion/types/fixed.h"
// Compile-time bit views of the project's types: range<Msb, Lsb>() and
// set_range, normalize with a bounded exponent, shiftl<N>() / shiftr<N>().
using word16 = navion::integer<16, false>;
using q4_12 = navion::fixed<16, 4>;   // input samples
using exp5 = navion::integer<5>;      // exponent: normalization stops at -16
using q4_12w = navion::fixed<21, 5>;  // shiftl<4>() + shiftr<6>(): fixed<20, 4> + fixed<10, 4>
void fixed_bits(const word16* w, const q4_12* x, word16* swapped, q4_12* mant, exp5* expo,
                bool* full, q4_12w* widened, int n);
