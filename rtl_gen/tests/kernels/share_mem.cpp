#include "share_mem.h"

#include "navion/hls_pragmas.h"

void share_mem(const uint32_t* x, int32_t mode, uint32_t out[4]) {
  NAVION_KERNEL_BEGIN
  // Unsigned words: sums wrap (no overflow in the native build).
  uint32_t a[64], b[32], c[48], d[40];
fill_a:
  NAVION_PIPELINE(1)
  for (int i = 0; i < 64; ++i) a[i] = x[i] * 3u + uint32_t(i);
fill_c:
  NAVION_PIPELINE_OFF
  // Not x[(i * 5) & 63]: clang 16's loop vectorizer drops the mask of such
  // an index in the native build (llvm-project#156849), rtl_gen does not.
  for (int i = 0; i < 48; ++i) c[i] = x[63 - i] ^ uint32_t(i);
  uint32_t s1 = 0;
reduce_a:
  NAVION_PIPELINE(1)
  for (int i = 0; i < 64; ++i) s1 += a[(i * 7) & 63] * uint32_t(i + 1);
  uint32_t s2 = 0;
  if (mode & 1) {
  fill_b:
    NAVION_PIPELINE(1)
    for (int i = 0; i < 32; ++i) b[i] = s1 + x[i] * uint32_t(i);
  reduce_b:
    NAVION_PIPELINE_OFF
    for (int i = 0; i < 32; ++i) s2 += b[31 - i] ^ uint32_t(i);
  } else {
  fill_d:
    NAVION_PIPELINE_OFF
    for (int i = 0; i < 40; ++i) d[i] = s1 - uint32_t(i) * x[i + 3];
  reduce_d:
    NAVION_PIPELINE(1)
    for (int i = 0; i < 40; ++i) s2 += d[(i * 3) % 40];
  }
  uint32_t s3 = 0;
reduce_c:
  NAVION_PIPELINE(1)
  for (int i = 0; i < 48; ++i) s3 += c[47 - i] * uint32_t(i | 1);
  out[0] = s1;
  out[1] = s2;
  out[2] = s3;
  out[3] = s1 ^ s2 ^ s3;
  NAVION_KERNEL_END
}
