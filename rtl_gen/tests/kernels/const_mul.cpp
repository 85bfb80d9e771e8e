#include "const_mul.h"

#include "navion/hls_pragmas.h"

uint64_t const_mul(const int32_t* a, int64_t* out, int n) {
  uint64_t h = 0;
  NAVION_KERNEL_BEGIN
products:
  for (int i = 0; i < n; ++i) {
    const int32_t x = a[i];
    int64_t* o = out + kConstMulOutputs * i;
    o[0] = int64_t(x) * 3;
    o[1] = int64_t(x) * -3;
    // The 8-bit product is sign-extended on purpose (the narrow signed case).
    // NOLINTNEXTLINE(bugprone-signed-char-misuse)
    o[2] = int8_t(int8_t(x) * int8_t(-7));
    o[3] = uint16_t(uint16_t(x) * uint16_t(255));
    o[4] = int64_t(x) * 0x10001;
    o[5] = uint32_t(x) * 0x7fffffffu;
    o[6] = int64_t(x) * int64_t(-0xffffffffll);
    o[7] = uint32_t(x) * 0x9e3779b1u;
    const unsigned _BitInt(20) y = static_cast<unsigned _BitInt(20)>(x);
    // The product wraps at 20 bits on purpose (the narrow unsigned case).
    // NOLINTNEXTLINE(bugprone-misplaced-widening-cast)
    o[8] = int64_t(y * static_cast<unsigned _BitInt(20)>(0x5555));
    o[9] = int64_t(x) * 0x7fffffff;
    for (int k = 0; k < kConstMulOutputs; ++k) h = h * 31 + uint64_t(o[k]);
  }
  NAVION_KERNEL_END
  return h;
}
