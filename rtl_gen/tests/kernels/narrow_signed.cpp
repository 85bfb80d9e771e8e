#include "narrow_signed.h"

int16_t narrow_signed(const int8_t* a, const uint8_t* b, int16_t* out, int n) {
  int16_t acc = 0;
  for (int i = 0; i < n; ++i) {
    int8_t s = int8_t(a[i] + int8_t(b[i]));  // wraps at 8 bits
    int16_t p = int16_t(a[i] * b[i]);
    int16_t q = int16_t(p >> 3) + int16_t(uint16_t(b[i]) << 5);
    out[i] = int16_t(q - s);
    acc = int16_t(acc + (a[i] < 0 ? -q : q));
  }
  return acc;
}
