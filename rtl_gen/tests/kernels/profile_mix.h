#pragma once
#include <cstdint>
// For the FSM state profile: a 4x4 nest with constant trip counts, a
// pipelined loop of 16 iterations, and a loop whose trip count (n) and
// branch depend on the data.
int32_t profile_mix(const int16_t* x, int32_t* y, int n);
