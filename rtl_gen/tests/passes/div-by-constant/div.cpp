// Signed division and remainder by 8, unsigned division by 16, and a
// division by 3 (not a power of two: stays a divider).
#include <cstdint>

int32_t div(int32_t a, uint32_t b, int32_t c) { return a / 8 + a % 8 + int32_t(b / 16u) + c / 3; }
