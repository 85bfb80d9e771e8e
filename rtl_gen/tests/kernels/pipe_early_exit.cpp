#include "pipe_early_exit.h"

#include "navion/hls_pragmas.h"

int pipe_early_exit(const int32_t* a, int n, int32_t limit, int32_t* sum) {
  int32_t s = 0;
  int i = 0;
  if (n > 0) {
    bool go = true;
    NAVION_KERNEL_BEGIN
  scan:
    NAVION_PIPELINE(1)
    while (go) {
      s += a[i];
      ++i;
      go = (s <= limit) & (i < n);
    }
    NAVION_KERNEL_END
  }
  *sum = s;
  return i;
}
