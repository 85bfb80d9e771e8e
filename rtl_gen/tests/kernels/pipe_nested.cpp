#include "pipe_nested.h"

#include "navion/hls_pragmas.h"

int32_t pipe_nested(const int16_t* m, int rows, int cols) {
  int32_t best = -2147483647 - 1;
  NAVION_KERNEL_BEGIN
rows_loop:
  NAVION_PIPELINE(1)
  for (int r = 0; r < rows; ++r) {
    int32_t row = 0;
    for (int c = 0; c < cols; ++c) row += m[r * cols + c];
    if (row > best) best = row;
  }
  // The inner loop pipelined instead: entered once per row.
  int32_t weighted = 0;
cols_outer:
  for (int r = 0; r < rows; ++r) {
  cols_inner:
    NAVION_PIPELINE(1)
    for (int c = 0; c < cols; ++c) weighted += m[r * cols + c] * (c + r);
  }
  NAVION_KERNEL_END
  return best ^ weighted;
}
