#include "div_pow2.h"

#include "navion/hls_pragmas.h"

void div_pow2(const int32_t* x, int32_t* out, int n) {
  NAVION_KERNEL_BEGIN
divide:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const int32_t v = x[i];
    const uint32_t u = static_cast<uint32_t>(v);
    const int64_t wide = int64_t(v) * 3;
    const int16_t narrow = static_cast<int16_t>(v);
    out[8 * i + 0] = v / 8;
    out[8 * i + 1] = v % 8;
    out[8 * i + 2] = v / 65536;
    out[8 * i + 3] = v % 2;
    out[8 * i + 4] = static_cast<int32_t>(u / 16 + u % 1024);
    out[8 * i + 5] = static_cast<int32_t>(wide / (int64_t(1) << 33));
    out[8 * i + 6] = static_cast<int32_t>(wide % (int64_t(1) << 33) >> 2);
    out[8 * i + 7] = narrow / 4 + narrow % 4 * 1000 + v / 1;
  }
  NAVION_KERNEL_END
}
