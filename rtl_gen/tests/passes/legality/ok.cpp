// Integer arithmetic only: nothing to reject.
#include <cstdint>

int32_t ok(int32_t a, int32_t b) { return a * b - (a >> 2); }
