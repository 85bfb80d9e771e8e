#include "flat_kernels.h"

#include "navion/hls_pragmas.h"

int32_t flat_transpose_nested(const int16_t* in, int16_t* out, int rows) {
  int32_t sum = 0;
  NAVION_KERNEL_BEGIN
  for (int r = 0; r < rows; ++r) {
  transpose_cols:
    NAVION_PIPELINE(1)
    for (int c = 0; c < kFlatCols; ++c) {
      const int16_t v = in[r * kFlatCols + c];
      out[c * rows + r] = int16_t(v + r - c);
      sum += v ^ (r + 3 * c);
    }
  }
  NAVION_KERNEL_END
  return sum;
}
