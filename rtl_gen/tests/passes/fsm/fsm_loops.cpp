// Kernel for fsm_builder_test: a loop pipelined at II 1, a loop that is not
// pipelined, and straight-line blocks around them.
#include "navion/hls_pragmas.h"

int fsm_loops(const int* x, int* y, int n) {
  NAVION_KERNEL_BEGIN
scale:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) y[i] = x[i] * 3 + 1;
  int s = 0;
sum:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < n; ++i) s += y[i] ^ i;
  return s;
  NAVION_KERNEL_END
}
