#include "flat_kernels.h"

#include "navion/hls_pragmas.h"

uint32_t flat_box(const uint8_t* in, uint16_t* out, int rows) {
  uint32_t check = 0;
  NAVION_KERNEL_BEGIN
box_rows:
  NAVION_FLATTEN
  for (int r = 0; r < rows; ++r) {
    uint16_t w0 = 0, w1 = 0;
  box_cols:
    NAVION_PIPELINE(1)
    for (int c = 0; c < kFlatCols; ++c) {
      const uint16_t x = in[r * kFlatCols + c];
      const uint16_t s = uint16_t(w0 + w1 + x);
      out[r * kFlatCols + c] = s;
      w0 = w1;
      w1 = x;
      check += uint32_t(s ^ c) << (r & 3);
    }
  }
  NAVION_KERNEL_END
  return check;
}
