// A histogram: the port bins is read and written.
#include <cstdint>

void rmw(const uint8_t* x, int32_t* bins, int n) {
  for (int i = 0; i < n; ++i) bins[x[i]] += 1;
}
