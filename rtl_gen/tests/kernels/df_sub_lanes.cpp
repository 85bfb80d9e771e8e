#include "df_kernels.h"

#include "navion/types/fixed.h"

// FT's coordinate: 20 bits in a 4-byte slot. A sub-module reading it through
// slc<20> and writing whole values accesses it with two word types, so its
// port writes through byte lanes.
using coord = navion::fixed<20, 12, true, navion::TRN, navion::SAT>;

// dst[i] = (dst[i] + in[i]) / 2 in coordinate units, read through its raw bits.
NAVION_NO_INLINE static void sl_blend(const int16_t in[16], coord dst[16]) {
  for (int i = 0; i < 16; ++i) {
    const int32_t raw = static_cast<int32_t>(dst[i].template slc<20>(0).to_int64());
    dst[i] = coord::from_raw(coord::raw_type((raw + in[i]) >> 1));
  }
}

// The caller's array written by a sub-module through byte lanes, read and
// rewritten by the caller between two calls.
int32_t df_sub_lanes(const int16_t in[16], int32_t out[16]) {
  coord c[16];
  for (int i = 0; i < 16; ++i) c[i] = coord::from_raw(coord::raw_type(i * 1000 - 7000));
  sl_blend(in, c);
  for (int i = 0; i < 16; ++i) c[i] = coord::from_raw(coord::raw_type(c[i].raw() + 3));
  sl_blend(in, c);
  int32_t s = 0;
  for (int i = 0; i < 16; ++i) {
    out[i] = static_cast<int32_t>(c[i].raw());
    s += out[i];
  }
  return s;
}
