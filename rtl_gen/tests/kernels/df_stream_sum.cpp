#include "df_kernels.h"

void df_stream_sum(navion::stream<uint16_t, 4>& in, navion::stream<uint32_t, 4>& out, int n) {
  uint32_t sum = 0;
  for (int i = 0; i < n; ++i) {
    sum += in.read();
    out.write(sum);
  }
}
