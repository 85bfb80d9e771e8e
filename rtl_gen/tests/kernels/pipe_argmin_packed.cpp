#include "pipe_exit.h"

#include "navion/hls_pragmas.h"

int32_t pipe_argmin_packed(const uint32_t* a, int n, uint32_t word, uint32_t* best_cost) {
  uint32_t best = 0xffffffu;
  int idx = -1;
  NAVION_KERNEL_BEGIN
argmin_packed:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const uint32_t x = a[i];
    // The cost field of the word takes the new sample, then the chain adds
    // the sample's shifted copies (the tag above it goes along and is cut off).
    uint32_t s = (word & 0xff000000u) | (x & 0xffffffu);
    s += x >> 1;
    s += x >> 2;
    s += x >> 3;
    s += x >> 4;
    s += x >> 5;
    s += x >> 6;
    s += x >> 7;
    s += x >> 8;
    s += x >> 9;
    // A marker sample replaces the whole word (tag included).
    word = x == 7u ? x << 8 : (word & 0xff000000u) | (s & 0xffffffu);
    const uint32_t cost = word & 0xffffffu;
    if (cost < best) {
      best = cost;
      idx = i;
    }
  }
  NAVION_KERNEL_END
  *best_cost = best;
  return idx;
}
