// A variable-length array (line 6) has no fixed memory.
#include <cstdint>

int32_t vla(const int32_t* x, int n) {
  int32_t s = 0;
  int32_t buf[n];
  for (int i = 0; i < n; ++i) buf[i] = x[i] * 2;
  for (int i = 0; i < n; ++i) s += buf[n - 1 - i];
  return s;
}
