#pragma once
#include <cstdint>
// Division and remainder by constants that are not powers of two, signed
// and unsigned, 8 to 64 bits (multiply-high, div_by_constant.h): the
// results folded into one word.
uint64_t div_const(int32_t sa, uint32_t ub, int64_t sc, uint64_t ud, int16_t se, uint8_t uf);
