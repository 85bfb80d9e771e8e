#include "df_kernels.h"

static void buf_fill(const uint16_t in[kDfN], uint32_t buf[kDfN]) {
  uint32_t acc = 0;
  for (int i = 0; i < kDfN; ++i) {
    acc += in[i];
    buf[i] = acc;
  }
}

static void buf_drain(const uint32_t buf[kDfN], uint32_t out[kDfN]) {
  for (int i = 0; i < kDfN; ++i) out[i] = buf[kDfN - 1 - i] * 3u;
}

void df_buffer(const uint16_t in[kDfN], uint32_t out[kDfN]) {
  NAVION_DATAFLOW;
  uint32_t prefix[kDfN];
  buf_fill(in, prefix);
  buf_drain(prefix, out);
}
