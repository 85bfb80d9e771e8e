#include "two_array_read.h"

namespace {
int32_t ram_a[16];
int32_t ram_b[16];
const int32_t rom_a[16] = {3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, 8, 9, 7, 9, 3};
const int32_t rom_b[16] = {2, 7, 1, 8, 2, 8, 1, 8, 2, 8, 4, 5, 9, 0, 4, 5};
}  // namespace

int32_t two_array_read(const int32_t* pa, const int32_t* pb, int32_t* out, int32_t mode, int n) {
  int32_t loc_a[16], loc_b[16];
  for (int i = 0; i < 16; ++i) {
    ram_a[i] = mode * i + 1;
    ram_b[i] = mode - i;
    loc_a[i] = i * i;
    loc_b[i] = 100 - i;
  }
  int32_t acc = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i * 7 + mode) & 15;
    const bool c = ((i ^ mode) & 1) != 0;
    int32_t r;
    if (c)  // global RAMs
      r = ram_a[j];
    else
      r = ram_b[j];
    int32_t t = c ? rom_a[j] : rom_b[j];        // constant tables
    int32_t l = (i & 2) ? loc_a[j] : loc_b[j];  // local arrays
    int32_t p;
    if (i & 4)  // parameter arrays (memory ports): only the chosen one is read
      p = pa[i];
    else
      p = pb[i];
    int32_t* dst = (i & 8) ? &loc_a[j] : &loc_b[j];  // a store through the choice
    *dst = r + t;
    acc += r * 3 + t - l + p;
    out[i] = acc;
  }
  for (int i = 0; i < 16; ++i) acc ^= loc_a[i] + 2 * loc_b[i];
  return acc;
}
