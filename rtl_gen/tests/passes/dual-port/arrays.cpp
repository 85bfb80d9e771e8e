// A read port (in), a written port (out), a local RAM of 16 words and a ROM of 4.
#include <cstdint>

namespace {
const int16_t kTable[4] = {3, -5, 7, 11};
}

void arrays(const int16_t* in, int32_t* out, int n) {
  int32_t buf[16];
  for (int i = 0; i < 16; ++i) buf[i] = in[i] * kTable[i & 3];
  for (int i = 0; i < n; ++i) out[i] = buf[(i * 5) & 15] + buf[i & 15];
}
