// A two-deep nest marked NAVION_FLATTEN, and one nest without the marker.
#include <cstdint>

#include "navion/hls_pragmas.h"

int32_t nest(const int16_t* in, int rows) {
  int32_t sum = 0;
marked_rows:
  NAVION_FLATTEN
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 8; ++c) sum += in[r * 8 + c] ^ (r + c);
plain_rows:
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 4; ++c) sum -= in[r * 4 + c];
  return sum;
}
