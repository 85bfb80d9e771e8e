#include "exit_scan.h"

#include <stdlib.h>

int32_t exit_scan(const uint32_t in[32], uint32_t out[32], uint32_t n) {
  uint32_t s = 0;
  for (uint32_t i = 0; i < n && i < 32; ++i) {
    const uint32_t w = in[i];
    if (w == 0xdeadu) abort();
    if ((w >> 28) == 0xfu) exit((int)(w & 0xffu) - 100);
    if ((w >> 28) == 0xeu) _Exit((int)(w & 0xfffffffu));
    s += w;
    out[i] = s;
  }
  return (int32_t)s;
}
