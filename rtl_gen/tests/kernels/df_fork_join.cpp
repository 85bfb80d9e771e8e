#include "df_kernels.h"

using S16 = navion::stream<int16_t, 2>;
using S32 = navion::stream<int32_t, 2>;

static void fj_split(const int16_t in[kDfN], S16& even, S16& odd) {
  for (int i = 0; i < kDfN; i += 2) {
    even.write(in[i]);
    odd.write(in[i + 1]);
  }
}

// The same worker twice: two instances of one module.
static void fj_work(S16& in, S32& out, int32_t k) {
  for (int i = 0; i < kDfN / 2; ++i) {
    const int32_t v = in.read();
    out.write(v * v - k * v);
  }
}

static void fj_join(S32& even, S32& odd, int32_t out[kDfN]) {
  for (int i = 0; i < kDfN; i += 2) {
    out[i] = even.read();
    out[i + 1] = odd.read();
  }
}

void df_fork_join(const int16_t in[kDfN], int32_t out[kDfN]) {
  NAVION_DATAFLOW;
  S16 even("even"), odd("odd");
  S32 even_sq("even_sq"), odd_sq("odd_sq");
  fj_split(in, even, odd);
  fj_work(even, even_sq, 3);
  fj_work(odd, odd_sq, -5);
  fj_join(even_sq, odd_sq, out);
}
