#include "df_kernels.h"

static void pair_produce(const int32_t in[kDfN], navion::stream<int32_t, 1>& s) {
  for (int i = 0; i < kDfN; ++i) s.write(in[i] - 7);
}

static void pair_consume(navion::stream<int32_t, 1>& s, int32_t out[kDfN]) {
  for (int i = 0; i < kDfN; ++i) out[i] = s.read() * 5;
}

void df_pair(const int32_t in[kDfN], int32_t out[kDfN]) {
  NAVION_DATAFLOW;
  navion::stream<int32_t, 1> s("s");
  pair_produce(in, s);
  pair_consume(s, out);
}
