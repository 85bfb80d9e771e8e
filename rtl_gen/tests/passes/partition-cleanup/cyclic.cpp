// One local array split cyclic(4): four banks of 8 words.
#include <cstdint>

#include "navion/hls_pragmas.h"

int32_t cyclic(const int16_t* x) {
  int16_t table[32];
  NAVION_ARRAY_PARTITION(table, cyclic, 4);
  for (int i = 0; i < 32; ++i) table[i] = int16_t(x[i] * 3);
  int32_t s = 0;
  for (int i = 0; i < 8; ++i) s += table[4 * i] - table[4 * i + 3];
  return s;
}
