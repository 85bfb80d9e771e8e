#include "flat_kernels.h"

#include "navion/hls_pragmas.h"

int32_t flat_next_row(const int16_t* in, int16_t* out, int rows) {
  int32_t peak = 0;
  NAVION_KERNEL_BEGIN
diff_rows:
  NAVION_FLATTEN
  NAVION_PIPELINE(1)
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < kFlatCols; ++c) {
      const int16_t d = int16_t(in[(r + 1) * kFlatCols + c] - in[r * kFlatCols + c]);
      out[r * kFlatCols + c] = d;
      if (d > peak) peak = d;
    }
  }
  NAVION_KERNEL_END
  return peak;
}
