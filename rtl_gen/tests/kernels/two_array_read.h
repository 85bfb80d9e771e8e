#pragma once
#include <cstdint>
// One of two arrays read (or written) under a condition: global, constant,
// local and parameter arrays, as if/else and as a conditional expression.
int32_t two_array_read(const int32_t* pa, const int32_t* pb, int32_t* out, int32_t mode, int n);
