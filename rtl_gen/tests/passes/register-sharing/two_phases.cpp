// Kernel for register_sharing_test: two phases, each holding 32-bit values
// across states (the loads of one port come one state apart), never live
// at the same time; the second phase runs only on one side of a branch.
#include "navion/hls_pragmas.h"

int two_phases(const int* x, int* y, int mode) {
  NAVION_KERNEL_BEGIN
  const int a = x[0] * 5 + x[1];
  const int b = x[2] - x[3] * 7;
  y[0] = a ^ b;
  if (mode > 0) {
    const int c = x[4] * 9 + x[5];
    const int d = x[6] - x[7] * 11;
    y[1] = c ^ d;
  }
  return y[2] + mode;
  NAVION_KERNEL_END
}
