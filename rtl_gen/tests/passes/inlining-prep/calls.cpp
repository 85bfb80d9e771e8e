// The top calls two helpers, one of them through the other.
#include <cstdint>

static int32_t square(int32_t v) { return v * v; }
int32_t sum_of_squares(int32_t a, int32_t b) { return square(a) + square(b); }
int32_t calls(int32_t a, int32_t b, int32_t c) { return sum_of_squares(a, b) - square(c); }
