#include "nested_loops.h"
#pragma GCC diagnostic ignored "-Wunused-label"  // rows:, cols: name the loops in reports
void nested_loops(const int16_t a[6][6], const int16_t b[6][6], int32_t c[6][6]) {
rows:
  for (int i = 0; i < 6; ++i) {
  cols:
    for (int j = 0; j < 6; ++j) {
      int32_t s = 0;
      for (int k = 0; k < 6; ++k) s += int32_t(a[i][k]) * b[k][j];
      c[i][j] = s;
    }
  }
}
