// Kernels for memory_sharing_test. two_phases: two local arrays of 32-bit
// words, the first dead before the second is filled (one RAM suffices).
// both_live: the first is read again after the second is filled (two RAMs).
#include "navion/hls_pragmas.h"

unsigned two_phases(const unsigned* x) {
  NAVION_KERNEL_BEGIN
  unsigned a[24], b[40];
fill_a:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < 24; ++i) a[i] = x[i] * 3u;
  unsigned s = 0;
read_a:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < 24; ++i) s += a[23 - i] ^ unsigned(i);
fill_b:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < 40; ++i) b[i] = x[i] + s;
read_b:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < 40; ++i) s += b[39 - i] * unsigned(i);
  return s;
  NAVION_KERNEL_END
}

unsigned both_live(const unsigned* x) {
  NAVION_KERNEL_BEGIN
  unsigned a[24], b[40];
fill_a:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < 24; ++i) a[i] = x[i] * 3u;
fill_b:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < 40; ++i) b[i] = x[i] + a[i % 24];
  unsigned s = 0;
read_both:
  NAVION_PIPELINE_OFF
  for (int i = 0; i < 24; ++i) s += a[23 - i] ^ b[i + 16];
  return s;
  NAVION_KERNEL_END
}
