#pragma once
#include <cstdint>
// Multiplies by constants of several widths and signs: most become shifts
// and adds (rtl_gen/src/mul_by_constant.h), 0x9e3779b1 and 0x5555 (many
// non-zero digits) keep a multiplier. out holds kConstMulOutputs per input.
constexpr int kConstMulOutputs = 10;
uint64_t const_mul(const int32_t* a, int64_t* out, int n);
