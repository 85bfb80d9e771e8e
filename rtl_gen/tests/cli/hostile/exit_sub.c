/* exit() inside a function kept as a sub-module: an error at the call. */
#include <stdlib.h>
__attribute__((noinline, annotate("navion.no_inline"))) int check(int a) {
  if (a < 0) exit(3);
  return a + 1;
}
int k(int a) {
  return check(a) + check(a + 1);
}
