// A nest of 4 x 16 iterations and a loop of data-dependent length.
#include <cstdint>

int32_t loops(const int32_t* x, int n) {
  int32_t s = 0;
outer:
  for (int r = 0; r < 4; ++r) {
  inner:
    for (int c = 0; c < 16; ++c) s += x[r * 16 + c];
  }
tail:
  for (int i = 0; i < n; ++i) s ^= x[i];
  return s;
}
