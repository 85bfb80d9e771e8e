#include "flat_kernels.h"

#include "navion/hls_pragmas.h"

int32_t flat_rejects(const int16_t* in, int32_t* row_sums, int rows, int cols) {
  int32_t t = 0;
  NAVION_KERNEL_BEGIN
store_between:
  NAVION_FLATTEN
  NAVION_PIPELINE(1)
  for (int r = 0; r < rows; ++r) {
    int32_t s = 0;
    for (int c = 0; c < 8; ++c) s += in[r * 8 + c];
    row_sums[r] = s;
  }
runtime_cols:
  NAVION_FLATTEN
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) t += in[r * cols + c] * (c + 1);
  }
  NAVION_KERNEL_END
  return t;
}
