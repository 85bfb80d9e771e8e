// The project's bit-accurate fixed-point types (ac_fixed / ac_int meaning):
//
//   navion::fixed<W, I, S = true, Q = TRN, O = WRAP>
//   navion::integer<W, S = true>
//
// See docs/types.md for the rules and an example of every feature.
#pragma once

#include "navion/types/fixed_core.h"
#include "navion/types/integer.h"
