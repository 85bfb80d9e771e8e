// Two 16-bit inputs, a 17-bit sum.
#include <cstdint>

int32_t adder(uint16_t a, uint16_t b) { return int32_t(a) + int32_t(b); }
