// a is dead before b is first written: the two local arrays can share one RAM.
#include <cstdint>

uint32_t phases(const uint32_t* x) {
  uint32_t a[32], b[24];
  for (int i = 0; i < 32; ++i) a[i] = x[i] * 3u;
  uint32_t s = 0;
  for (int i = 0; i < 32; ++i) s += a[31 - i] ^ uint32_t(i);
  for (int i = 0; i < 24; ++i) b[i] = x[i + 32] + s;
  uint32_t t = 0;
  for (int i = 0; i < 24; ++i) t += b[23 - i];
  return s ^ t;
}
