#include "df_kernels.h"

static void chain_read(const uint8_t in[kDfN], navion::stream<uint16_t, 2>& a) {
  for (int i = 0; i < kDfN; ++i) a.write(uint16_t(in[i] * 3 + 1));
}

// The slow stage: a 32-bit division per element.
static void chain_slow(navion::stream<uint16_t, 2>& a, navion::stream<uint32_t, 2>& b,
                       uint32_t gain) {
  for (int i = 0; i < kDfN; ++i) {
    const uint16_t v = a.read();
    b.write((uint32_t(v) * gain) / (uint32_t(v % 7) + 1));
  }
}

static void chain_write(navion::stream<uint32_t, 2>& b, uint32_t out[kDfN]) {
  for (int i = 0; i < kDfN; ++i) out[i] = b.read() ^ uint32_t(i);
}

void df_chain(const uint8_t in[kDfN], uint32_t out[kDfN], uint32_t gain) {
  NAVION_DATAFLOW;
  navion::stream<uint16_t, 2> a("a");
  navion::stream<uint32_t, 2> b("b");
  chain_read(in, a);
  chain_slow(a, b, gain);
  chain_write(b, out);
}
