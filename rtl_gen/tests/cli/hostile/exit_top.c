/* exit() inside a kernel: the end of the call with status 3 (exit_kind and
   exit_status ports; navion::kernel_exit in both builds). */
#include <stdlib.h>
int k(int a) {
  if (a < 0) exit(3);
  return a + 1;
}
