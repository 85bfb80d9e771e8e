#include "bitint_widths.h"

void bitint_widths(const i13* a, const u24* b, i130* out, int n) {
  for (int i = 0; i < n; ++i) {
    i130 x = i130(a[i]) * i130(b[i]);  // 13 x 24 bits, sign-extended
    i130 y = (x << 70) - (x >> 3) + i130(b[i] % 1000);
    out[i] = (a[i] < 0) ? -y : y + (i130(1) << 129);
  }
}
