#include <cstdint>

#include "navion/stream.h"

using In = navion::stream<uint16_t, 4>;
using Out = navion::stream<int32_t, 2>;

// `in`: 16 reads per call (a loop of constant trip count); `out`: written
// only for odd words, so its count is not static; `unused` has no port.
void stream_params(In& in, Out& out, In& unused, int32_t bias) {
  for (int i = 0; i < 16; ++i) {
    const uint16_t v = in.read();
    if (v & 1) out.write(int32_t(v) + bias);
  }
}

// Both directions on one stream.
void stream_both(In& s) { s.write(uint16_t(s.read() + 1)); }

// A stream declared outside a dataflow region.
void stream_local(const uint16_t* in, uint16_t* out) {
  In s;
  s.write(in[0]);
  out[0] = s.read();
}
