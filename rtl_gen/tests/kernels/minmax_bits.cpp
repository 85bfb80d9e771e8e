#include "minmax_bits.h"

#include <algorithm>
#include <cstdlib>

void minmax_bits(const int32_t* a, const uint32_t* b, uint32_t* out, int n) {
  for (int i = 0; i < n; ++i) {
    int32_t x = a[i];
    uint32_t y = b[i] | 1u;
    uint32_t m = uint32_t(std::min(x, int32_t(y))) + uint32_t(std::max(x, -5)) + std::min(y, 100u) +
                 std::max(y, 7u);
    uint32_t z = uint32_t(std::abs(x == INT32_MIN ? 0 : x));
    uint32_t c = uint32_t(__builtin_clz(y)) + uint32_t(__builtin_ctz(y)) * 64u +
                 uint32_t(__builtin_popcount(b[i])) * 4096u;
    uint32_t r = (y << (x & 31)) | (y >> ((32 - (x & 31)) & 31));
    out[i] = m ^ z ^ c ^ __builtin_bswap32(r);
  }
}
