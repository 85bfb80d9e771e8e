#include "df_kernels.h"

using S16 = navion::stream<int16_t, 2>;

static void dl_split(const int16_t in[kDfN], S16& lo, S16& hi) {
  for (int i = 0; i < kDfN; i += 2) {
    lo.write(in[i]);
    hi.write(in[i + 1]);
  }
}

// Reads every element of `lo` before the first of `hi`: `hi` fills up, the
// splitter waits for room in `hi` and never writes `lo` again.
static void dl_join(S16& lo, S16& hi, int32_t out[kDfN]) {
  for (int i = 0; i < kDfN / 2; ++i) out[i] = lo.read();
  for (int i = 0; i < kDfN / 2; ++i) out[kDfN / 2 + i] = hi.read();
}

void df_deadlock(const int16_t in[kDfN], int32_t out[kDfN]) {
  NAVION_DATAFLOW;
  S16 lo("lo"), hi("hi");
  dl_split(in, lo, hi);
  dl_join(lo, hi, out);
}
