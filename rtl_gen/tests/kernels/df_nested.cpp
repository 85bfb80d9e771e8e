#include "df_kernels.h"

using S = navion::stream<int32_t, 2>;

static void nest_src(const int32_t in[kDfN], S& a) {
  for (int i = 0; i < kDfN; ++i) a.write(in[i] + i);
}

static void nest_double(S& a, S& m) {
  for (int i = 0; i < kDfN; ++i) m.write(a.read() * 2);
}

static void nest_negate(S& m, S& b) {
  for (int i = 0; i < kDfN; ++i) b.write(-m.read());
}

// A region inside the region: two processes and the stream between them.
static void nest_inner(S& a, S& b) {
  NAVION_DATAFLOW;
  S m("m");
  nest_double(a, m);
  nest_negate(m, b);
}

static void nest_sink(S& b, int32_t out[kDfN]) {
  for (int i = 0; i < kDfN; ++i) out[i] = b.read();
}

void df_nested(const int32_t in[kDfN], int32_t out[kDfN]) {
  NAVION_DATAFLOW;
  S a("a"), b("b");
  nest_src(in, a);
  nest_inner(a, b);
  nest_sink(b, out);
}
