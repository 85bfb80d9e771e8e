#include "exit_search.h"

#include <cstdlib>

#include "navion/hls_pragmas.h"

namespace {

void check_threshold(int32_t threshold) {
  if (threshold < 0) std::exit(3);
}

}  // namespace

int exit_search(const int32_t* a, int n, int32_t threshold, int32_t* out) {
  check_threshold(threshold);
  int found = -1;
  NAVION_KERNEL_BEGIN
search:
  NAVION_PIPELINE(1)
  for (int i = 0; i < n; ++i) {
    const int32_t v = a[i];
    out[i] = v - threshold;
    if (v > threshold) {
      found = i;
      break;
    }
  }
  NAVION_KERNEL_END
  if (found < 0) std::exit(n);
  if (a[found] == 0x7fff) std::quick_exit(9);
  return found;
}
