#pragma once
#include <cstdint>
// Binary64 add (op 0), subtract (1), multiply (2) and divide (3) in integer
// arithmetic, rounding to nearest even, for normal operands whose result is
// normal (zeros give zero); the bits of a and b in, the result's bits out.
uint64_t softfloat(uint64_t a, uint64_t b, int32_t op);
