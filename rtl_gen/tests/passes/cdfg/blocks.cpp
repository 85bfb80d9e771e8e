// A loop of data-dependent length with a 16-bit multiply in its body.
#include <cstdint>

int16_t blocks(const int16_t* x, int16_t k, int n) {
  int16_t s = 0;
  for (int i = 0; i < n; ++i) s = int16_t(s + int16_t(x[i] * k));
  return s;
}
