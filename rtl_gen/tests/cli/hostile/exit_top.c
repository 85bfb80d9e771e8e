/* exit() inside a kernel: natively it ends the process. */
#include <stdlib.h>
int k(int a) {
  if (a < 0) exit(3);
  return a + 1;
}
